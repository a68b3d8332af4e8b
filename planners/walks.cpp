// People's walks in the observer mode: an upright cylinder searched for in SE(2) among FCL bodies.
#include "planners/walks.hpp"

#include <fcl/fcl.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "dsl/names.hpp"
#include "engine/model/bodies.hpp"
#include "planners/collision_geometry.hpp"
#include "planners/motion_cache.hpp"
#include "planners/motion_search.hpp"

namespace selfsim {
namespace {

constexpr double kLift = 0.05;  // the walker's body starts this far above the floor (rugs, sills)

// A position in metres, to the centimetre, for messages.
std::string point_text(const Eigen::Vector2d& point) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", point.x(), point.y());
  return text;
}

// What one walker may touch in one world, and the walker's own upright cylinder.
class WalkWorld {
 public:
  WalkWorld(const SceneModel& scene, const WorldState& world, int agent, double clearance) {
    std::vector<PlacedShape> mine;
    append_agent_shapes(scene, world, agent, mine);
    const Eigen::Vector2d base(world.agents[agent].base.x, world.agents[agent].base.y);
    const AgentModel& model = scene.agents[agent];
    radius_ = model.kind == AgentModel::Kind::kHuman ? model.body.torso_radius : 0.1;
    height_ = model.kind == AgentModel::Kind::kHuman ? model.body.eye_height : 0.5;
    if (model.kind != AgentModel::Kind::kHuman) {
      for (const PlacedShape& shape : mine) {
        const Aabb box = bounding_box(shape);
        for (const double x : {box.min.x(), box.max.x()})
          for (const double y : {box.min.y(), box.max.y()})
            radius_ = std::max(radius_, (Eigen::Vector2d(x, y) - base).norm());
        height_ = std::max(height_, box.max.z());
      }
    }
    radius_ += clearance;
    walker_ = std::make_unique<fcl::CollisionObjectd>(
        std::make_shared<fcl::Cylinderd>(radius_, std::max(0.1, height_ - kLift)));
    for (int b = 0; b < static_cast<int>(scene.bodies.size()); ++b) {
      if (body_present(scene, world, b)) add(scene.bodies[b].shape, scene.bodies[b].pose, b, -1);
    }
    for (int a = 0; a < static_cast<int>(scene.agents.size()); ++a) {
      if (a == agent || !world.agents[a].present) continue;
      std::vector<PlacedShape> theirs;
      append_agent_shapes(scene, world, a, theirs);
      for (const PlacedShape& shape : theirs) add(shape.shape, shape.pose, -1, a);
    }
    manager_.registerObjects(pointers_);
    manager_.setup();
  }

  double radius() const { return radius_; }

  /// The first thing the walker touches standing at (x, y): "" when it touches nothing.
  std::string touching(const SceneModel& scene, double x, double y) const {
    const int hit = first_hit(x, y);
    if (hit < 0) return "";
    const Owner& owner = owners_[hit];
    return owner.body >= 0
               ? (scene.bodies[owner.body].door >= 0 ? "the closed door " : "the body ") +
                     quoted(scene.bodies[owner.body].name)
               : "agent " + quoted(scene.agents[owner.agent].name);
  }
  bool free(double x, double y) const { return first_hit(x, y) < 0; }

 private:
  struct Owner {
    int body = -1;
    int agent = -1;
  };

  void add(const Shape& shape, const Pose& pose, int body, int agent) {
    // The robot's checker's geometry, meshes included (walkers are not padded).
    auto object = std::make_unique<fcl::CollisionObjectd>(make_geometry(shape, 0), pose.linear(),
                                                          pose.translation());
    object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(owners_.size())));
    object->computeAABB();
    owners_.push_back({body, agent});
    pointers_.push_back(object.get());
    objects_.push_back(std::move(object));
  }

  static bool on_pair(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    auto* hit = static_cast<std::pair<const fcl::CollisionObjectd*, int>*>(data);
    fcl::CollisionObjectd* other = a == hit->first ? b : a;
    if (!objects_touch(a, b, 0)) return false;
    const int index = static_cast<int>(reinterpret_cast<std::intptr_t>(other->getUserData()));
    if (hit->second < 0 || index < hit->second) hit->second = index;
    return false;  // on to the next pair: the lowest index is reported, whatever the tree's order
  }

  int first_hit(double x, double y) const {
    walker_->setTranslation(fcl::Vector3d(x, y, kLift + (std::max(0.1, height_ - kLift)) / 2));
    walker_->computeAABB();
    std::pair<const fcl::CollisionObjectd*, int> hit{walker_.get(), -1};
    manager_.collide(walker_.get(), &hit, &WalkWorld::on_pair);
    return hit.second;
  }

  double radius_ = 0.2;
  double height_ = 1.6;
  std::unique_ptr<fcl::CollisionObjectd> walker_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
  std::vector<fcl::CollisionObjectd*> pointers_;
  std::vector<Owner> owners_;
  mutable fcl::DynamicAABBTreeCollisionManagerd manager_;
};

// The floor a walk may use: the static bodies and regions, with a margin round them.
Aabb floor_extent(const SceneModel& scene, const Eigen::Vector2d& start, double margin) {
  Aabb extent;
  for (const StaticBody& b : scene.bodies)
    extent.extend(bounding_box(PlacedShape{b.shape, b.pose, {}}));
  for (const Region& r : scene.regions)
    extent.extend(bounding_box(PlacedShape{r.shape, r.pose, {}}));
  extent.extend(Aabb{Vec3(start.x(), start.y(), 0), Vec3(start.x(), start.y(), 0)});
  extent.min -= Vec3::Constant(margin);
  extent.max += Vec3::Constant(margin);
  return extent;
}

bool floor_inside(const Region& region, const Eigen::Vector2d& point) {
  return contains(PlacedShape{region.shape, region.pose, {}},
                  Vec3(point.x(), point.y(), region.pose.translation().z()));
}

// The doorways a walk from `start` to `goal` passes, as points on either side of each: out of
// the rooms that hold the start but not the goal (innermost first), then into those that hold
// the goal but not the start (outermost first), each by the door that makes the way shortest.
// A room without doors adds none (the search finds its own way, if there is one).
std::vector<Eigen::Vector2d> door_waypoints(const SceneModel& scene, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal) {
  constexpr double kSide = 0.6;  // how far either side of a door's wall its waypoints stand
  std::vector<std::pair<int, int>> leave, enter;  // (depth, region)
  for (int r = 0; r < static_cast<int>(scene.regions.size()); ++r) {
    const bool has_door = std::any_of(scene.doors.begin(), scene.doors.end(),
                                      [r](const Door& door) { return door.region == r; });
    if (!has_door) continue;
    const bool holds_start = floor_inside(scene.regions[r], start);
    const bool holds_goal = floor_inside(scene.regions[r], goal);
    int depth = 0;
    for (int p = scene.regions[r].parent; p >= 0 && depth < 1000; p = scene.regions[p].parent)
      ++depth;
    if (holds_start && !holds_goal) leave.push_back({-depth, r});
    if (holds_goal && !holds_start) enter.push_back({depth, r});
  }
  std::sort(leave.begin(), leave.end());
  std::sort(enter.begin(), enter.end());
  std::vector<Eigen::Vector2d> points;
  Eigen::Vector2d here = start;
  const auto through = [&](int region, bool out) {
    const Door* best = nullptr;
    double best_length = 0;
    for (const Door& door : scene.doors) {
      if (door.region != region) continue;
      const double length = (door.at - here).norm() + (goal - door.at).norm();
      if (best == nullptr || length < best_length) {
        best = &door;
        best_length = length;
      }
    }
    const Eigen::Vector2d inside = best->at - kSide * best->outward;
    const Eigen::Vector2d outside = best->at + kSide * best->outward;
    points.push_back(out ? inside : outside);
    points.push_back(out ? outside : inside);
    here = points.back();
  };
  for (const auto& [depth, region] : leave) through(region, true);
  for (const auto& [depth, region] : enter) through(region, false);
  return points;
}

// One leg of a walk, searched for and appended to `way` (without its first point); false with
// the reason when there is none. A waypoint the walker cannot stand at is an obstacle too.
bool search_leg(const SceneModel& scene, const WalkWorld& walk, const Aabb& extent,
                const WalkSettings& settings, std::uint64_t base_seed, int agent,
                const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                std::vector<Eigen::Vector2d>& way, long long& checks, std::string& reason) {
  if ((to - from).norm() < 1e-9) return true;
  if (const std::string touch = walk.touching(scene, to.x(), to.y()); !touch.empty()) {
    reason = "its way passes " + point_text(to) + ", where it would touch " + touch;
    return false;
  }
  motion_search::SearchSpace space;
  space.kind = motion_search::SearchSpace::Kind::kBase;
  space.lower = {extent.min.x(), extent.min.y(), -M_PI};
  space.upper = {extent.max.x(), extent.max.y(), M_PI};
  space.turn_weight = 1e-3;  // a cylinder turns freely: only where it stands matters
  const double span = std::hypot(extent.max.x() - extent.min.x(), extent.max.y() - extent.min.y());
  space.resolution = settings.check_step / 2 / span;
  space.shortcut_rounds = settings.shortcut_rounds;
  space.searches = settings.searches;
  space.valid = [&walk](const double* c) { return walk.free(c[0], c[1]); };
  MotionKey key;
  key.add(agent);
  for (const double v : {from.x(), from.y(), to.x(), to.y()}) key.add_exact(v);
  const motion_search::SearchOutcome outcome =
      motion_search::search_path(space, {from.x(), from.y(), 0}, {to.x(), to.y(), 0},
                                 key.mix(base_seed), settings.budget, 0.1);
  checks += outcome.work.search_checks + outcome.work.simplify_checks;
  if (outcome.end != motion_search::SearchEnd::kSolved) {
    reason = outcome.end == motion_search::SearchEnd::kSafetyTime
                 ? "the safety time limit ended the search for a way"
                 : "no way there clear of walls, closed doors, bodies and people within " +
                       std::to_string(settings.budget.max_validity_checks) + " validity checks";
    return false;
  }
  for (std::size_t i = 1; i < outcome.path.size(); ++i)
    way.emplace_back(outcome.path[i][0], outcome.path[i][1]);
  way.back() = to;
  return true;
}

}  // namespace

PlannedWalks::PlannedWalks(std::uint64_t seed, WalkSettings settings)
    : seed_(seed), settings_(settings) {
  // OMPL's logging is process-wide; keep its per-query chatter out of our output.
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
}

WalkPlan PlannedWalks::plan(const SceneModel& scene, const WorldState& world, int agent,
                            const std::vector<Eigen::Vector2d>& goals) {
  WalkPlan plan;
  const AgentState& me = world.agents[agent];
  const Eigen::Vector2d start(me.base.x, me.base.y);
  const WalkWorld walk(scene, world, agent, settings_.clearance);
  if (goals.empty()) {
    plan.reason = "there is nowhere to walk to";
    return plan;
  }
  if (const std::string touch = walk.touching(scene, start.x(), start.y()); !touch.empty()) {
    plan.reason = "where it stands, it touches " + touch;
    return plan;
  }
  // Room to walk round the outermost walls, and to stand a step outside a door in them.
  const Aabb extent = floor_extent(scene, start, 2 * walk.radius() + 1.0);
  std::string first_reason;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const Eigen::Vector2d& goal = goals[g];
    if (goal.x() < extent.min.x() || goal.x() > extent.max.x() || goal.y() < extent.min.y() ||
        goal.y() > extent.max.y()) {
      if (first_reason.empty()) {
        first_reason = "its goal " + point_text(goal) + " is outside the scene";
      }
      continue;
    }
    if (const std::string touch = walk.touching(scene, goal.x(), goal.y()); !touch.empty()) {
      if (first_reason.empty()) {
        first_reason = "at its goal " + point_text(goal) + " it would touch " + touch;
      }
      continue;
    }
    if ((goal - start).norm() < 1e-9) {
      plan.found = true;
      plan.goal = static_cast<int>(g);
      plan.points = {start, goal};
      return plan;
    }
    // Leg by leg, doorway to doorway: each search then has open floor to cross, and the
    // straight step through a doorway is checked as any other leg.
    std::vector<Eigen::Vector2d> stops = door_waypoints(scene, start, goal);
    stops.push_back(goal);
    std::vector<Eigen::Vector2d> way = {start};
    for (const Eigen::Vector2d& stop : stops) {
      std::string failed;
      const Eigen::Vector2d from = way.back();
      if (!search_leg(scene, walk, extent, settings_, seed_, agent, from, stop, way, checks_,
                      failed)) {
        plan.reason = failed;
        return plan;
      }
    }
    plan.found = true;
    plan.goal = static_cast<int>(g);
    plan.points = std::move(way);
    plan.points.front() = start;
    plan.points.back() = goal;
    return plan;
  }
  plan.reason = first_reason;
  return plan;
}

}  // namespace selfsim
