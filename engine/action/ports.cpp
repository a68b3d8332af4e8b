// Ports, parameter sets and their checks against declared ports and a scene.
#include "engine/action/ports.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"
#include "dsl/numbers.hpp"

namespace selfsim {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::optional<double> parse_number(const std::string& text) {
  // Decimal only (no hex, inf or nan); within a million, as in scenes: 1e300 seconds would
  // overflow the frame count.
  const std::optional<double> value = parse_decimal(text);
  if (!value || !(std::abs(*value) <= 1e6)) return std::nullopt;
  return value;
}

std::optional<Pose2> parse_pose(const std::string& text) {
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(spaced);
  std::vector<double> numbers;
  std::string word;
  while (in >> word) {
    const std::optional<double> number = parse_number(word);
    if (!number) return std::nullopt;
    numbers.push_back(*number);
  }
  if (numbers.size() != 3) return std::nullopt;
  return Pose2{numbers[0], numbers[1], wrap_angle(numbers[2] * kPi / 180.0)};
}

// Decimal digits only, at most 2^64-1: a seed is written as it is used, never rounded.
std::optional<std::uint64_t> parse_seed(const std::string& text) {
  if (text.empty() || text.size() > 20) return std::nullopt;
  std::uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (UINT64_MAX - digit) / 10) return std::nullopt;
    value = value * 10 + digit;
  }
  return value;
}

Expected<int> resolve(const std::string& kind, const std::string& name,
                      const std::vector<std::string>& names) {
  const NameLookup found = look_up_name(name, names, kind, "no " + kind + " " + quoted(name));
  if (found.found()) return found.index;
  return Unexpected{found.problem};
}

}  // namespace

const char* port_type_name(PortType type) {
  switch (type) {
    case PortType::kObject:
      return "object";
    case PortType::kHand:
      return "hand";
    case PortType::kPosture:
      return "posture";
    case PortType::kRegion:
      return "region";
    case PortType::kAgent:
      return "agent";
    case PortType::kTarget:
      return "target";
    case PortType::kSeconds:
      return "seconds";
    case PortType::kAngle:
      return "angle";
    case PortType::kPose:
      return "pose";
    case PortType::kNumber:
      return "number";
    case PortType::kText:
      return "text";
    case PortType::kSeed:
      return "seed";
  }
  return "?";
}

PortSpec port(std::string key, PortType type, std::string description) {
  return PortSpec{std::move(key), type, std::move(description), true, "", ""};
}

PortSpec optional_port(std::string key, PortType type, std::string description) {
  return PortSpec{std::move(key), type, std::move(description), false, "", ""};
}

PortSpec choice_port(std::string choice, std::string key, PortType type, std::string description) {
  return PortSpec{std::move(key), type, std::move(description), false, std::move(choice), ""};
}

Expected<std::string> ActionParams::text(const std::string& key) const {
  const auto found = values_.find(key);
  if (found == values_.end()) return Unexpected{"missing parameter " + quoted(key)};
  return found->second;
}

Expected<double> ActionParams::number(const std::string& key) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  const std::optional<double> number = parse_number(value.value());
  if (!number)
    return Unexpected{"parameter " + quoted(key) + " is not a number: " + quoted(value.value())};
  return *number;
}

Expected<std::uint64_t> ActionParams::seed(const std::string& key) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  const std::optional<std::uint64_t> seed = parse_seed(value.value());
  if (!seed)
    return Unexpected{"parameter " + quoted(key) + " is not a seed: " + quoted(value.value())};
  return *seed;
}

Expected<Pose2> ActionParams::pose(const std::string& key) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  const std::optional<Pose2> pose = parse_pose(value.value());
  if (!pose) {
    return Unexpected{"parameter " + quoted(key) +
                      " is not a pose `X Y YAW_DEG`: " + quoted(value.value())};
  }
  return *pose;
}

Expected<int> ActionParams::object(const std::string& key, const SceneModel& scene) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  return resolve("object", value.value(), scene.object_names());
}

Expected<int> ActionParams::region(const std::string& key, const SceneModel& scene) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  return resolve("region", value.value(), scene.region_names());
}

Expected<int> ActionParams::agent(const std::string& key, const SceneModel& scene) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  return resolve("agent", value.value(), scene.agent_names());
}

Expected<int> ActionParams::hand(const std::string& key, const SceneModel& scene, int agent) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  return resolve("hand", value.value(), scene.hand_names(agent));
}

Expected<int> ActionParams::posture(const std::string& key, const SceneModel& scene, int agent,
                                    int hand) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  if (agent < 0 || agent >= static_cast<int>(scene.agents.size()) || !scene.agents[agent].robot) {
    return Unexpected{"postures need a robot"};
  }
  const std::vector<RobotPosture>& postures = scene.agents[agent].robot->postures();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < postures.size(); ++i) {
    if (postures[i].hand != hand) continue;
    if (postures[i].name == value.value()) return static_cast<int>(i);
    names.push_back(postures[i].name);
  }
  return Unexpected{"no posture " + quoted(value.value()) + " for this hand" +
                    did_you_mean(value.value(), names)};
}

std::string ActionParams::to_string() const {
  std::string text;
  for (const auto& [key, value] : values_) {
    if (!text.empty()) text += ' ';
    text += key + "=" + value;
  }
  return text;
}

std::string check_port_value(const PortSpec& spec, const std::string& value,
                             const SceneModel* scene, int agent) {
  switch (spec.type) {
    case PortType::kSeconds: {
      const std::optional<double> number = parse_number(value);
      if (!number || *number < 0) {
        return "expected seconds (a number from 0 to 1000000), got " + quoted(value);
      }
      return "";
    }
    case PortType::kAngle:
    case PortType::kNumber:
      if (!parse_number(value)) {
        return "expected a number from -1000000 to 1000000, got " + quoted(value);
      }
      return "";
    case PortType::kPose:
      if (!parse_pose(value)) {
        return "expected a pose `X Y YAW_DEG` (numbers within 1000000), got " + quoted(value);
      }
      return "";
    case PortType::kText:
      return "";
    case PortType::kSeed:
      if (!parse_seed(value)) {
        return "expected a seed (a decimal integer from 0 to 18446744073709551615), got " +
               quoted(value);
      }
      return "";
    default:
      break;
  }
  if (value.empty()) return std::string("expected ") + port_type_name(spec.type) + " name";
  if (scene == nullptr) return "";
  const auto check = [&](const char* kind, const std::vector<std::string>& names) {
    const Expected<int> found = resolve(kind, value, names);
    return found.ok() ? std::string() : found.error();
  };
  switch (spec.type) {
    case PortType::kObject:
      return check("object", scene->object_names());
    case PortType::kRegion:
      return check("region", scene->region_names());
    case PortType::kAgent:
      return check("agent", scene->agent_names());
    case PortType::kHand:
      if (agent < 0) return "";
      return check("hand", scene->hand_names(agent));
    case PortType::kPosture: {
      if (agent < 0 || agent >= static_cast<int>(scene->agents.size()) ||
          !scene->agents[agent].robot) {
        return "";
      }
      std::vector<std::string> names;
      for (const RobotPosture& posture : scene->agents[agent].robot->postures()) {
        if (!look_up_name(posture.name, names, "").found()) names.push_back(posture.name);
      }
      return check("posture", names);
    }
    case PortType::kTarget: {
      std::vector<std::string> names = scene->object_names();
      for (const std::string& name : scene->agent_names()) names.push_back(name);
      for (const std::string& name : scene->region_names()) names.push_back(name);
      return check("object, agent or region", names);
    }
    default:
      return "";
  }
}

std::string check_params(const PortList& ports, const ActionParams& params, const SceneModel* scene,
                         int agent, std::string* bad_key) {
  std::vector<std::string> keys;
  for (const PortSpec& spec : ports) keys.push_back(spec.key);
  const auto fail = [&](const std::string& key, std::string message) {
    if (bad_key != nullptr) *bad_key = key;
    return message;
  };
  for (const auto& [key, value] : params.values()) {
    const NameLookup found = look_up_name(key, keys, "parameter");
    const int index = found.index;
    if (!found.found()) {
      std::string known;
      for (const std::string& k : keys) known += (known.empty() ? "" : ", ") + k;
      return fail(key, unknown_name("parameter", key) +
                           (known.empty() ? " (this action takes none)"
                                          : " (this action takes: " + known + ")") +
                           did_you_mean(key, keys));
    }
    // A blackboard reference (`{target}`) is resolved, and its value checked, at tick.
    const bool reference = value.size() >= 2 && value.front() == '{' && value.back() == '}';
    const std::string problem =
        reference ? std::string() : check_port_value(ports[index], value, scene, agent);
    if (!problem.empty()) return fail(key, "parameter " + quoted(key) + ": " + problem);
  }
  for (const PortSpec& spec : ports) {
    if (spec.required && !params.has(spec.key)) {
      return fail(spec.key, "missing parameter " + quoted(spec.key) + " (" +
                                port_type_name(spec.type) + ": " + spec.description + ")");
    }
  }
  // Choices: exactly one port of each.
  for (const PortSpec& spec : ports) {
    if (spec.choice.empty()) continue;
    std::vector<std::string> members;
    int given = 0;
    for (const PortSpec& other : ports) {
      if (other.choice != spec.choice) continue;
      members.push_back(quoted(other.key));
      given += params.has(other.key) ? 1 : 0;
    }
    if (members.front() != quoted(spec.key)) continue;  // each choice once
    if (given != 1) {
      std::string list;
      for (std::size_t i = 0; i < members.size(); ++i) {
        list += (i == 0 ? "" : i + 1 == members.size() ? " and " : ", ") + members[i];
      }
      return fail(spec.key,
                  "give exactly one of " + list +
                      (given == 0 ? " (none given)" : " (" + std::to_string(given) + " given)"));
    }
  }
  return "";
}

}  // namespace selfsim
