// Motion planning: one query skeleton (cache, checks, search, timing) shared by base and arm
// queries, which differ only in their key, their checks and their space.
#include "planners/motion.hpp"

#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "planners/motion_cache.hpp"
#include "planners/motion_search.hpp"

namespace selfsim {
namespace {

using motion_search::Path;
using motion_search::SearchEnd;
using motion_search::SearchOutcome;
using motion_search::SearchSpace;

// What a query plans between, worked out only after a cache miss (a hit needs just the key).
struct QueryEnds {
  std::vector<double> start, goal;  // the snapped ends the search plans between
  Path direct;                      // the path when the snapped ends coincide (the exact ends)
  std::string what;                 // "base path", "path for arm 'right'", for messages
};

MotionResult failure(MotionStatus status, std::string reason) {
  MotionResult result;
  result.status = status;
  result.reason = std::move(reason);
  return result;
}

void add_context(MotionKey& key, const WorldState& world, int agent, const MotionRequest& request) {
  for (const ObjectState& o : world.objects) {
    key.add(o.present);
    key.add(o.holder);
    key.add(o.hand);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) key.add_exact(o.pose.matrix()(r, c));
  }
  for (std::size_t a = 0; a < world.agents.size(); ++a) {
    const AgentState& s = world.agents[a];
    key.add(s.present);
    for (int h : s.held) key.add(h);
    if (static_cast<int>(a) == agent) continue;
    key.add_exact(s.base.x);
    key.add_exact(s.base.y);
    key.add_exact(s.base.yaw);
    key.add_exact(s.gaze_yaw);
    for (Eigen::Index q = 0; q < s.joints.size(); ++q) key.add_exact(s.joints[q]);
  }
  key.add(request.check_held_objects);
  for (const ShapeOwner& o : request.ignored) {
    key.add(static_cast<int>(o.kind));
    key.add(o.index);
  }
}

}  // namespace

const char* motion_status_name(MotionStatus status) {
  switch (status) {
    case MotionStatus::kSolved:
      return "solved";
    case MotionStatus::kInvalidRequest:
      return "invalid_request";
    case MotionStatus::kStartInvalid:
      return "start_invalid";
    case MotionStatus::kGoalInvalid:
      return "goal_invalid";
    case MotionStatus::kNoPathWithinBudget:
      return "no_path_within_budget";
    case MotionStatus::kSafetyTimeLimit:
      return "safety_time_limit";
  }
  return "?";
}

struct MotionPlanner::Impl {
  std::shared_ptr<const SceneModel> scene;
  std::uint64_t seed = 0;
  MotionSettings settings;
  MotionCache cache{4096};
  Aabb extent;  // of the static bodies and regions

  // A request's problem before planning: the robot, or why there is none.
  std::optional<MotionResult> check_agent(const WorldState& world, int agent) const {
    if (agent < 0 || agent >= static_cast<int>(scene->agents.size()) ||
        agent >= static_cast<int>(world.agents.size()))
      return failure(MotionStatus::kInvalidRequest, "no agent " + std::to_string(agent));
    const AgentModel& model = scene->agents[agent];
    if (!model.robot)
      return failure(MotionStatus::kInvalidRequest,
                     "agent " + quoted(model.name) + " is not a robot");
    if (world.agents[agent].joints.size() != model.robot->dof())
      return failure(MotionStatus::kInvalidRequest,
                     "agent " + quoted(model.name) + " has " +
                         std::to_string(world.agents[agent].joints.size()) +
                         " joint values, its robot " + std::to_string(model.robot->dof()));
    return std::nullopt;
  }

  CollisionOptions collision_options(const MotionRequest& request, bool base) const {
    CollisionOptions options;
    options.padding = base ? settings.base_padding : settings.padding;
    options.self_padding = settings.padding;
    options.ignored = request.ignored;
    options.check_held_objects = request.check_held_objects;
    return options;
  }

  SpeedLimits limits(int agent) const;
  // The skeleton of every query: the cache, then `prepare(space, ends)` (builds the collision
  // world, checks start and goal, describes the space; the failure if a check fails), the
  // search, and `timed(path)`, which makes the trajectory from the exact start to the goal.
  template <class Prepare, class Timed>
  MotionResult solve(const MotionKey& key, const MotionRequest& request, Prepare&& prepare,
                     Timed&& timed);
};

template <class Prepare, class Timed>
MotionResult MotionPlanner::Impl::solve(const MotionKey& key, const MotionRequest& request,
                                        Prepare&& prepare, Timed&& timed) {
  const auto finish = [&timed](const Path& path, bool from_cache, const MotionWork& work) {
    MotionResult result;
    result.status = MotionStatus::kSolved;
    result.from_cache = from_cache;
    result.work = work;
    result.trajectory = timed(path);
    return result;
  };
  const long long budget = request.budget.max_validity_checks;
  // The query's seed comes from the key before the simplification budget is added to it: that
  // budget selects the cache entry (it may change the path) but leaves the search as it is.
  const std::uint64_t motion_seed = request.seed ? *request.seed : seed;
  const std::uint64_t query_seed = key.mix(motion_seed);
  MotionKey entry = key;
  entry.add(request.budget.max_simplify_checks);
  entry.add(static_cast<std::int64_t>(motion_seed));  // one cache serves every seed asked of it
  if (settings.use_cache) {
    if (auto hit = cache.find(entry, budget)) return finish(hit->path, true, {});
  }
  SearchSpace space;
  QueryEnds ends;
  if (std::optional<MotionResult> failed = prepare(space, ends)) return *failed;
  CachedMotion solved{ends.direct, 0};
  MotionWork work;
  if (ends.start != ends.goal) {
    const double range = space.kind == SearchSpace::Kind::kBase ? settings.base_range_fraction
                                                                : settings.range_fraction;
    SearchOutcome outcome =
        motion_search::search_path(space, ends.start, ends.goal, query_seed, request.budget, range);
    if (outcome.end == SearchEnd::kSafetyTime) {
      MotionResult result = failure(
          MotionStatus::kSafetyTimeLimit,
          "the safety time limit of " + format_number(request.budget.safety_time_s) +
              " s ended the search for a " + ends.what + " after " +
              std::to_string(outcome.work.search_checks) + " of its " + std::to_string(budget) +
              " validity checks (this outcome depends on the machine's load)");
      result.work = outcome.work;
      return result;
    }
    if (outcome.end == SearchEnd::kBudget) {
      MotionResult result = failure(MotionStatus::kNoPathWithinBudget,
                                    "no collision-free " + ends.what + " found within " +
                                        std::to_string(budget) + " validity checks");
      result.work = outcome.work;
      return result;
    }
    solved = CachedMotion{std::move(outcome.path), outcome.budget_needed};
    work = outcome.work;
  }
  if (settings.use_cache) cache.store(entry, solved);
  return finish(solved.path, false, work);
}

SpeedLimits MotionPlanner::Impl::limits(int agent) const {
  SpeedLimits limits;
  limits.base_linear = settings.base_linear_speed;
  limits.base_angular = settings.base_angular_speed;
  if (agent < 0 || agent >= static_cast<int>(scene->agents.size()) || !scene->agents[agent].robot)
    return limits;  // no joints to limit
  const RobotModel& robot = *scene->agents[agent].robot;
  limits.joint_max_velocity.resize(robot.dof());
  for (int q = 0; q < robot.dof(); ++q) {
    const double v = robot.joint_for_q(q).max_velocity;
    limits.joint_max_velocity[q] = v > 0 ? v : 1.0;  // a URDF without a limit: 1 rad/s or m/s
  }
  return limits;
}

MotionPlanner::MotionPlanner(std::shared_ptr<const SceneModel> scene, std::uint64_t seed,
                             MotionSettings settings)
    : impl_(std::make_unique<Impl>()) {
  // OMPL's logging is process-wide; keep its per-query chatter out of our output.
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  impl_->scene = std::move(scene);
  impl_->seed = seed;
  impl_->settings = settings;
  impl_->cache = MotionCache(settings.cache_capacity);
  for (const StaticBody& b : impl_->scene->bodies)
    impl_->extent.extend(bounding_box(PlacedShape{b.shape, b.pose, {}}));
  for (const Region& r : impl_->scene->regions)
    impl_->extent.extend(bounding_box(PlacedShape{r.shape, r.pose, {}}));
}

MotionPlanner::~MotionPlanner() = default;
MotionPlanner::MotionPlanner(MotionPlanner&&) noexcept = default;
MotionPlanner& MotionPlanner::operator=(MotionPlanner&&) noexcept = default;

const MotionSettings& MotionPlanner::settings() const { return impl_->settings; }

SpeedLimits MotionPlanner::speed_limits(int agent) const { return impl_->limits(agent); }

MotionCacheStats MotionPlanner::cache_stats() const {
  return MotionCacheStats{impl_->cache.hits(), impl_->cache.misses(), impl_->cache.size()};
}

void MotionPlanner::clear_cache() { impl_->cache.clear(); }

MotionResult MotionPlanner::plan_base(const WorldState& world, int agent, const Pose2& goal_in,
                                      const MotionRequest& request) {
  Impl& m = *impl_;
  if (auto bad = m.check_agent(world, agent)) return *bad;
  const AgentState& me = world.agents[agent];
  const Pose2 start{me.base.x, me.base.y, wrap_angle(me.base.yaw)};
  const Pose2 goal{goal_in.x, goal_in.y, wrap_angle(goal_in.yaw)};
  const double qm = m.settings.cache_quantum_m, qr = m.settings.cache_quantum_rad;
  const Pose2 snapped_start{snap(start.x, qm), snap(start.y, qm), wrap_angle(snap(start.yaw, qr))};
  const Pose2 snapped_goal{snap(goal.x, qm), snap(goal.y, qm), wrap_angle(snap(goal.yaw, qr))};

  MotionKey key;
  key.add(0);
  key.add(agent);
  for (double v : {start.x, start.y, goal.x, goal.y}) key.add_cell(v, qm);
  for (double v : {snapped_start.yaw, snapped_goal.yaw}) key.add_cell(v, qr);
  for (Eigen::Index q = 0; q < me.joints.size(); ++q) key.add_exact(me.joints[q]);
  add_context(key, world, agent, request);

  std::optional<CollisionWorld> collision;
  const auto prepare = [&](SearchSpace& space, QueryEnds& ends) -> std::optional<MotionResult> {
    ends.start = {snapped_start.x, snapped_start.y, snapped_start.yaw};
    ends.goal = {snapped_goal.x, snapped_goal.y, snapped_goal.yaw};
    ends.direct = {{start.x, start.y, start.yaw}, {goal.x, goal.y, goal.yaw}};
    ends.what = "base path";
    collision.emplace(m.scene, world, agent, m.collision_options(request, true));
    if (auto contact = collision->first_contact(start, me.joints))
      return failure(MotionStatus::kStartInvalid, "start: " + contact->description);
    collision->fix_joints(me.joints);
    const double radius = std::max(collision->fixed_radius(), 0.05);
    Aabb bounds = m.extent;
    bounds.extend(Aabb{Vec3(start.x, start.y, 0), Vec3(start.x, start.y, 0)});
    const double lo_x = bounds.min.x() - radius, hi_x = bounds.max.x() + radius;
    const double lo_y = bounds.min.y() - radius, hi_y = bounds.max.y() + radius;
    if (goal.x < lo_x || goal.x > hi_x || goal.y < lo_y || goal.y > hi_y)
      return failure(MotionStatus::kGoalInvalid,
                     "goal (" + format_number(goal.x) + ", " + format_number(goal.y) +
                         ") is outside the scene's extent [" + format_number(lo_x) + ", " +
                         format_number(hi_x) + "] x [" + format_number(lo_y) + ", " +
                         format_number(hi_y) + "]");
    if (auto contact = collision->first_contact(goal, me.joints))
      return failure(MotionStatus::kGoalInvalid, "goal: " + contact->description);
    if (!collision->is_valid_base(snapped_start))
      return failure(MotionStatus::kStartInvalid, "start: within the cache grid of a contact");
    if (!collision->is_valid_base(snapped_goal))
      return failure(MotionStatus::kGoalInvalid, "goal: within the cache grid of a contact");
    space.kind = SearchSpace::Kind::kBase;
    space.shortcut_rounds = m.settings.base_shortcut_rounds;
    space.searches = m.settings.base_searches;
    space.lower = {lo_x, lo_y, -M_PI};
    space.upper = {hi_x, hi_y, M_PI};
    // Weigh turning by the robot's radius, so that distance bounds how far any point moves.
    space.turn_weight = radius;
    // OMPL counts check steps per subspace: translation and turning each move a point by at most
    // half a check step between two checks.
    const double step = m.settings.base_check_step;
    const double extent_xy = std::hypot(hi_x - lo_x, hi_y - lo_y);
    space.resolution = std::min(step / 2 / extent_xy, step / 2 / radius / M_PI);
    const CollisionWorld* checker = &*collision;
    space.valid = [checker](const double* c) {
      return checker->is_valid_base(Pose2{c[0], c[1], c[2]});
    };
    if (m.settings.base_clearance_proofs) {
      space.begin_edge = [checker](const Vec3& step) { checker->begin_base_edge(step); };
      space.free_steps = [checker](const double* c, int index, double enough) {
        return checker->base_free_steps(Pose2{c[0], c[1], c[2]}, index, enough);
      };
    }
    return std::nullopt;
  };
  const auto timed = [&](const Path& path) {
    std::vector<Pose2> bases;
    for (const auto& p : path) bases.push_back(Pose2{p[0], p[1], p[2]});
    bases.front() = start;  // the path was planned between the snapped ends
    bases.back() = goal;
    return time_parameterise(bases, std::vector<Eigen::VectorXd>(bases.size(), me.joints),
                             m.limits(agent));
  };
  return m.solve(key, request, prepare, timed);
}

MotionResult MotionPlanner::plan_arm(const WorldState& world, int agent, int hand,
                                     const std::vector<double>& goal_values,
                                     const MotionRequest& request) {
  Impl& m = *impl_;
  if (auto bad = m.check_agent(world, agent)) return *bad;
  const RobotModel& robot = *m.scene->agents[agent].robot;
  if (hand < 0 || hand >= static_cast<int>(robot.hands().size()))
    return failure(MotionStatus::kInvalidRequest,
                   "robot " + quoted(robot.name()) + " has no hand " + std::to_string(hand));
  const RobotHand& h = robot.hands()[hand];
  const std::size_t n = h.arm_q_indices.size();
  if (goal_values.size() != n)
    return failure(MotionStatus::kInvalidRequest,
                   "hand " + quoted(h.name) + " has " + std::to_string(n) +
                       " arm joints, the goal " + std::to_string(goal_values.size()) + " values");
  const AgentState& me = world.agents[agent];
  const double qr = m.settings.cache_quantum_rad;
  std::vector<double> start(n), lower(n), upper(n), snapped_start(n), snapped_goal(n);
  Eigen::VectorXd goal_q = me.joints;
  for (std::size_t i = 0; i < n; ++i) {
    const int q = h.arm_q_indices[i];
    const RobotJoint& joint = robot.joint_for_q(q);
    start[i] = me.joints[q];
    goal_q[q] = goal_values[i];
    snapped_start[i] = snap(start[i], qr);
    snapped_goal[i] = snap(goal_values[i], qr);
    if (joint.type == RobotJoint::Type::kContinuous) {
      lower[i] = std::min(start[i], goal_values[i]) - M_PI;
      upper[i] = std::max(start[i], goal_values[i]) + M_PI;
      continue;
    }
    lower[i] = joint.lower;
    upper[i] = joint.upper;
    auto outside = [&](double v) { return v < joint.lower - 1e-9 || v > joint.upper + 1e-9; };
    const std::string limits = " outside its limits [" + format_number(joint.lower) + ", " +
                               format_number(joint.upper) + "]";
    if (outside(start[i]))
      return failure(MotionStatus::kStartInvalid, "start: joint " + quoted(joint.name) + " at " +
                                                      format_number(start[i]) + limits);
    if (outside(goal_values[i]))
      return failure(MotionStatus::kGoalInvalid, "goal: joint " + quoted(joint.name) + " at " +
                                                     format_number(goal_values[i]) + limits);
    snapped_start[i] = std::clamp(snapped_start[i], lower[i], upper[i]);
    snapped_goal[i] = std::clamp(snapped_goal[i], lower[i], upper[i]);
  }

  MotionKey key;
  key.add(1);
  key.add(agent);
  key.add(hand);
  for (double v : start) key.add_cell(v, qr);
  for (double v : goal_values) key.add_cell(v, qr);
  key.add_exact(me.base.x);
  key.add_exact(me.base.y);
  key.add_exact(me.base.yaw);
  for (Eigen::Index q = 0; q < me.joints.size(); ++q) {
    if (std::find(h.arm_q_indices.begin(), h.arm_q_indices.end(), q) == h.arm_q_indices.end())
      key.add_exact(me.joints[q]);
  }
  add_context(key, world, agent, request);

  std::optional<CollisionWorld> collision;
  Eigen::VectorXd probe = me.joints;
  const auto prepare = [&](SearchSpace& space, QueryEnds& ends) -> std::optional<MotionResult> {
    ends.start = snapped_start;
    ends.goal = snapped_goal;
    ends.direct = {start, goal_values};
    ends.what = "path for arm " + quoted(h.name);
    collision.emplace(m.scene, world, agent, m.collision_options(request, false));
    if (auto contact = collision->first_contact(me.base, me.joints))
      return failure(MotionStatus::kStartInvalid, "start: " + contact->description);
    if (auto contact = collision->first_contact(me.base, goal_q))
      return failure(MotionStatus::kGoalInvalid, "goal: " + contact->description);
    collision->fix_base_for_arm(me.base, me.joints, hand);
    const CollisionWorld* checker = &*collision;
    space.valid = [checker, &probe, &h, n](const double* values) {
      for (std::size_t i = 0; i < n; ++i) probe[h.arm_q_indices[i]] = values[i];
      return checker->is_valid_arm(probe);
    };
    if (!space.valid(snapped_start.data()))
      return failure(MotionStatus::kStartInvalid, "start: within the cache grid of a contact");
    if (!space.valid(snapped_goal.data()))
      return failure(MotionStatus::kGoalInvalid, "goal: within the cache grid of a contact");
    space.kind = SearchSpace::Kind::kArm;
    space.shortcut_rounds = m.settings.arm_shortcut_rounds;
    space.lower = lower;
    space.upper = upper;
    // A joint step of d (Euclidean) moves a point by at most lever * sqrt(n) * d.
    const double lever = std::max(collision->arm_lever(), 0.05);
    const double joint_step = m.settings.check_step / (lever * std::sqrt(static_cast<double>(n)));
    double extent = 0;
    for (std::size_t i = 0; i < n; ++i) extent += (upper[i] - lower[i]) * (upper[i] - lower[i]);
    extent = std::max(std::sqrt(extent), 1e-9);
    space.resolution = std::min(1.0, joint_step / extent);
    return std::nullopt;
  };
  const auto timed = [&](const Path& path) {
    std::vector<Eigen::VectorXd> joints(path.size(), me.joints);
    for (std::size_t k = 0; k < path.size(); ++k)
      for (std::size_t i = 0; i < n; ++i) joints[k][h.arm_q_indices[i]] = path[k][i];
    joints.front() = me.joints;  // the path was planned between the snapped ends
    joints.back() = goal_q;
    return time_parameterise(std::vector<Pose2>(path.size(), me.base), joints, m.limits(agent));
  };
  return m.solve(key, request, prepare, timed);
}

}  // namespace selfsim
