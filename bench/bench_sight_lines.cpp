// Sight-line speed: our SightIndex against FCL's thin-capsule stopgap, on the same lines.
#include <fcl/fcl.h>
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/perception.hpp"
#include "engine/sight/sight.hpp"

using selfsim::PlacedShape;
using selfsim::Pose;
using selfsim::Shape;
using selfsim::ShapeOwner;
using selfsim::SightIgnore;
using selfsim::SightIndex;
using selfsim::Vec3;

namespace {

// One query: a segment and what may not block it (the target's shapes).
struct Line {
  Vec3 from;
  Vec3 to;
  SightIgnore ignore;
};

// An eye and the head it sits in (which never blocks its own lines).
struct Eye {
  Vec3 at;
  ShapeOwner head;
};

// Shapes and the eyes that look at them.
struct BenchScene {
  std::string name;
  std::vector<PlacedShape> shapes;
  std::vector<Eye> eyes;
};

PlacedShape place(Shape shape, const Vec3& at, ShapeOwner owner, double yaw = 0, double tilt = 0) {
  PlacedShape placed;
  placed.shape = shape;
  placed.pose.linear() =
      (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(tilt, Vec3::UnitX()))
          .toRotationMatrix();
  placed.pose.translation() = at;
  placed.owner = owner;
  return placed;
}

// A room like the competitive game's, 30 primitives: a table, four occluders, two walls, a
// stool, four objects, a human (torso, head) and a robot of 17 link primitives; two eyes.
BenchScene synthetic_scene() {
  using Kind = ShapeOwner::Kind;
  BenchScene scene;
  scene.name = "synthetic (30 primitives)";
  auto& s = scene.shapes;
  int body = 0;
  s.push_back(place(Shape::box(3, 1.2, 0.75), Vec3(0, 0, 0.375), {Kind::kStatic, body++, 0}));
  for (double x : {-1.0, 1.0}) {
    for (double y : {-0.9, 0.9}) {
      s.push_back(place(Shape::box(0.8, 0.05, 0.9), Vec3(x, y, 1.2), {Kind::kStatic, body++, 0}));
    }
  }
  s.push_back(place(Shape::box(6, 0.1, 2.5), Vec3(0, 3, 1.25), {Kind::kStatic, body++, 0}));
  s.push_back(place(Shape::box(0.1, 6, 2.5), Vec3(3, 0, 1.25), {Kind::kStatic, body++, 0}));
  s.push_back(place(Shape::box(0.4, 0.4, 0.45), Vec3(-2, -1.5, 0.225), {Kind::kStatic, body++, 0}));
  int object = 0;
  for (double x : {-1.2, 1.2}) {
    s.push_back(
        place(Shape::cylinder(0.04, 0.2), Vec3(x, 0.4, 0.85), {Kind::kObject, object++, 0}));
    s.push_back(place(Shape::capsule(0.06, 0.1), Vec3(x + 0.2, -0.4, 0.85),
                      {Kind::kObject, object++, 0}, 0, M_PI / 2));
  }
  s.push_back(place(Shape::cylinder(0.2, 1.45), Vec3(0.3, -1.8, 0.725), {Kind::kAgent, 0, 0}));
  s.push_back(place(Shape::sphere(0.12), Vec3(0.3, -1.8, 1.57), {Kind::kAgent, 0, 1}));
  scene.eyes.push_back({Vec3(0.39, -1.8, 1.6), {Kind::kAgent, 0, 1}});
  // The robot: base, torso, head, two arms of five primitives each, neck and mast.
  const Vec3 robot(-0.3, 1.6, 0);
  int link = 0;
  s.push_back(
      place(Shape::cylinder(0.3, 0.3), robot + Vec3(0, 0, 0.15), {Kind::kAgent, 1, link++}));
  s.push_back(place(Shape::box(0.1, 0.1, 0.6), robot + Vec3(0, 0, 0.6), {Kind::kAgent, 1, link++}));
  s.push_back(
      place(Shape::box(0.35, 0.45, 0.5), robot + Vec3(0, 0, 1.1), {Kind::kAgent, 1, link++}));
  s.push_back(
      place(Shape::cylinder(0.04, 0.1), robot + Vec3(0, 0, 1.4), {Kind::kAgent, 1, link++}));
  s.push_back(place(Shape::sphere(0.13), robot + Vec3(0, 0, 1.55), {Kind::kAgent, 1, link++}));
  for (double side : {-1.0, 1.0}) {
    const Vec3 shoulder = robot + Vec3(0, side * 0.3, 1.3);
    s.push_back(place(Shape::sphere(0.06), shoulder, {Kind::kAgent, 1, link++}));
    s.push_back(place(Shape::capsule(0.045, 0.28), shoulder + Vec3(0.1, 0, -0.12),
                      {Kind::kAgent, 1, link++}, 0, 0.6));
    s.push_back(place(Shape::capsule(0.04, 0.25), shoulder + Vec3(0.25, 0, -0.3),
                      {Kind::kAgent, 1, link++}, M_PI / 2, 1.2));
    s.push_back(place(Shape::box(0.08, 0.1, 0.06), shoulder + Vec3(0.42, 0, -0.33),
                      {Kind::kAgent, 1, link++}));
    s.push_back(place(Shape::box(0.03, 0.02, 0.08), shoulder + Vec3(0.48, side * 0.04, -0.33),
                      {Kind::kAgent, 1, link++}));
  }
  s.push_back(
      place(Shape::box(0.05, 0.05, 0.25), robot + Vec3(-0.15, 0, 1.6), {Kind::kAgent, 1, link++}));
  scene.eyes.push_back({robot + Vec3(0.12, 0, 1.58), {Kind::kAgent, 1, 4}});
  return scene;
}

// The competitive game's shapes in its initial state, seen from every agent's eye.
BenchScene game_scene(const std::string& path) {
  const selfsim::Scene game = selfsim::load_scene(path);
  const selfsim::SceneModel& model = *game.model;
  BenchScene scene;
  scene.name = "competitive game " + path;
  scene.shapes = selfsim::world_shapes(model, game.initial);
  for (int agent = 0; agent < int(model.agents.size()); ++agent) {
    const selfsim::AgentModel& agent_model = model.agents[agent];
    const int head = agent_model.robot ? agent_model.robot->eyes().link : 1;
    scene.eyes.push_back({selfsim::eye_pose(model, game.initial, agent).translation(),
                          {ShapeOwner::Kind::kAgent, agent, head}});
  }
  return scene;
}

// Lines sharing one eye and one target shape, as perception casts them: one bundle each.
struct Group {
  int first = 0;  // into the lines
  int count = 0;
  Vec3 centre;
  double radius = 0;
};

// Seeded lines as perception asks them: from an eye to every sample point of a target shape
// (centre and 14 surface points), the target's owner and the eye's head ignored.
std::vector<Line> make_lines(const BenchScene& scene, int count, unsigned seed,
                             std::vector<Group>& groups) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> pick_eye(0, int(scene.eyes.size()) - 1);
  std::uniform_int_distribution<int> pick_shape(0, int(scene.shapes.size()) - 1);
  std::vector<Line> lines;
  lines.reserve(count);
  std::vector<Vec3> points;
  while (int(lines.size()) < count) {
    const Eye& eye = scene.eyes[pick_eye(random)];
    const PlacedShape& target = scene.shapes[pick_shape(random)];
    if (target.owner == eye.head) continue;
    points.clear();
    selfsim::append_sample_points(target, selfsim::kObjectSurfacePoints, points);
    Group group;
    group.first = int(lines.size());
    group.centre = target.pose.translation();
    group.radius = selfsim::bounding_radius(target.shape);
    for (const Vec3& point : points) {
      if (int(lines.size()) == count) break;
      Line line;
      line.from = eye.at;
      line.to = point;
      line.ignore.add(target.owner, true);
      line.ignore.add(eye.head, false);
      lines.push_back(line);
    }
    group.count = int(lines.size()) - group.first;
    groups.push_back(group);
  }
  return lines;
}

// FCL's usual stopgap for a ray: a capsule of tiny radius along the segment, collided against
// a broadphase of every shape; a callback skips the ignored owners.
class FclThinCapsule {
 public:
  explicit FclThinCapsule(const std::vector<PlacedShape>& shapes) : owners_(shapes.size()) {
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const Shape& shape = shapes[i].shape;
      std::shared_ptr<fcl::CollisionGeometryd> geometry;
      switch (shape.kind) {
        case selfsim::ShapeKind::kBox:
          geometry = std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
          break;
        case selfsim::ShapeKind::kCylinder:
          geometry = std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
          break;
        case selfsim::ShapeKind::kSphere:
          geometry = std::make_shared<fcl::Sphered>(shape.radius);
          break;
        case selfsim::ShapeKind::kCapsule:
          geometry = std::make_shared<fcl::Capsuled>(shape.radius, shape.length);
          break;
      }
      owners_[i] = shapes[i].owner;
      objects_.push_back(std::make_unique<fcl::CollisionObjectd>(geometry, shapes[i].pose));
      objects_.back()->setUserData(&owners_[i]);
      manager_.registerObject(objects_.back().get());
    }
    manager_.setup();
  }

  bool line_clear(const Line& line) const {
    const Vec3 delta = line.to - line.from;
    const double length = delta.norm();
    constexpr double kRadius = 1e-4;
    fcl::Transform3d placement = fcl::Transform3d::Identity();
    placement.linear() =
        Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), delta / length).toRotationMatrix();
    placement.translation() = (line.from + line.to) / 2;
    fcl::CollisionObjectd probe(
        std::make_shared<fcl::Capsuled>(kRadius, std::max(length - 2 * kRadius, 0.0)), placement);
    Query query;
    query.ignore = &line.ignore;
    manager_.collide(&probe, &query, &FclThinCapsule::callback);
    return !query.hit;
  }

 private:
  struct Query {
    const SightIgnore* ignore = nullptr;
    bool hit = false;
  };
  static bool callback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    Query& query = *static_cast<Query*>(data);
    fcl::CollisionObjectd* shape = a->getUserData() ? a : b;
    if (query.ignore->ignores(*static_cast<const ShapeOwner*>(shape->getUserData()))) {
      return false;
    }
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(a, b, request, result);
    query.hit = result.isCollision();
    return query.hit;  // true stops the broadphase
  }

  std::vector<ShapeOwner> owners_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
  mutable fcl::DynamicAABBTreeCollisionManagerd manager_;
};

// The slow independent answer: 20,000 points along the segment tested with contains().
bool dense_sampling_clear(const std::vector<PlacedShape>& shapes, const Line& line) {
  constexpr int kSamples = 20000;
  for (const PlacedShape& shape : shapes) {
    if (line.ignore.ignores(shape.owner)) continue;
    for (int k = 1; k < kSamples; ++k) {
      if (selfsim::contains(shape, line.from + (line.to - line.from) * (double(k) / kSamples))) {
        return false;
      }
    }
  }
  return true;
}

// This thread's CPU time: the machine is shared, and time spent waiting for a core while
// another process runs is no cost of the code measured.
double cpu_now() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
}

double seconds_since(double start) { return cpu_now() - start; }

void run(const BenchScene& scene, int count, unsigned seed) {
  std::vector<Group> groups;
  const std::vector<Line> lines = make_lines(scene, count, seed, groups);

  // Building the index is part of every frame's cost: time it too.
  const int builds = 2000;
  double start = cpu_now();
  std::size_t keep = 0;
  for (int i = 0; i < builds; ++i) keep += SightIndex(scene.shapes).shapes().size();
  const double build_ns = seconds_since(start) * 1e9 / builds;
  const SightIndex index(scene.shapes);

  // Rounds alternate between the two so both see the same machine load (two cores shared by
  // many processes); each reports its fastest round.
  const FclThinCapsule fcl_baseline(scene.shapes);
  std::vector<char> ours(lines.size());
  std::vector<char> theirs(lines.size());
  std::vector<char> bundled(lines.size());
  selfsim::SightBundle bundle;
  double bundled_ns = 1e300;
  double ours_ns = 1e300;
  double fcl_ns = 1e300;
  constexpr int kRounds = 5;
  constexpr int kOurPasses = 10;  // ours is fast: more passes for a measurable round
  for (int round = 0; round < kRounds; ++round) {
    start = cpu_now();
    for (int pass = 0; pass < kOurPasses; ++pass) {
      for (std::size_t i = 0; i < lines.size(); ++i) {
        ours[i] = index.line_clear(lines[i].from, lines[i].to, lines[i].ignore);
      }
    }
    ours_ns = std::min(ours_ns, seconds_since(start) * 1e9 / (kOurPasses * lines.size()));
    start = cpu_now();
    for (int pass = 0; pass < kOurPasses; ++pass) {
      for (const Group& group : groups) {
        const Line& first = lines[group.first];
        index.gather(first.from, group.centre, group.radius, first.ignore, bundle);
        for (int i = group.first; i < group.first + group.count; ++i) {
          bundled[i] = index.line_clear(bundle, lines[i].to);
        }
      }
    }
    bundled_ns = std::min(bundled_ns, seconds_since(start) * 1e9 / (kOurPasses * lines.size()));
    start = cpu_now();
    for (std::size_t i = 0; i < lines.size(); ++i) theirs[i] = fcl_baseline.line_clear(lines[i]);
    fcl_ns = std::min(fcl_ns, seconds_since(start) * 1e9 / lines.size());
  }

  std::size_t blocked = 0;
  std::size_t disagreements = 0;
  std::size_t checked = 0;     // disagreements checked by dense point sampling (at most 200)
  std::size_t ours_right = 0;  // of those, where dense point sampling sides with us
  std::size_t bundle_differs = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    bundle_differs += bundled[i] != ours[i] ? 1 : 0;
    blocked += ours[i] ? 0 : 1;
    disagreements += ours[i] != theirs[i] ? 1 : 0;
    if (ours[i] != theirs[i] && checked < 200) {
      ++checked;
      ours_right += dense_sampling_clear(scene.shapes, lines[i]) == bool(ours[i]) ? 1 : 0;
    }
  }
  std::printf("scene: %s, %zu shapes, %zu lines (seed %u), fastest of %d rounds\n",
              scene.name.c_str(), scene.shapes.size(), lines.size(), seed, kRounds);
  std::printf("  SightIndex:        %8.1f ns/line  (index build %.0f ns, %zu)\n", ours_ns, build_ns,
              keep / builds);
  std::printf("  SightIndex bundled: %7.1f ns/line  (%zu bundles, gathering included)\n",
              bundled_ns, groups.size());
  std::printf("  FCL thin capsule:  %8.1f ns/line\n", fcl_ns);
  std::printf("  ratio:             %8.1fx faster one line at a time, %.1fx bundled\n",
              fcl_ns / ours_ns, fcl_ns / bundled_ns);
  std::printf("  bundled answers differing from single lines: %zu\n", bundle_differs);
  std::printf("  blocked: %.1f%%, disagreements: %zu of %zu (thin capsule: grazing contacts)\n",
              100.0 * blocked / lines.size(), disagreements, lines.size());
  std::printf("  dense point sampling sides with SightIndex on %zu of %zu disagreements checked\n",
              ours_right, checked);
}

}  // namespace

// Whole perceive() calls on the game's initial state: every agent observing, as a frame does.
void run_perceive(const std::string& path) {
  const selfsim::Scene game = selfsim::load_scene(path);
  const selfsim::SceneModel& model = *game.model;
  const int calls = 2000;
  std::size_t seen = 0;
  double start = cpu_now();
  for (int i = 0; i < calls; ++i) {
    const SightIndex index(selfsim::world_shapes(model, game.initial));
    for (int agent = 0; agent < int(model.agents.size()); ++agent) {
      const selfsim::Percepts percepts = selfsim::perceive(model, game.initial, index, agent);
      seen += percepts.objects.size() + percepts.agents.size();
    }
  }
  const double us = seconds_since(start) * 1e6 / calls;
  std::printf(
      "perceive: %.1f us per frame (world shapes + index + perceive for each of %zu "
      "agents; %zu things seen per frame)\n",
      us, model.agents.size(), seen / calls);
}

// Usage: bench_sight_lines [LINES [SEED [SCENE]]]; SCENE defaults to the competitive game.
int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 20000;
  const unsigned seed = argc > 2 ? unsigned(std::atoi(argv[2])) : 7u;
  const std::string game =
      argc > 3 ? argv[3]
               : std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json";
  run(synthetic_scene(), count, seed);
  try {
    run(game_scene(game), count, seed);
    run_perceive(game);
  } catch (const selfsim::InputError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 2;
  }
  return 0;
}
