// The Action interface the engine runs every action through: a const query side (applicability,
// parameter sets, expectations) asked of any state, and the acting side (start, tick, halt).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/action/expectation.hpp"
#include "engine/action/expected.hpp"
#include "engine/action/ports.hpp"
#include "engine/action/services.hpp"
#include "engine/action/status.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// An action's answer to start() and tick(): an explicit status with the reason on failure.
struct ActionResult {
  Status status = Status::kRunning;  ///< running, success or failure
  std::string reason;                ///< why it failed; empty otherwise
  static ActionResult running() { return {Status::kRunning, {}}; }
  static ActionResult success() { return {Status::kSuccess, {}}; }
  static ActionResult failure(std::string why) { return {Status::kFailure, std::move(why)}; }
};

/// Whether an action type can apply in a state, and why not.
struct Applicability {
  bool applicable = true;
  std::string reason;  ///< why not ("both hands are full"); empty when applicable
  static Applicability yes() { return {true, {}}; }
  static Applicability no(std::string why) { return {false, std::move(why)}; }
};

/// What an action may read of a state and nothing it could change: the constant scene, who
/// acts, the acting mind's believed world (const), the clock and the services. Applicability,
/// parameter sets and expectations are asked of this, so a search can ask them of any state.
struct ActionQuery {
  std::shared_ptr<const SceneModel> scene;
  int agent = -1;                            ///< the acting agent's index in the scene
  const WorldState* world = nullptr;         ///< the acting mind's believed world
  double dt = 1.0 / 30;                      ///< seconds per frame of the clock
  const ActionServices* services = nullptr;  ///< the planner and other services; may be null

  const SceneModel& scene_model() const { return *scene; }
  const WorldState& believed() const { return *world; }
  std::int64_t frame() const { return world->frame; }
  double time() const { return static_cast<double>(world->frame) * dt; }
  /// The service of type T the caller provided, or nullptr.
  template <class T>
  T* service() const {
    return services == nullptr ? nullptr : services->find<T>();
  }
};

/// What an action sees while it acts: the same as a query, but the believed world is writable
/// (the action moves the acting body in it), and a seed for its randomness.
struct ActionContext {
  std::shared_ptr<const SceneModel> scene;
  int agent = -1;               ///< the acting agent's index in the scene
  WorldState* world = nullptr;  ///< the acting mind's believed world; frame is world->frame
  double dt = 1.0 / 30;         ///< seconds per frame of the clock
  std::uint64_t seed = 0;       ///< for deterministic randomness
  const ActionServices* services = nullptr;  ///< the planner and other services; may be null

  const SceneModel& scene_model() const { return *scene; }
  WorldState& believed() const { return *world; }
  std::int64_t frame() const { return world->frame; }
  double time() const { return static_cast<double>(world->frame) * dt; }
  /// The service of type T the caller provided, or nullptr.
  template <class T>
  T* service() const {
    return services == nullptr ? nullptr : services->find<T>();
  }
  /// The same state read-only: what the query side of an action is asked with.
  ActionQuery query() const { return ActionQuery{scene, agent, world, dt, services}; }
};

/// Called with each valid parameter set; return false to stop the enumeration.
using ParameterVisitor = std::function<bool(const ActionParams&)>;

/// One instance of an action type: it plans on start(), advances one frame per tick(), and is
/// copied whole by clone() so a running action survives a simulator snapshot. It holds no
/// mutable service (a planner reaches it through the context), so copies share nothing.
class Action {
 public:
  virtual ~Action() = default;

  /// Can this action type apply in the queried state at all? Says why not.
  virtual Applicability applicable(const ActionQuery& query) const = 0;
  /// Visits, lazily and in a deterministic order, every parameter set valid in this state.
  virtual void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const = 0;
  /// The effects it states for `params`; the engine applies them when the action succeeds.
  virtual std::vector<Expectation> expectations(const ActionQuery& query,
                                                const ActionParams& params) const {
    (void)query;
    (void)params;
    return {};
  }

  /// Begins with `params` at the current frame without advancing it; running unless it is
  /// already done (instant actions) or cannot start (the reason says why).
  virtual ActionResult start(ActionContext& context, const ActionParams& params) = 0;
  /// Advances one frame of context.dt: moves the acting body in the believed world.
  virtual ActionResult tick(ActionContext& context) = 0;
  /// Stops a running action early (a behaviour tree halts its branch); the default does nothing.
  virtual void halt(ActionContext& context) { (void)context; }
  /// A full copy, running state (trajectory, progress) included.
  virtual std::unique_ptr<Action> clone() const = 0;
};

/// Implements clone() by the copy constructor: `class Grab : public ClonableAction<Grab>`, or
/// over a base of Action's: `class Turn : public ClonableAction<Turn, MotionAction>`.
template <class Derived, class Base = Action>
class ClonableAction : public Base {
  static_assert(std::is_base_of_v<Action, Base>, "the base of an action must derive from Action");

 public:
  std::unique_ptr<Action> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

/// Every parameter set `action` finds valid in the queried state, at most `limit` of them.
std::vector<ActionParams> all_valid_parameters(const Action& action, const ActionQuery& query,
                                               std::size_t limit = 1000);

}  // namespace selfsim
