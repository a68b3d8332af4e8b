// The Action interface the engine runs every action through, its typed ports, and the registry.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/model/geometry.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// The error half of an Expected: a message saying what went wrong.
struct Unexpected {
  std::string message;
};

/// A value or the reason there is none (BehaviorTree.CPP's getInput style, never a bare bool).
template <class T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}                   // NOLINT: implicit on purpose
  Expected(Unexpected error) : error_(std::move(error.message)) {}  // NOLINT
  bool ok() const { return value_.has_value(); }
  /// The value; only when ok().
  const T& value() const { return *value_; }
  /// Why there is no value; empty when ok().
  const std::string& error() const { return error_; }

 private:
  std::optional<T> value_;
  std::string error_;
};

/// What a parameter names; decides how its text is checked and resolved against a scene.
enum class PortType {
  kObject,   ///< an object id of the scene
  kHand,     ///< a hand name of the acting robot ("left", "right")
  kPosture,  ///< a named arm posture of the acting robot ("front", "behind", ...)
  kRegion,   ///< a region name
  kAgent,    ///< an agent name
  kTarget,   ///< an object, agent or region name
  kSeconds,  ///< a duration, a number >= 0
  kAngle,    ///< an angle in degrees
  kPose,     ///< a floor pose "X Y YAW_DEG" (metres, degrees)
  kNumber,   ///< any number
  kText,     ///< free text
};

/// The name of a port type as written in docs and BehaviorTree.CPP models ("object", ...).
const char* port_type_name(PortType type);

/// One declared parameter key of an action type.
struct PortSpec {
  std::string key;
  PortType type = PortType::kText;
  std::string description;
  bool required = true;
  /// Optional ports sharing a non-empty choice take exactly one of them ("region" or "pose").
  std::string choice;
};

/// The declared parameters of an action type, in declaration order.
using PortList = std::vector<PortSpec>;

/// A required port, for an action's `static PortList ports()`.
PortSpec port(std::string key, PortType type, std::string description);
/// An optional port.
PortSpec optional_port(std::string key, PortType type, std::string description);
/// An optional port of a choice: of the ports sharing `choice`, exactly one must be given
/// (checked when a tree is read, like every other parameter).
PortSpec choice_port(std::string choice, std::string key, PortType type, std::string description);

/// An action's parameters: port key to its text value ("object" -> "cylinder"), ordered by key.
class ActionParams {
 public:
  ActionParams() = default;
  ActionParams(std::initializer_list<std::pair<const std::string, std::string>> values)
      : values_(values) {}

  void set(const std::string& key, std::string value) { values_[key] = std::move(value); }
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  /// The text of `key`, or an error naming the missing key.
  Expected<std::string> text(const std::string& key) const;
  /// A number (seconds, angle, number ports).
  Expected<double> number(const std::string& key) const;
  /// A floor pose from "X Y YAW_DEG" (yaw returned in radians).
  Expected<Pose2> pose(const std::string& key) const;
  /// Names resolved to indices in `scene` (with "did you mean" in the error).
  Expected<int> object(const std::string& key, const SceneModel& scene) const;
  Expected<int> region(const std::string& key, const SceneModel& scene) const;
  Expected<int> agent(const std::string& key, const SceneModel& scene) const;
  /// A hand or posture of the robot `agent` (posture: of that hand).
  Expected<int> hand(const std::string& key, const SceneModel& scene, int agent) const;
  Expected<int> posture(const std::string& key, const SceneModel& scene, int agent, int hand) const;

  const std::map<std::string, std::string>& values() const { return values_; }
  bool operator==(const ActionParams& other) const { return values_ == other.values_; }
  bool operator!=(const ActionParams& other) const { return values_ != other.values_; }
  /// "object=cylinder hand=left", for messages and logs.
  std::string to_string() const;

 private:
  std::map<std::string, std::string> values_;
};

/// Checks one port value: its syntax by type and, given a scene, that the name exists there.
/// Returns the problem ("no object `cylindr`; did you mean `cylinder`?") or "" when fine.
std::string check_port_value(const PortSpec& spec, const std::string& value,
                             const SceneModel* scene, int agent);

/// Checks a parameter set against declared ports: unknown keys (with "did you mean"), missing
/// required keys, and each value. Returns the first problem with its key, or "" when fine.
std::string check_params(const PortList& ports, const ActionParams& params, const SceneModel* scene,
                         int agent, std::string* bad_key = nullptr);

/// What an action's start or tick says: still running, done, or failed with the reason.
enum class ActionStatus { kRunning, kSuccess, kFailure };

/// Name of a status: "running", "success", "failure".
const char* action_status_name(ActionStatus status);

/// An action's answer to start() and tick(): an explicit status with the reason on failure.
struct ActionResult {
  ActionStatus status = ActionStatus::kRunning;
  std::string reason;  ///< why it failed; empty otherwise
  static ActionResult running() { return {ActionStatus::kRunning, {}}; }
  static ActionResult success() { return {ActionStatus::kSuccess, {}}; }
  static ActionResult failure(std::string why) { return {ActionStatus::kFailure, std::move(why)}; }
};

/// Whether an action type can apply in a state, and why not.
struct Applicability {
  bool applicable = true;
  std::string reason;  ///< why not ("both hands are full"); empty when applicable
  static Applicability yes() { return {true, {}}; }
  static Applicability no(std::string why) { return {false, std::move(why)}; }
};

/// An effect an action states it has on the acting mind's believed world once it succeeds
/// (grab: the object ends up in that hand; place: the object rests in the region).
struct Expectation {
  enum class Kind { kHeld, kPlaced };
  Kind kind = Kind::kHeld;
  int object = -1;
  int agent = -1;                ///< kHeld: the holder
  int hand = -1;                 ///< kHeld: the holder's hand
  int region = -1;               ///< kPlaced: the region it ends in (or -1)
  Pose pose = Pose::Identity();  ///< kPlaced: where it rests (world from object)

  static Expectation held(int object, int agent, int hand);
  static Expectation placed(int object, int region, const Pose& pose);
};

/// Applies an expectation to a world: the only way the hypothetical robot's objects change
/// besides held objects following their hands.
void apply_expectation(const Expectation& expectation, WorldState& world);

/// "cylinder held in robot's hand 0", "cylinder placed in robot_goal", for reports.
std::string describe(const Expectation& expectation, const SceneModel& scene);

/// What an action sees while it runs: the constant scene, who acts, the acting mind's believed
/// world (read it and move the acting body in it), the clock and a seed for its randomness.
struct ActionContext {
  std::shared_ptr<const SceneModel> scene;
  int agent = -1;               ///< the acting agent's index in the scene
  WorldState* world = nullptr;  ///< the acting mind's believed world; frame is world->frame
  double dt = 1.0 / 30;         ///< seconds per frame of the clock
  std::uint64_t seed = 0;       ///< for deterministic randomness (motion planning)

  const SceneModel& scene_model() const { return *scene; }
  WorldState& believed() const { return *world; }
  std::int64_t frame() const { return world->frame; }
  double time() const { return static_cast<double>(world->frame) * dt; }
};

/// Called with each valid parameter set; return false to stop the enumeration.
using ParameterVisitor = std::function<bool(const ActionParams&)>;

/// One instance of an action type: it plans on start(), advances one frame per tick(), and is
/// copied whole by clone() so a running action survives a simulator snapshot.
class Action {
 public:
  virtual ~Action() = default;

  /// Can this action type apply in the context's state at all? Says why not.
  virtual Applicability applicable(const ActionContext& context) const = 0;
  /// Visits, lazily and in a deterministic order, every parameter set valid in this state.
  virtual void valid_parameters(const ActionContext& context,
                                const ParameterVisitor& visit) const = 0;
  /// Begins with `params` at the current frame without advancing it; running unless it is
  /// already done (instant actions) or cannot start (the reason says why).
  virtual ActionResult start(ActionContext& context, const ActionParams& params) = 0;
  /// Advances one frame of context.dt: moves the acting body in the believed world.
  virtual ActionResult tick(ActionContext& context) = 0;
  /// Stops a running action early (a behaviour tree halts its branch); the default does nothing.
  virtual void halt(ActionContext& context) { (void)context; }
  /// The effects it states for `params`; the engine applies them when the action succeeds.
  virtual std::vector<Expectation> expectations(const ActionContext& context,
                                                const ActionParams& params) const {
    (void)context;
    (void)params;
    return {};
  }
  /// A full copy, running state (trajectory, progress) included.
  virtual std::unique_ptr<Action> clone() const = 0;
};

/// Implements clone() by the copy constructor: `class Grab : public ClonableAction<Grab>`.
template <class Derived>
class ClonableAction : public Action {
 public:
  std::unique_ptr<Action> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

/// Every parameter set `action` finds valid now, at most `limit` of them.
std::vector<ActionParams> all_valid_parameters(const Action& action, const ActionContext& context,
                                               std::size_t limit = 1000);

/// Makes a fresh instance of an action type.
using ActionFactory = std::function<std::unique_ptr<Action>()>;

/// A registered action type: its name, its declared ports and how to make one.
struct ActionType {
  std::string name;
  PortList ports;
  ActionFactory factory;
};

namespace detail {
template <class T, class = void>
struct HasPorts : std::false_type {};
template <class T>
struct HasPorts<T, std::void_t<decltype(T::ports())>>
    : std::is_convertible<decltype(T::ports()), PortList> {};
}  // namespace detail

/// The action types by name. Built-ins and a user's own actions register the same way:
/// `registry.add<Grab>("grab")`, or with a factory for constructor arguments.
class ActionRegistry {
 public:
  /// Registers T (default-constructed) under `name`.
  template <class T>
  void add(const std::string& name) {
    check_type<T>();
    if constexpr (kIsAction<T>) {
      static_assert(std::is_default_constructible_v<T>,
                    "this action has no default constructor: register it with a factory, "
                    "registry.add<T>(name, [&] { return std::make_unique<T>(args...); })");
      add_type(ActionType{name, T::ports(), [] { return std::make_unique<T>(); }});
    }
  }

  /// Registers T made by `factory` (for actions needing constructor arguments, e.g. a planner).
  template <class T, class Factory>
  void add(const std::string& name, Factory factory) {
    check_type<T>();
    static_assert(std::is_invocable_v<Factory>, "the factory must be callable with no arguments");
    if constexpr (kIsAction<T> && std::is_invocable_v<Factory>) {
      add_type(ActionType{name, T::ports(),
                          [factory]() -> std::unique_ptr<Action> { return factory(); }});
    }
  }

  /// Registers a type described by hand (bindings, tests). Throws std::invalid_argument when the
  /// name is empty or taken.
  void add_type(ActionType type);

  /// The type named `name`, or nullptr.
  const ActionType* find(const std::string& name) const;
  /// The type named `name`; throws InputError "unknown action `grap` (...); did you mean `grab`?".
  const ActionType& at(const std::string& name) const;
  /// A fresh instance of `name` (throws like at()).
  std::unique_ptr<Action> create(const std::string& name) const;
  /// The registered names, sorted.
  std::vector<std::string> names() const;
  /// The message for an unknown name, with "did you mean" and the known names.
  std::string unknown_message(const std::string& name) const;

 private:
  template <class T>
  static constexpr bool kIsAction =
      std::is_base_of_v<Action, T>&& detail::HasPorts<T>::value && !std::is_abstract_v<T>;

  template <class T>
  static void check_type() {
    static_assert(std::is_base_of_v<Action, T>,
                  "an action type must derive from selfsim::Action (or ClonableAction<T>)");
    static_assert(detail::HasPorts<T>::value,
                  "an action type must declare its parameters: `static PortList ports()`");
    static_assert(!std::is_abstract_v<T>,
                  "this action type does not implement every pure virtual of selfsim::Action: "
                  "applicable, valid_parameters, start, tick and clone (ClonableAction<T> "
                  "gives clone)");
  }

  std::map<std::string, ActionType> types_;
};

}  // namespace selfsim
