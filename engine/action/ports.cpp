// Ports, parameter sets and their checks against declared ports and a scene.
#include "engine/action/ports.hpp"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "dsl/diagnostics.hpp"

namespace selfsim {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  // Within a million, as in scenes: 1e300 seconds would overflow the frame count.
  if (end != text.c_str() + text.size() || !(std::abs(value) <= 1e6)) return std::nullopt;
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

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string close = closest_match(word, candidates);
  return close.empty() ? std::string() : " (did you mean '" + close + "'?)";
}

std::vector<std::string> object_names(const SceneModel& scene) {
  std::vector<std::string> names;
  for (const ObjectModel& object : scene.objects) names.push_back(object.id);
  return names;
}

std::vector<std::string> region_names(const SceneModel& scene) {
  std::vector<std::string> names;
  for (const Region& region : scene.regions) names.push_back(region.name);
  return names;
}

std::vector<std::string> agent_names(const SceneModel& scene) {
  std::vector<std::string> names;
  for (const AgentModel& agent : scene.agents) names.push_back(agent.name);
  return names;
}

}  // namespace

std::vector<std::string> hand_names(const SceneModel& scene, int agent) {
  std::vector<std::string> names;
  if (agent < 0 || agent >= static_cast<int>(scene.agents.size())) return names;
  const AgentModel& model = scene.agents[agent];
  if (model.robot) {
    for (const RobotHand& hand : model.robot->hands()) names.push_back(hand.name);
  } else {
    const char* human[] = {"left", "right"};
    for (int i = 0; i < model.hands && i < 2; ++i) names.push_back(human[i]);
  }
  return names;
}

namespace {

int index_of(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Expected<int> resolve(const std::string& kind, const std::string& name,
                      const std::vector<std::string>& names) {
  const int index = index_of(names, name);
  if (index >= 0) return index;
  return Unexpected{"no " + kind + " '" + name + "'" + suggestion(name, names)};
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
  }
  return "?";
}

PortSpec port(std::string key, PortType type, std::string description) {
  return PortSpec{std::move(key), type, std::move(description), true, ""};
}

PortSpec optional_port(std::string key, PortType type, std::string description) {
  return PortSpec{std::move(key), type, std::move(description), false, ""};
}

PortSpec choice_port(std::string choice, std::string key, PortType type, std::string description) {
  return PortSpec{std::move(key), type, std::move(description), false, std::move(choice)};
}

Expected<std::string> ActionParams::text(const std::string& key) const {
  const auto found = values_.find(key);
  if (found == values_.end()) return Unexpected{"missing parameter '" + key + "'"};
  return found->second;
}

Expected<double> ActionParams::number(const std::string& key) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  const std::optional<double> number = parse_number(value.value());
  if (!number)
    return Unexpected{"parameter '" + key + "' is not a number: '" + value.value() + "'"};
  return *number;
}

Expected<Pose2> ActionParams::pose(const std::string& key) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  const std::optional<Pose2> pose = parse_pose(value.value());
  if (!pose) {
    return Unexpected{"parameter '" + key + "' is not a pose 'X Y YAW_DEG': '" + value.value() +
                      "'"};
  }
  return *pose;
}

Expected<int> ActionParams::object(const std::string& key, const SceneModel& scene) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  return resolve("object", value.value(), object_names(scene));
}

Expected<int> ActionParams::region(const std::string& key, const SceneModel& scene) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  return resolve("region", value.value(), region_names(scene));
}

Expected<int> ActionParams::agent(const std::string& key, const SceneModel& scene) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  return resolve("agent", value.value(), agent_names(scene));
}

Expected<int> ActionParams::hand(const std::string& key, const SceneModel& scene, int agent) const {
  const Expected<std::string> value = text(key);
  if (!value.ok()) return Unexpected{value.error()};
  return resolve("hand", value.value(), hand_names(scene, agent));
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
  return Unexpected{"no posture '" + value.value() + "' for this hand" +
                    suggestion(value.value(), names)};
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
        return "expected seconds (a number from 0 to 1000000), got '" + value + "'";
      }
      return "";
    }
    case PortType::kAngle:
    case PortType::kNumber:
      if (!parse_number(value)) {
        return "expected a number from -1000000 to 1000000, got '" + value + "'";
      }
      return "";
    case PortType::kPose:
      if (!parse_pose(value)) {
        return "expected a pose 'X Y YAW_DEG' (numbers within 1000000), got '" + value + "'";
      }
      return "";
    case PortType::kText:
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
      return check("object", object_names(*scene));
    case PortType::kRegion:
      return check("region", region_names(*scene));
    case PortType::kAgent:
      return check("agent", agent_names(*scene));
    case PortType::kHand:
      if (agent < 0) return "";
      return check("hand", hand_names(*scene, agent));
    case PortType::kPosture: {
      if (agent < 0 || agent >= static_cast<int>(scene->agents.size()) ||
          !scene->agents[agent].robot) {
        return "";
      }
      std::vector<std::string> names;
      for (const RobotPosture& posture : scene->agents[agent].robot->postures()) {
        if (index_of(names, posture.name) < 0) names.push_back(posture.name);
      }
      return check("posture", names);
    }
    case PortType::kTarget: {
      std::vector<std::string> names = object_names(*scene);
      for (const std::string& name : agent_names(*scene)) names.push_back(name);
      for (const std::string& name : region_names(*scene)) names.push_back(name);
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
    const int index = index_of(keys, key);
    if (index < 0) {
      std::string known;
      for (const std::string& k : keys) known += (known.empty() ? "" : ", ") + k;
      return fail(
          key, "unknown parameter '" + key + "'" + suggestion(key, keys) +
                   (known.empty() ? "; this action takes none" : "; this action takes: " + known));
    }
    const std::string problem = check_port_value(ports[index], value, scene, agent);
    if (!problem.empty()) return fail(key, "parameter '" + key + "': " + problem);
  }
  for (const PortSpec& spec : ports) {
    if (spec.required && !params.has(spec.key)) {
      return fail(spec.key, "missing parameter '" + spec.key + "' (" + port_type_name(spec.type) +
                                ": " + spec.description + ")");
    }
  }
  // Choices: exactly one port of each.
  for (const PortSpec& spec : ports) {
    if (spec.choice.empty()) continue;
    std::vector<std::string> members;
    int given = 0;
    for (const PortSpec& other : ports) {
      if (other.choice != spec.choice) continue;
      members.push_back("'" + other.key + "'");
      given += params.has(other.key) ? 1 : 0;
    }
    if (members.front() != "'" + spec.key + "'") continue;  // each choice once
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
