// Motion planning: OMPL RRTConnect and path simplification, seeded per query, over FCL validity.
#include "planners/motion.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "planners/motion_cache.hpp"

namespace selfsim {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Path = std::vector<std::vector<double>>;

// A uniform sampler over a box of reals (the SE(2) position and yaw, or joint values), whose
// random numbers come from a locally seeded engine rather than OMPL's process-wide seed.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::vector<double> lower, std::vector<double> upper,
                std::uint32_t seed)
      : ob::StateSampler(space), lower_(std::move(lower)), upper_(std::move(upper)) {
    rng_.setLocalSeed(seed);
    values_.resize(lower_.size());
  }
  void sampleUniform(ob::State* state) override {
    for (std::size_t i = 0; i < values_.size(); ++i)
      values_[i] = rng_.uniformReal(lower_[i], upper_[i]);
    space_->copyFromReals(state, values_);
    space_->enforceBounds(state);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    space_->copyToReals(values_, near);
    for (double& v : values_) v += rng_.uniformReal(-distance, distance);
    space_->copyFromReals(state, values_);
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    space_->copyToReals(values_, mean);
    for (double& v : values_) v = rng_.gaussian(v, std_dev);
    space_->copyFromReals(state, values_);
    space_->enforceBounds(state);
  }

 private:
  std::vector<double> lower_, upper_, values_;
};

// RRTConnect with its own generator seeded locally and an exact, order-stable nearest-neighbour
// structure, so that a query's result depends only on its inputs and seed.
class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
    setNearestNeighbors<ompl::NearestNeighborsLinear>();
  }
};

// The path simplifier with a locally seeded generator.
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// OMPL's local seeds are 32-bit and must not be zero.
std::uint32_t seed32(std::uint64_t mixed) {
  const auto folded = static_cast<std::uint32_t>(mixed ^ (mixed >> 32));
  return folded == 0 ? 1u : folded;
}

struct PlanOutcome {
  bool solved = false;
  Path path;
};

// One OMPL query: RRTConnect to an exact solution within the limit, then simplification. The
// sampler, planner and simplifier each get a seed derived from `seed`.
PlanOutcome run_ompl(const ob::StateSpacePtr& space, const std::vector<double>& lower,
                     const std::vector<double>& upper, const ob::StateValidityCheckerFn& valid,
                     double resolution, const std::vector<double>& start,
                     const std::vector<double>& goal, std::uint64_t seed, double time_limit,
                     double range_fraction) {
  const std::uint32_t sampler_seed = seed32(seed * 3 + 1);
  space->setStateSamplerAllocator([lower, upper, sampler_seed](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, lower, upper, sampler_seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(valid);
  si->setStateValidityCheckingResolution(resolution);
  si->setup();
  ob::ScopedState<> start_state(space), goal_state(space);
  space->copyFromReals(start_state.get(), start);
  space->copyFromReals(goal_state.get(), goal);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start_state, goal_state);
  auto planner = std::make_shared<SeededRRTConnect>(si, seed32(seed * 3 + 2));
  // Long extensions: measured about twice as fast as OMPL's default (0.2 of the extent) in the
  // competitive game, where most of the space is free (docs/motion.md).
  planner->setRange(range_fraction * si->getMaximumExtent());
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(time_limit));
  PlanOutcome outcome;
  // PlannerStatus converts to true for approximate solutions too: insist on an exact one.
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return outcome;
  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  SeededSimplifier simplifier(si, seed32(seed * 3 + 3));
  // Vertex reduction only: random shortcuts between points inside edges cost several times the
  // planning itself at our check resolution (docs/motion.md).
  simplifier.reduceVertices(path);
  outcome.solved = true;  // the planner and the simplifier keep every edge valid
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    std::vector<double> reals;
    space->copyToReals(reals, path.getState(i));
    outcome.path.push_back(std::move(reals));
  }
  return outcome;
}

std::string format_number(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}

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
    case MotionStatus::kNoPathWithinLimit:
      return "no_path_within_limit";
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
      return failure(MotionStatus::kInvalidRequest, "agent '" + model.name + "' is not a robot");
    if (world.agents[agent].joints.size() != model.robot->dof())
      return failure(MotionStatus::kInvalidRequest,
                     "agent '" + model.name + "' has " +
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
};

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

  auto finish = [&](const Path& path, bool from_cache) {
    std::vector<Pose2> bases;
    for (const auto& p : path) bases.push_back(Pose2{p[0], p[1], p[2]});
    bases.front() = start;  // the path was planned between the snapped ends
    bases.back() = goal;
    MotionResult result;
    result.status = MotionStatus::kSolved;
    result.from_cache = from_cache;
    result.trajectory = time_parameterise(
        bases, std::vector<Eigen::VectorXd>(bases.size(), me.joints), m.limits(agent));
    return result;
  };
  if (m.settings.use_cache) {
    if (auto hit = m.cache.find(key)) return finish(*hit, true);
  }

  CollisionWorld collision(m.scene, world, agent, m.collision_options(request, true));
  if (auto contact = collision.first_contact(start, me.joints))
    return failure(MotionStatus::kStartInvalid, "start: " + contact->description);
  collision.fix_joints(me.joints);
  const double radius = std::max(collision.fixed_radius(), 0.05);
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
  if (auto contact = collision.first_contact(goal, me.joints))
    return failure(MotionStatus::kGoalInvalid, "goal: " + contact->description);
  if (!collision.is_valid_base(snapped_start))
    return failure(MotionStatus::kStartInvalid, "start: within the cache grid of a contact");
  if (!collision.is_valid_base(snapped_goal))
    return failure(MotionStatus::kGoalInvalid, "goal: within the cache grid of a contact");

  Path path;
  if (snapped_start == snapped_goal) {
    path = {{start.x, start.y, start.yaw}, {goal.x, goal.y, goal.yaw}};
  } else {
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds xy(2);
    xy.setLow(0, lo_x);
    xy.setHigh(0, hi_x);
    xy.setLow(1, lo_y);
    xy.setHigh(1, hi_y);
    space->setBounds(xy);
    // Weigh turning by the robot's radius, so that distance bounds how far any point moves.
    space->setSubspaceWeight(1, radius);
    // OMPL counts check steps per subspace: translation and turning each move a point by at most
    // half a check step between two checks.
    const double step = m.settings.base_check_step;
    const double extent_xy = std::hypot(hi_x - lo_x, hi_y - lo_y);
    const double fraction = std::min(step / 2 / extent_xy, step / 2 / radius / M_PI);
    const CollisionWorld* checker = &collision;
    const ob::StateValidityCheckerFn valid = [checker](const ob::State* state) {
      const auto* s = state->as<ob::SE2StateSpace::StateType>();
      return checker->is_valid_base(Pose2{s->getX(), s->getY(), s->getYaw()});
    };
    const PlanOutcome outcome =
        run_ompl(space, {lo_x, lo_y, -M_PI}, {hi_x, hi_y, M_PI}, valid, fraction,
                 {snapped_start.x, snapped_start.y, snapped_start.yaw},
                 {snapped_goal.x, snapped_goal.y, snapped_goal.yaw}, key.mix(m.seed),
                 request.time_limit_s, m.settings.range_fraction);
    if (!outcome.solved)
      return failure(
          MotionStatus::kNoPathWithinLimit,
          "no collision-free base path found within " + format_number(request.time_limit_s) + " s");
    path = outcome.path;
  }
  if (m.settings.use_cache) m.cache.store(key, path);
  return finish(path, false);
}

MotionResult MotionPlanner::plan_arm(const WorldState& world, int agent, int hand,
                                     const std::vector<double>& goal_values,
                                     const MotionRequest& request) {
  Impl& m = *impl_;
  if (auto bad = m.check_agent(world, agent)) return *bad;
  const RobotModel& robot = *m.scene->agents[agent].robot;
  if (hand < 0 || hand >= static_cast<int>(robot.hands().size()))
    return failure(MotionStatus::kInvalidRequest,
                   "robot '" + robot.name() + "' has no hand " + std::to_string(hand));
  const RobotHand& h = robot.hands()[hand];
  const std::size_t n = h.arm_q_indices.size();
  if (goal_values.size() != n)
    return failure(MotionStatus::kInvalidRequest,
                   "hand '" + h.name + "' has " + std::to_string(n) + " arm joints, the goal " +
                       std::to_string(goal_values.size()) + " values");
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
      return failure(MotionStatus::kStartInvalid,
                     "start: joint '" + joint.name + "' at " + format_number(start[i]) + limits);
    if (outside(goal_values[i]))
      return failure(MotionStatus::kGoalInvalid, "goal: joint '" + joint.name + "' at " +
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

  auto finish = [&](const Path& path, bool from_cache) {
    std::vector<Eigen::VectorXd> joints(path.size(), me.joints);
    for (std::size_t k = 0; k < path.size(); ++k)
      for (std::size_t i = 0; i < n; ++i) joints[k][h.arm_q_indices[i]] = path[k][i];
    joints.front() = me.joints;  // the path was planned between the snapped ends
    joints.back() = goal_q;
    MotionResult result;
    result.status = MotionStatus::kSolved;
    result.from_cache = from_cache;
    result.trajectory =
        time_parameterise(std::vector<Pose2>(path.size(), me.base), joints, m.limits(agent));
    return result;
  };
  if (m.settings.use_cache) {
    if (auto hit = m.cache.find(key)) return finish(*hit, true);
  }

  CollisionWorld collision(m.scene, world, agent, m.collision_options(request, false));
  if (auto contact = collision.first_contact(me.base, me.joints))
    return failure(MotionStatus::kStartInvalid, "start: " + contact->description);
  if (auto contact = collision.first_contact(me.base, goal_q))
    return failure(MotionStatus::kGoalInvalid, "goal: " + contact->description);
  collision.fix_base_for_arm(me.base, me.joints, hand);
  Eigen::VectorXd probe = me.joints;
  auto valid_arm = [&](const std::vector<double>& values) {
    for (std::size_t i = 0; i < n; ++i) probe[h.arm_q_indices[i]] = values[i];
    return collision.is_valid_arm(probe);
  };
  if (!valid_arm(snapped_start))
    return failure(MotionStatus::kStartInvalid, "start: within the cache grid of a contact");
  if (!valid_arm(snapped_goal))
    return failure(MotionStatus::kGoalInvalid, "goal: within the cache grid of a contact");

  Path path;
  if (snapped_start == snapped_goal) {
    path = {start, goal_values};
  } else {
    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
    ob::RealVectorBounds bounds(static_cast<unsigned>(n));
    for (std::size_t i = 0; i < n; ++i) {
      bounds.setLow(static_cast<unsigned>(i), lower[i]);
      bounds.setHigh(static_cast<unsigned>(i), upper[i]);
    }
    space->setBounds(bounds);
    // A joint step of d (Euclidean) moves a point by at most lever * sqrt(n) * d.
    const double lever = std::max(collision.arm_lever(), 0.05);
    const double joint_step = m.settings.check_step / (lever * std::sqrt(static_cast<double>(n)));
    double extent = 0;
    for (std::size_t i = 0; i < n; ++i) extent += (upper[i] - lower[i]) * (upper[i] - lower[i]);
    extent = std::max(std::sqrt(extent), 1e-9);
    const ob::StateValidityCheckerFn valid = [&, n](const ob::State* state) {
      const double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
      for (std::size_t i = 0; i < n; ++i) probe[h.arm_q_indices[i]] = values[i];
      return collision.is_valid_arm(probe);
    };
    const PlanOutcome outcome =
        run_ompl(space, lower, upper, valid, std::min(1.0, joint_step / extent), snapped_start,
                 snapped_goal, key.mix(m.seed), request.time_limit_s, m.settings.range_fraction);
    if (!outcome.solved)
      return failure(MotionStatus::kNoPathWithinLimit,
                     "no collision-free path for arm '" + h.name + "' found within " +
                         format_number(request.time_limit_s) + " s");
    path = outcome.path;
  }
  if (m.settings.use_cache) m.cache.store(key, path);
  return finish(path, false);
}

}  // namespace selfsim
