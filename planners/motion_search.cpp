// The path search: OMPL RRTConnect and path simplification, seeded per query, ended by a budget
// that counts validity checks, with OMPL's timed condition only as a safety net.
#include "planners/motion_search.hpp"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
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

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

namespace selfsim::motion_search {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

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

// One state check as the budget counts it: false (the state refused unchecked) once `limit` checks
// are made, else counted.
struct CheckCount {
  long long* checks = nullptr;
  const long long* limit = nullptr;
  long long* proven = nullptr;  // the checks a clearance proof answered
  bool spend() const {
    if (*checks >= *limit) return false;
    ++*checks;
    return true;
  }
};

// OMPL's discrete check of a base edge, in its order (the end state, then the middle of each
// stretch still unchecked, breadth first) and with its count of state checks, so that every
// answer and count is OMPL's; but a state's clearance proves free the edge's states within so
// many steps of it (SearchSpace::free_steps), and those are counted without a test. The proven
// states are truly free: the test would have found them free too.
class ProvingMotionValidator : public ob::DiscreteMotionValidator {
 public:
  ProvingMotionValidator(const ob::SpaceInformationPtr& si, const SearchSpace& space,
                         const CheckCount& count)
      : ob::DiscreteMotionValidator(si), space_(space), count_(count) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const ob::StateSpace& space = *si_->getStateSpace();
    const int steps = space.validSegmentCount(s1, s2);
    const auto* a = s1->as<ob::SE2StateSpace::StateType>();
    const auto* b = s2->as<ob::SE2StateSpace::StateType>();
    double turn = std::abs(b->getYaw() - a->getYaw());  // interpolated the short way round
    if (turn > M_PI) turn = 2 * M_PI - turn;
    // From one of the edge's states to the next.
    space_.begin_edge(Vec3(b->getX() - a->getX(), b->getY() - a->getY(), turn) /
                      std::max(steps, 1));
    proven_.assign(static_cast<std::size_t>(steps) + 1, 0);
    ob::State* test = nullptr;  // allocated for the first state that is not proven
    // The edge's state `index`, interpolated as OMPL's check does, only when it must be looked at.
    const auto state = [&](int index) -> const ob::State* {
      if (index == steps) return s2;
      if (!test) test = si_->allocState();
      space.interpolate(s1, s2, static_cast<double>(index) / static_cast<double>(steps), test);
      return test;
    };
    // A proof is worked out only as far as half the stretch the state is the middle of (the end
    // state: half the edge): the rest of the stretch gets its own (measured: fewer instructions
    // than proofs reaching farther, or less far).
    bool free = check(state, steps, steps, steps / 2 + 1);
    stretches_.clear();
    if (free && steps >= 2) {
      stretches_.emplace_back(1, steps - 1);
      for (std::size_t next = 0; next < stretches_.size(); ++next) {
        const auto [first, last] = stretches_[next];
        const int middle = (first + last) / 2;
        if (!check(state, middle, steps, (last - first) / 2 + 1)) {
          free = false;
          break;
        }
        if (first < middle) stretches_.emplace_back(first, middle - 1);
        if (last > middle) stretches_.emplace_back(middle + 1, last);
      }
    }
    if (test) si_->freeState(test);
    ++(free ? valid_ : invalid_);
    return free;
  }

 private:
  // The check of the edge's state `index` (of `steps`; `state(index)` makes it): counted, then
  // proven, or proving its neighbours up to `enough` steps away, or tested.
  template <class State>
  bool check(const State& state, int index, int steps, int enough) const {
    if (!count_.spend()) return false;
    if (proven_[index]) {
      ++*count_.proven;
      return true;
    }
    const auto* s = state(index)->template as<ob::SE2StateSpace::StateType>();
    const double coordinates[3] = {s->getX(), s->getY(), s->getYaw()};
    const double free = space_.free_steps(coordinates, index, enough);
    if (free < 0) return space_.valid(coordinates);
    const int reach = static_cast<int>(free);  // this state and its neighbours within it are free
    const int from = std::max(1, index - reach), to = std::min(steps, index + reach);
    std::fill(proven_.begin() + from, proven_.begin() + to + 1, 1);
    return true;
  }

  const SearchSpace& space_;
  const CheckCount& count_;
  mutable std::vector<char> proven_;
  mutable std::vector<std::pair<int, int>> stretches_;
};

// OMPL's local seeds are 32-bit and must not be zero.
std::uint32_t seed32(std::uint64_t mixed) {
  const auto folded = static_cast<std::uint32_t>(mixed ^ (mixed >> 32));
  return folded == 0 ? 1u : folded;
}

ob::StateSpacePtr make_space(const SearchSpace& described) {
  const std::size_t n = described.lower.size();
  if (described.kind == SearchSpace::Kind::kBase) {
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds xy(2);
    for (unsigned i = 0; i < 2; ++i) {
      xy.setLow(i, described.lower[i]);
      xy.setHigh(i, described.upper[i]);
    }
    space->setBounds(xy);
    space->setSubspaceWeight(1, described.turn_weight);
    return space;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (std::size_t i = 0; i < n; ++i) {
    bounds.setLow(static_cast<unsigned>(i), described.lower[i]);
    bounds.setHigh(static_cast<unsigned>(i), described.upper[i]);
  }
  space->setBounds(bounds);
  return space;
}

// One round of OMPL's random shortcuts between points anywhere on the path's edges (not only its
// vertices): `attempts` at most, ending after `fruitless` attempts in a row that did not shorten.
// Shortcuts may span the whole path (range 1): around a table the one that matters joins its two
// sides. Whether it shortened the path.
bool shortcut_round(og::PathSimplifier& simplifier, og::PathGeometric& path, unsigned attempts,
                    unsigned fruitless) {
  return simplifier.shortcutPath(path, attempts, fruitless, 1.0, 0.005);
}

// Shortens a path further in rounds while a round still shortens it and the simplification
// budget lasts, then drops the vertices left in line. Every accepted edge was checked at the
// search's resolution; the budget counts those checks, so where it stops depends on the inputs
// alone.
void shorten(og::PathSimplifier& simplifier, og::PathGeometric& path, int rounds,
             const MotionWork& work, const MotionBudget& budget) {
  for (int round = 0; round < rounds; ++round) {
    if (work.simplify_checks >= budget.max_simplify_checks) break;
    // Measured in the competitive game (docs/motion.md): fewer attempts leave some paths 1.4-1.5
    // times the shortest.
    const unsigned attempts = 24 + 4 * static_cast<unsigned>(path.getStateCount());
    if (!shortcut_round(simplifier, path, attempts, 12)) break;
  }
  simplifier.collapseCloseVertices(path);
  simplifier.reduceVertices(path);
}

}  // namespace

SearchOutcome search_path(const SearchSpace& described, const std::vector<double>& start,
                          const std::vector<double>& goal, std::uint64_t seed,
                          const MotionBudget& budget, double range_fraction) {
  SearchOutcome outcome;
  const ob::StateSpacePtr space = make_space(described);
  std::uint32_t sampler_seed = 1;  // each search's, read when the search allocates its sampler
  const std::vector<double>& lower = described.lower;
  const std::vector<double>& upper = described.upper;
  space->setStateSamplerAllocator([lower, upper, &sampler_seed](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, lower, upper, sampler_seed);
  });
  // Every check is counted, into the search's count while a search runs, the simplifier's after.
  // The simplification's budget: once it is spent every further state is refused unchecked, so
  // no shortcut is taken on trust and the path keeps the last form whose edges were all checked.
  const long long unbounded = std::numeric_limits<long long>::max();
  CheckCount count{&outcome.work.search_checks, &unbounded, &outcome.work.proven_checks};
  long long*& checks = count.checks;
  const long long*& limit = count.limit;
  const bool base = described.kind == SearchSpace::Kind::kBase;
  const auto& valid = described.valid;
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&count, &valid, base](const ob::State* state) {
    if (!count.spend()) return false;
    if (base) {
      const auto* s = state->as<ob::SE2StateSpace::StateType>();
      const double coordinates[3] = {s->getX(), s->getY(), s->getYaw()};
      return valid(coordinates);
    }
    return valid(state->as<ob::RealVectorStateSpace::StateType>()->values);
  });
  si->setStateValidityCheckingResolution(described.resolution);
  if (base && described.free_steps && described.begin_edge)
    si->setMotionValidator(std::make_shared<ProvingMotionValidator>(si, described, count));
  si->setup();
  ob::ScopedState<> start_state(space), goal_state(space);
  space->copyFromReals(start_state.get(), start);
  space->copyFromReals(goal_state.get(), goal);
  // The budget decides, counting work over all the searches, so a busy machine ends a search
  // where an idle one does; OMPL's timed condition is evaluated after it, as a safety net only.
  MotionWork& work = outcome.work;
  long long& needed = outcome.budget_needed;
  const ob::PlannerTerminationCondition within_budget([&work, &budget, &needed] {
    ++work.iterations;
    needed = work.search_checks + 1;
    return work.search_checks >= budget.max_validity_checks;
  });
  const ob::PlannerTerminationCondition timed =
      ob::timedPlannerTerminationCondition(budget.safety_time_s);
  bool out_of_time = false;
  const ob::PlannerTerminationCondition safety([&timed, &out_of_time] {
    out_of_time = out_of_time || timed();
    return out_of_time;
  });
  const ob::PlannerTerminationCondition stop =
      ob::plannerOrTerminationCondition(within_budget, safety);
  // Several searches, each simplified, the shortest kept: shortcuts cannot move a path to the
  // other side of an obstacle, and RRTConnect goes round either end of a table.
  std::optional<og::PathGeometric> best;
  double best_length = 0;
  const double straight = si->distance(start_state.get(), goal_state.get());
  std::uint64_t best_seed = seed;
  for (int attempt = 0; attempt < std::max(1, described.searches); ++attempt) {
    // The first search keeps the seeds a single search has always had.
    const std::uint64_t attempt_seed = seed ^ (0x9E3779B97F4A7C15ULL * attempt);
    sampler_seed = seed32(attempt_seed * 3 + 1);
    checks = &outcome.work.search_checks;
    limit = &unbounded;
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start_state, goal_state);
    auto planner = std::make_shared<SeededRRTConnect>(si, seed32(attempt_seed * 3 + 2));
    // Arms: long extensions, measured about twice as fast as OMPL's default (0.2 of the extent)
    // in the competitive game, where most of the space is free; the base: short ones, which go
    // round the near end of a table more often (docs/motion.md).
    planner->setRange(range_fraction * si->getMaximumExtent());
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(stop);
    checks = &outcome.work.simplify_checks;
    // PlannerStatus converts to true for approximate solutions too: insist on an exact one.
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
      const bool spent = work.search_checks >= budget.max_validity_checks;
      // A later search cut short by the clock would make the choice depend on the machine.
      if (!spent && out_of_time) {
        outcome.end = SearchEnd::kSafetyTime;
        return outcome;
      }
      if (!best) {
        outcome.end = SearchEnd::kBudget;
        return outcome;
      }
      break;  // the budget is spent: the shortest path so far stands
    }
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    SeededSimplifier simplifier(si, seed32(attempt_seed * 3 + 3));
    if (described.shortcut_rounds > 0) limit = &budget.max_simplify_checks;
    simplifier.reduceVertices(path);
    // A first short round tells the searches' paths apart by the way they go round obstacles.
    if (described.shortcut_rounds > 0 && described.searches > 1)
      shortcut_round(simplifier, path, 40, 16);
    const double length = path.length();
    if (!best || length < best_length) {
      best.emplace(path);
      best_length = length;
      best_seed = attempt_seed;
    }
    // No path is shorter than the straight line: one within 5 % of it needs no other search.
    if (best_length <= 1.05 * straight) break;
  }
  og::PathGeometric& path = *best;
  if (described.shortcut_rounds > 0) {
    SeededSimplifier simplifier(si, seed32(best_seed * 3 + 4));
    shorten(simplifier, path, described.shortcut_rounds, outcome.work, budget);
  }
  outcome.end = SearchEnd::kSolved;  // the planner and the simplifier keep every edge valid
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    std::vector<double> reals;
    space->copyToReals(reals, path.getState(i));
    outcome.path.push_back(std::move(reals));
  }
  return outcome;
}

}  // namespace selfsim::motion_search
