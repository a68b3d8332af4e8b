// Loading a scene file (docs/scene.md): settings, bodies, regions, objects, and the whole.
#include "engine/model/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "dsl/names.hpp"
#include "dsl/parser.hpp"
#include "engine/model/bodies.hpp"

namespace selfsim {

namespace {

// Full extent along local x.
double extent_x(const Shape& shape) {
  return shape.kind == ShapeKind::kBox ? shape.size.x() : 2 * shape.radius;
}

std::string stem_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

}  // namespace

std::string read_scene_name(const JsonValue& value) {
  const std::string name = value.as_string();
  bool ok = !std::isdigit(static_cast<unsigned char>(name[0]));
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) {
    value.fail(selfsim::quoted(name) +
               " is not a valid name (use letters, digits and _, not starting "
               "with a digit)");
  }
  if (is_reserved_word(name)) {
    value.fail(selfsim::quoted(name) +
               " is a word of the goal language and cannot name anything in a scene (goals "
               "could not refer to it)");
  }
  return name;
}

void SceneNames::add(const JsonValue& value, const std::string& name, const std::string& what) {
  const auto found = seen_.find(name);
  if (found != seen_.end()) {
    value.fail("the name " + selfsim::quoted(name) + " is already used by the " + found->second);
  }
  seen_[name] = what + " at " + value.pointer();
}

void SceneLoader::load_settings(const JsonValue& settings, std::string& root_agent_name,
                                JsonValue& root_agent_value) {
  settings.allow_only(
      {"frame_rate", "mind_depth", "visibility_threshold", "root_agent", "walking_speed"});
  if (settings.has("walking_speed")) {
    const JsonValue speed = settings.at("walking_speed");
    scene.walking_speed = speed.as_positive();
    if (scene.walking_speed < 0.1 || scene.walking_speed > 10) {
      speed.fail("expected a walking speed from 0.1 to 10 m/s, got " + speed.raw().dump());
    }
  }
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

void SceneLoader::load_bodies(const JsonValue& list) {
  for (const JsonValue& item : list.as_array()) {
    item.allow_only({"name", "shape", "pose"});
    StaticBody body;
    body.name = item.at("name").as_string();
    body.shape = read_shape(item.at("shape"));
    if (item.has("pose")) body.pose = read_pose(item.at("pose"));
    scene.bodies.push_back(body);
  }
}

void SceneLoader::load_regions(const JsonValue& list) {
  for (const JsonValue& item : list.as_array()) {
    item.allow_only({"name", "kind", "shape", "pose", "doors"});
    Region region;
    region.name = read_scene_name(item.at("name"));
    names.add(item.at("name"), region.name, "region");
    region.kind = item.string_or("kind", "area");
    region.shape = read_shape(item.at("shape"));
    if (item.has("pose")) region.pose = read_pose(item.at("pose"));
    scene.regions.push_back(region);
    if (item.has("doors")) load_doors(item.at("doors"), int(scene.regions.size()) - 1);
  }
  compute_region_parents();
  world.doors_closed.clear();
  for (const Door& door : scene.doors) world.doors_closed.push_back(door.closed ? 1 : 0);
}

// A region's parent is the smallest other region whose volume holds its bounding box.
void SceneLoader::compute_region_parents() {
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

int SceneLoader::find_region_named(const JsonValue& value) {
  return value.as_name_among(scene.region_names(), "region");
}

int SceneLoader::find_agent_named(const JsonValue& value) {
  return value.as_name_among(scene.agent_names(), "agent");
}

void SceneLoader::load_objects(const JsonValue& list) {
  const std::vector<JsonValue> items = list.as_array();
  std::map<int, std::vector<int>> in_region;  // region -> objects placed "in" it, in order
  for (const JsonValue& item : items) {
    item.allow_only({"id", "kind", "colour", "shape", "graspable", "pose", "in", "held_by"});
    ObjectModel object;
    object.id = read_scene_name(item.at("id"));
    names.add(item.at("id"), object.id, "object");
    object.kind = read_scene_name(item.at("kind"));
    object.colour = item.string_or("colour", "");
    object.shape = read_shape(item.at("shape"));
    object.graspable = item.bool_or("graspable", true);
    const int index = static_cast<int>(scene.objects.size());
    scene.objects.push_back(object);
    ObjectState state;
    const int placements =
        (item.has("pose") ? 1 : 0) + (item.has("in") ? 1 : 0) + (item.has("held_by") ? 1 : 0);
    if (placements != 1) {
      item.fail("object " + selfsim::quoted(object.id) + ": give exactly one of " +
                selfsim::quoted("pose") + ", " + selfsim::quoted("in") + " (a region) and " +
                selfsim::quoted("held_by"));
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

Scene load_scene(const std::string& path, const SceneLoadOptions& options) {
  const JsonDocument document = read_json_file(path, "the scene file");
  const JsonValue root = json_root(document);
  root.allow_only(
      {"$schema", "name", "description", "settings", "bodies", "regions", "objects", "agents"});
  auto scene = std::make_shared<SceneModel>();
  Scene out;
  SceneLoader loader{document, *scene, out.initial, {}, {}, options};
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
      root_agent_value.fail("the root agent " + selfsim::quoted(root_agent_name) +
                            " must be a robot");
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
