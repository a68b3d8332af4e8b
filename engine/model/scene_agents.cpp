// Loading a scene's agents: robots (URDF, sidecar, posture), humans (body, eyes, gaze), holds.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "engine/model/scene_loader.hpp"

namespace selfsim {

namespace {

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

Pose2 read_base(const JsonValue& value) {
  value.allow_only({"x", "y", "yaw", "yaw_deg"});
  Pose2 base;
  base.x = value.number_or("x", 0);
  base.y = value.number_or("y", 0);
  if (value.has("yaw") && value.has("yaw_deg"))
    value.fail("give only one of " + selfsim::quoted("yaw") + " and " + selfsim::quoted("yaw_deg"));
  if (value.has("yaw")) base.yaw = value.at("yaw").as_number();
  if (value.has("yaw_deg")) base.yaw = value.at("yaw_deg").as_number() * M_PI / 180;
  base.yaw = wrap_angle(base.yaw);
  return base;
}

}  // namespace

void SceneLoader::load_robot(const JsonValue& item, AgentModel& agent, AgentState& state) {
  item.allow_only({"name", "kind", "urdf", "sidecar", "base", "posture", "joints"});
  const std::string dir = directory_of(document.path);
  std::string paths[2];
  const char* fields[2] = {"urdf", "sidecar"};
  for (int i = 0; i < 2; ++i) {
    const JsonValue value = item.at(fields[i]);
    const std::string written = value.as_string();
    paths[i] = written[0] == '/' ? written : dir + written;
    const std::string problem = input_file_problem(paths[i]);
    if (!problem.empty()) {
      value.fail("cannot read " + selfsim::quoted(written) + " (" +
                 std::filesystem::path(paths[i]).lexically_normal().string() + "): " + problem);
    }
  }
  RobotLoadOptions robot_options;
  robot_options.packages = options.packages;
  agent.robot = RobotModel::load(paths[0], paths[1], robot_options);
  const RobotModel& robot = *agent.robot;
  agent.hands = static_cast<int>(robot.hands().size());
  agent.fov_horizontal_deg = robot.eyes().fov_horizontal_deg;
  agent.fov_vertical_deg = robot.eyes().fov_vertical_deg;
  agent.range = robot.eyes().range;
  state.joints = robot.home();
  if (item.has("posture")) {
    const JsonValue postures = item.at("posture");
    for (const std::string& hand_name : postures.keys()) {
      const JsonValue value = postures.at(hand_name);
      const NameLookup hand = look_up_name(hand_name, robot.hand_names(), "hand",
                                           "the robot has no hand " + selfsim::quoted(hand_name));
      if (!hand.found()) value.fail(hand.problem);
      const std::string name = value.as_string();
      const int posture = robot.find_posture(hand.index, name);
      if (posture < 0) {
        std::vector<std::string> known;
        for (const RobotPosture& p : robot.postures()) {
          if (p.hand == hand.index) known.push_back(p.name);
        }
        value.fail("hand " + selfsim::quoted(hand_name) + " has no posture " +
                   selfsim::quoted(name) + did_you_mean(name, known));
      }
      apply_posture(robot, posture, state.joints);
    }
  }
  if (item.has("joints")) {
    const JsonValue joints = item.at("joints");
    const std::vector<std::string> known = robot.moving_joint_names();
    for (const std::string& name : joints.keys()) {
      const JsonValue value = joints.at(name);
      const NameLookup found = look_up_name(
          name, known, "joint", "the robot has no moving joint " + selfsim::quoted(name));
      if (!found.found()) value.fail(found.problem);
      const int q = found.index;
      const double x = value.as_number();
      const RobotJoint& joint = robot.joint_for_q(q);
      if (x < joint.lower || x > joint.upper) {
        value.fail("value " + value.raw().dump() + " is outside the joint's limits [" +
                   format_number(joint.lower) + ", " + format_number(joint.upper) + "]");
      }
      state.joints[q] = x;
    }
  }
}

void SceneLoader::load_human(const JsonValue& item, AgentModel& agent, AgentState& state,
                             std::vector<std::pair<int, JsonValue>>& tracks) {
  item.allow_only({"name", "kind", "body", "eye_height", "fov_deg", "fov_vertical_deg", "range",
                   "gaze", "base", "hands"});
  if (item.has("body")) {
    const JsonValue body = item.at("body");
    body.allow_only({"torso_radius", "torso_height", "head_radius"});
    if (body.has("torso_radius")) agent.body.torso_radius = body.at("torso_radius").as_positive();
    if (body.has("torso_height")) agent.body.torso_height = body.at("torso_height").as_positive();
    if (body.has("head_radius")) agent.body.head_radius = body.at("head_radius").as_positive();
  }
  if (item.has("eye_height")) agent.body.eye_height = item.at("eye_height").as_positive();
  const double head_top = agent.body.torso_height + 2 * agent.body.head_radius;
  if (agent.body.eye_height < agent.body.torso_height || agent.body.eye_height > head_top) {
    (item.has("eye_height") ? item.at("eye_height") : item)
        .fail("the eye height " + format_number(agent.body.eye_height) +
              " must lie within the head (between the torso's top " +
              format_number(agent.body.torso_height) + " and the head's top " +
              format_number(head_top) + ")");
  }
  const auto read_fov = [&](const char* key, double& out) {
    if (!item.has(key)) return;
    const JsonValue value = item.at(key);
    out = value.as_positive();
    if (out > 360)
      value.fail("expected a field of view in degrees up to 360, got " + value.raw().dump());
  };
  read_fov("fov_deg", agent.fov_horizontal_deg);
  read_fov("fov_vertical_deg", agent.fov_vertical_deg);
  if (item.has("range")) agent.range = item.at("range").as_positive();
  if (item.has("hands")) {
    const JsonValue hands = item.at("hands");
    agent.hands = hands.as_int();
    if (agent.hands < 0 || agent.hands > 2) hands.fail("expected 0, 1 or 2 hands");
  }
  agent.gaze.mode = Gaze::Mode::kFixed;
  agent.gaze.yaw = state.base.yaw;
  if (item.has("gaze")) {
    const JsonValue gaze = item.at("gaze");
    gaze.allow_only({"yaw", "yaw_deg", "track"});
    const int given =
        (gaze.has("yaw") ? 1 : 0) + (gaze.has("yaw_deg") ? 1 : 0) + (gaze.has("track") ? 1 : 0);
    if (given != 1)
      gaze.fail("give exactly one of " + selfsim::quoted("yaw") + ", " +
                selfsim::quoted("yaw_deg") + " and " + selfsim::quoted("track"));
    if (gaze.has("yaw")) agent.gaze.yaw = wrap_angle(gaze.at("yaw").as_number());
    if (gaze.has("yaw_deg")) {
      agent.gaze.yaw = wrap_angle(gaze.at("yaw_deg").as_number() * M_PI / 180);
    }
    if (gaze.has("track")) {
      agent.gaze.mode = Gaze::Mode::kTrack;
      tracks.emplace_back(static_cast<int>(scene.agents.size()), gaze.at("track"));
    }
  }
  state.gaze_yaw = agent.gaze.yaw;
}

void SceneLoader::load_agents(const JsonValue& list) {
  std::vector<std::pair<int, JsonValue>> tracks;
  for (const JsonValue& item : list.as_array()) {
    AgentModel agent;
    AgentState state;
    agent.name = read_scene_name(item.at("name"));
    names.add(item.at("name"), agent.name, "agent");
    const JsonValue kind = item.at("kind");
    const std::string kind_name = kind.as_string();
    if (item.has("base")) state.base = read_base(item.at("base"));
    if (kind_name == "robot") {
      agent.kind = AgentModel::Kind::kRobot;
      load_robot(item, agent, state);
    } else if (kind_name == "human") {
      agent.kind = AgentModel::Kind::kHuman;
      load_human(item, agent, state, tracks);
    } else {
      kind.fail(unknown_name("agent kind", kind_name) + ": expected " + selfsim::quoted("robot") +
                " or " + selfsim::quoted("human") + did_you_mean(kind_name, {"robot", "human"}));
    }
    state.held.assign(agent.hands, -1);
    scene.agents.push_back(agent);
    world.agents.push_back(state);
  }
  for (auto& [agent, value] : tracks) {
    const int target = find_agent_named(value);
    if (target == agent) value.fail("an agent cannot track itself");
    scene.agents[agent].gaze.target = target;
  }
}

void SceneLoader::resolve_holds() {
  for (PendingHold& hold : holds) {
    const int agent = find_agent_named(hold.agent);
    const AgentModel& model = scene.agents[agent];
    const std::string hand_name = hold.hand.as_string();
    const NameLookup found = look_up_name(
        hand_name, scene.hand_names(agent), "hand",
        "agent " + selfsim::quoted(model.name) + " has no hand " + selfsim::quoted(hand_name));
    if (!found.found()) hold.hand.fail(found.problem);
    const int hand = found.index;
    if (world.agents[agent].held[hand] >= 0) {
      hold.hand.fail("hand " + selfsim::quoted(hand_name) + " of " + selfsim::quoted(model.name) +
                     " already holds " +
                     selfsim::quoted(scene.objects[world.agents[agent].held[hand]].id));
    }
    world.agents[agent].held[hand] = hold.object;
    world.objects[hold.object].holder = agent;
    world.objects[hold.object].hand = hand;
  }
}

}  // namespace selfsim
