// Typed ports of action types and the parameter sets checked and resolved against them.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/action/expected.hpp"
#include "engine/model/geometry.hpp"
#include "engine/model/scene.hpp"

namespace selfsim {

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
  kSeed,     ///< a random seed: a decimal integer from 0 to 2^64-1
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
  /// The value an optional port takes when a tree leaves it out, if it has one ("" if not);
  /// written as the port's `default` in BehaviorTree.CPP models.
  std::string default_value;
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
  /// A seed (seed ports): a decimal integer from 0 to 2^64-1.
  Expected<std::uint64_t> seed(const std::string& key) const;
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

}  // namespace selfsim
