// Loading a scene file (docs/scene.md) and the SceneModel's look-ups.
#include "engine/model/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "dsl/input_file.hpp"
#include "dsl/parser.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/json_input.hpp"

namespace selfsim {

namespace {

// Half the extent of an upright shape along its local z.
double half_height(const Shape& shape) {
  switch (shape.kind) {
    case ShapeKind::kBox:
      return shape.size.z() / 2;
    case ShapeKind::kSphere:
      return shape.radius;
    case ShapeKind::kCylinder:
      return shape.length / 2;
    case ShapeKind::kCapsule:
      return shape.length / 2 + shape.radius;
  }
  return 0;
}

// Full extent along local x.
double extent_x(const Shape& shape) {
  return shape.kind == ShapeKind::kBox ? shape.size.x() : 2 * shape.radius;
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string stem_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

std::string with_suggestion(const std::string& message, const std::string& word,
                            const std::vector<std::string>& candidates) {
  const std::string suggestion = closest_match(word, candidates);
  return suggestion.empty() ? message : message + " (did you mean \"" + suggestion + "\"?)";
}

// Names goals refer to: letters, digits and '_', not starting with a digit.
std::string read_name(const JsonValue& value) {
  const std::string name = value.as_string();
  bool ok = !std::isdigit(static_cast<unsigned char>(name[0]));
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) {
    value.fail("\"" + name +
               "\" is not a valid name (use letters, digits and _, not starting "
               "with a digit)");
  }
  if (is_reserved_word(name)) {
    value.fail("\"" + name +
               "\" is a word of the goal language and cannot name anything in a scene (goals "
               "could not refer to it)");
  }
  return name;
}

Pose2 read_base(const JsonValue& value) {
  value.allow_only({"x", "y", "yaw", "yaw_deg"});
  Pose2 base;
  base.x = value.number_or("x", 0);
  base.y = value.number_or("y", 0);
  if (value.has("yaw") && value.has("yaw_deg"))
    value.fail("give only one of \"yaw\" and \"yaw_deg\"");
  if (value.has("yaw")) base.yaw = value.at("yaw").as_number();
  if (value.has("yaw_deg")) base.yaw = value.at("yaw_deg").as_number() * M_PI / 180;
  base.yaw = wrap_angle(base.yaw);
  return base;
}

// One name space for agents, objects and regions, so a goal's name means one thing.
class NameRegistry {
 public:
  void add(const JsonValue& value, const std::string& name, const std::string& what) {
    const auto found = seen_.find(name);
    if (found != seen_.end()) {
      value.fail("the name \"" + name + "\" is already used by the " + found->second);
    }
    seen_[name] = what + " at " + value.pointer();
  }

 private:
  std::map<std::string, std::string> seen_;
};

struct Loader {
  const JsonDocument& document;
  SceneModel& scene;
  WorldState& world;
  NameRegistry names;

  void load_settings(const JsonValue& settings, std::string& root_agent_name,
                     JsonValue& root_agent_value) {
    settings.allow_only({"frame_rate", "mind_depth", "visibility_threshold", "root_agent"});
    if (settings.has("frame_rate")) {
      const JsonValue rate = settings.at("frame_rate");
      scene.frame_rate = rate.as_positive();
      if (scene.frame_rate < 1 || scene.frame_rate > 1000) {
        rate.fail("expected a frame rate from 1 to 1000 frames a second, got " + rate.raw().dump());
      }
    }
    if (settings.has("mind_depth")) {
      const JsonValue depth = settings.at("mind_depth");
      scene.mind_depth = depth.as_int();
      if (scene.mind_depth < 0 || scene.mind_depth > 8) {
        depth.fail("expected a mind depth from 0 to 8, got " + depth.raw().dump());
      }
    }
    if (settings.has("visibility_threshold")) {
      const JsonValue threshold = settings.at("visibility_threshold");
      scene.visibility_threshold = threshold.as_number();
      if (!(scene.visibility_threshold > 0 && scene.visibility_threshold <= 1)) {
        threshold.fail("expected a fraction in (0, 1], got " + threshold.raw().dump());
      }
    }
    if (settings.has("root_agent")) {
      root_agent_value = settings.at("root_agent");
      root_agent_name = root_agent_value.as_string();
    }
  }

  void load_bodies(const JsonValue& list) {
    for (const JsonValue& item : list.as_array()) {
      item.allow_only({"name", "shape", "pose"});
      StaticBody body;
      body.name = item.at("name").as_string();
      body.shape = read_shape(item.at("shape"));
      if (item.has("pose")) body.pose = read_pose(item.at("pose"));
      scene.bodies.push_back(body);
    }
  }

  void load_regions(const JsonValue& list) {
    for (const JsonValue& item : list.as_array()) {
      item.allow_only({"name", "kind", "shape", "pose"});
      Region region;
      region.name = read_name(item.at("name"));
      names.add(item.at("name"), region.name, "region");
      region.kind = item.string_or("kind", "area");
      region.shape = read_shape(item.at("shape"));
      if (item.has("pose")) region.pose = read_pose(item.at("pose"));
      scene.regions.push_back(region);
    }
    compute_region_parents();
  }

  // A region's parent is the smallest other region whose volume holds its bounding box.
  void compute_region_parents() {
    for (Region& region : scene.regions) {
      const Aabb box = bounding_box(PlacedShape{region.shape, region.pose, {}});
      double best = INFINITY;
      for (int other = 0; other < static_cast<int>(scene.regions.size()); ++other) {
        const Region& candidate = scene.regions[other];
        if (&candidate == &region) continue;
        const double candidate_volume = region_volume(candidate);
        if (candidate_volume <= region_volume(region) || candidate_volume >= best) continue;
        const PlacedShape placed{candidate.shape, candidate.pose, {}};
        bool inside = true;
        for (int corner = 0; corner < 8 && inside; ++corner) {
          const Vec3 point((corner & 1) ? box.max.x() : box.min.x(),
                           (corner & 2) ? box.max.y() : box.min.y(),
                           (corner & 4) ? box.max.z() : box.min.z());
          inside = contains(placed, point);
        }
        if (inside) {
          best = candidate_volume;
          region.parent = other;
        }
      }
    }
  }

  int find_region_named(const JsonValue& value) {
    const std::string name = value.as_string();
    const int region = scene.find_region(name);
    if (region < 0) {
      std::vector<std::string> regions;
      for (const Region& r : scene.regions) regions.push_back(r.name);
      value.fail(with_suggestion("unknown region \"" + name + "\"", name, regions));
    }
    return region;
  }

  int find_agent_named(const JsonValue& value) {
    const std::string name = value.as_string();
    const int agent = scene.find_agent(name);
    if (agent < 0) {
      std::vector<std::string> agents;
      for (const AgentModel& a : scene.agents) agents.push_back(a.name);
      value.fail(with_suggestion("unknown agent \"" + name + "\"", name, agents));
    }
    return agent;
  }

  // Objects are read before agents; placements that name agents are resolved afterwards.
  struct PendingHold {
    int object;
    JsonValue agent;
    JsonValue hand;
  };
  std::vector<PendingHold> holds;

  void load_objects(const JsonValue& list) {
    const std::vector<JsonValue> items = list.as_array();
    std::map<int, std::vector<int>> in_region;  // region -> objects placed "in" it, in order
    for (const JsonValue& item : items) {
      item.allow_only({"id", "kind", "colour", "shape", "graspable", "pose", "in", "held_by"});
      ObjectModel object;
      object.id = read_name(item.at("id"));
      names.add(item.at("id"), object.id, "object");
      object.kind = read_name(item.at("kind"));
      object.colour = item.string_or("colour", "");
      object.shape = read_shape(item.at("shape"));
      object.graspable = item.bool_or("graspable", true);
      const int index = static_cast<int>(scene.objects.size());
      scene.objects.push_back(object);
      ObjectState state;
      const int placements =
          (item.has("pose") ? 1 : 0) + (item.has("in") ? 1 : 0) + (item.has("held_by") ? 1 : 0);
      if (placements != 1) {
        item.fail("object \"" + object.id +
                  "\": give exactly one of \"pose\", \"in\" (a region) and \"held_by\"");
      }
      if (item.has("pose")) state.pose = read_pose(item.at("pose"));
      if (item.has("in")) in_region[find_region_named(item.at("in"))].push_back(index);
      if (item.has("held_by")) {
        const JsonValue held = item.at("held_by");
        held.allow_only({"agent", "hand"});
        holds.push_back({index, held.at("agent"), held.at("hand")});
      }
      world.objects.push_back(state);
    }
    // Objects "in" a region rest on its floor, spread evenly along its local x axis.
    for (const auto& [region_index, objects] : in_region) {
      const Region& region = scene.regions[region_index];
      const double extent = extent_x(region.shape);
      const double floor = -half_height(region.shape);
      for (std::size_t k = 0; k < objects.size(); ++k) {
        const double x = (k + 0.5) * extent / objects.size() - extent / 2;
        const Shape& shape = scene.objects[objects[k]].shape;
        Pose local = Pose::Identity();
        local.translation() = Vec3(x, 0, floor + half_height(shape));
        world.objects[objects[k]].pose = region.pose * local;
      }
    }
  }

  void load_robot(const JsonValue& item, AgentModel& agent, AgentState& state) {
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
        value.fail("cannot read \"" + written + "\" (" +
                   std::filesystem::path(paths[i]).lexically_normal().string() + "): " + problem);
      }
    }
    agent.robot = RobotModel::load(paths[0], paths[1]);
    const RobotModel& robot = *agent.robot;
    agent.hands = static_cast<int>(robot.hands().size());
    agent.fov_horizontal_deg = robot.eyes().fov_horizontal_deg;
    agent.fov_vertical_deg = robot.eyes().fov_vertical_deg;
    agent.range = robot.eyes().range;
    state.joints = robot.home();
    if (item.has("posture")) {
      const JsonValue postures = item.at("posture");
      std::vector<std::string> hands;
      for (const RobotHand& hand : robot.hands()) hands.push_back(hand.name);
      for (const std::string& hand_name : postures.keys()) {
        const JsonValue value = postures.at(hand_name);
        const int hand = robot.find_hand(hand_name);
        if (hand < 0) {
          value.fail(
              with_suggestion("the robot has no hand \"" + hand_name + "\"", hand_name, hands));
        }
        const std::string name = value.as_string();
        const int posture = robot.find_posture(hand, name);
        if (posture < 0) {
          std::vector<std::string> known;
          for (const RobotPosture& p : robot.postures()) {
            if (p.hand == hand) known.push_back(p.name);
          }
          value.fail(with_suggestion("hand \"" + hand_name + "\" has no posture \"" + name + "\"",
                                     name, known));
        }
        apply_posture(robot, posture, state.joints);
      }
    }
    if (item.has("joints")) {
      const JsonValue joints = item.at("joints");
      std::vector<std::string> known;
      for (int q = 0; q < robot.dof(); ++q) known.push_back(robot.joint_for_q(q).name);
      for (const std::string& name : joints.keys()) {
        const JsonValue value = joints.at(name);
        const auto found = std::find(known.begin(), known.end(), name);
        if (found == known.end()) {
          value.fail(
              with_suggestion("the robot has no moving joint \"" + name + "\"", name, known));
        }
        const int q = static_cast<int>(found - known.begin());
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

  void load_human(const JsonValue& item, AgentModel& agent, AgentState& state,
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
      if (given != 1) gaze.fail("give exactly one of \"yaw\", \"yaw_deg\" and \"track\"");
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

  void load_agents(const JsonValue& list) {
    std::vector<std::pair<int, JsonValue>> tracks;
    for (const JsonValue& item : list.as_array()) {
      AgentModel agent;
      AgentState state;
      agent.name = read_name(item.at("name"));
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
        kind.fail(with_suggestion(
            "unknown agent kind \"" + kind_name + "\": expected \"robot\" or \"human\"", kind_name,
            {"robot", "human"}));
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

  void resolve_holds() {
    for (PendingHold& hold : holds) {
      const int agent = find_agent_named(hold.agent);
      const AgentModel& model = scene.agents[agent];
      int hand = -1;
      std::vector<std::string> hands;
      if (model.kind == AgentModel::Kind::kRobot) {
        for (const RobotHand& h : model.robot->hands()) hands.push_back(h.name);
      } else {
        hands = {"left", "right"};
        hands.resize(model.hands);
      }
      const std::string hand_name = hold.hand.as_string();
      for (int h = 0; h < static_cast<int>(hands.size()); ++h) {
        if (hands[h] == hand_name) hand = h;
      }
      if (hand < 0) {
        hold.hand.fail(with_suggestion(
            "agent \"" + model.name + "\" has no hand \"" + hand_name + "\"", hand_name, hands));
      }
      if (world.agents[agent].held[hand] >= 0) {
        hold.hand.fail("hand \"" + hand_name + "\" of \"" + model.name + "\" already holds \"" +
                       scene.objects[world.agents[agent].held[hand]].id + "\"");
      }
      world.agents[agent].held[hand] = hold.object;
      world.objects[hold.object].holder = agent;
      world.objects[hold.object].hand = hand;
    }
  }
};

}  // namespace

Scene load_scene(const std::string& path) {
  const JsonDocument document = read_json_file(path, "the scene file");
  const JsonValue root = json_root(document);
  root.allow_only(
      {"$schema", "name", "description", "settings", "bodies", "regions", "objects", "agents"});
  auto scene = std::make_shared<SceneModel>();
  Scene out;
  Loader loader{document, *scene, out.initial, {}, {}};
  scene->path = path;
  scene->name = root.has("name") ? root.at("name").as_string() : stem_of(path);
  if (root.has("description")) root.at("description").as_string();
  std::string root_agent_name;
  JsonValue root_agent_value = root;
  if (root.has("settings"))
    loader.load_settings(root.at("settings"), root_agent_name, root_agent_value);
  if (root.has("bodies")) loader.load_bodies(root.at("bodies"));
  if (root.has("regions")) loader.load_regions(root.at("regions"));
  if (root.has("objects")) loader.load_objects(root.at("objects"));
  loader.load_agents(root.at("agents"));
  if (scene->agents.empty()) root.at("agents").fail("a scene needs at least one agent");
  loader.resolve_holds();
  if (!root_agent_name.empty()) {
    scene->root_agent = loader.find_agent_named(root_agent_value);
    if (scene->agents[scene->root_agent].kind != AgentModel::Kind::kRobot) {
      root_agent_value.fail("the root agent \"" + root_agent_name + "\" must be a robot");
    }
  }
  // The mind tree grows as agents^depth and every frame updates all of it: refuse trees that
  // could not be built, rather than run out of memory later. The observer's root models every
  // agent; each modelled mind models the others.
  const double agents = static_cast<double>(scene->agents.size());
  double minds = 1;
  double level = agents;
  for (int d = 1; d <= scene->mind_depth; ++d, level *= agents - 1) minds += level;
  if (minds > kMaxMinds) {
    const JsonValue depth = root.has("settings") && root.at("settings").has("mind_depth")
                                ? root.at("settings").at("mind_depth")
                                : root;
    depth.fail("a mind depth of " + std::to_string(scene->mind_depth) + " with " +
               std::to_string(scene->agents.size()) + " agents makes " + format_number(minds) +
               " minds, more than " + std::to_string(kMaxMinds) + ": lower the depth");
  }
  out.initial.frame = 0;
  update_gazes(*scene, out.initial);
  apply_holding(*scene, out.initial);
  out.model = scene;
  return out;
}

}  // namespace selfsim
