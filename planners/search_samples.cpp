// Motion samples: the same actions with the motions of other planner seeds.
#include "planners/search_samples.hpp"

#include "engine/bt/tree.hpp"
#include "engine/model/seeds.hpp"

namespace selfsim::search_detail {

bool forbids_being_seen(const GoalProgress& goal) {
  const CompiledClause* clause = goal.clause.get();
  if (clause == nullptr || clause->kind != Clause::Kind::kAttitude) return false;
  if (clause->attitude == AttitudeKind::kNotSees) return true;
  return goal.modality == Modality::kNever && clause->attitude == AttitudeKind::kSees;
}

int broken_hidden_goal(const GoalTracker& goals) {
  for (std::size_t g = 0; g < goals.goals().size(); ++g) {
    const GoalProgress& goal = goals.goals()[g];
    if (goal.status == GoalStatus::kFailed && forbids_being_seen(goal)) {
      return static_cast<int>(g);
    }
  }
  return -1;
}

std::string seed_port(const ActionType& type) {
  for (const PortSpec& port : type.ports) {
    if (port.type == PortType::kSeed) return port.key;
  }
  return "";
}

std::uint64_t motion_sample_seed(std::uint64_t seed, int k) {
  return k == 0 ? seed : splitmix64(seed + static_cast<std::uint64_t>(k));
}

std::vector<PlanStep> motion_sample(const std::vector<PlanStep>& steps,
                                    const ActionRegistry& registry, int k) {
  std::vector<PlanStep> sample = steps;
  for (PlanStep& step : sample) {
    const std::string key = seed_port(registry.at(step.action));
    if (key.empty() || !step.params.has(key)) continue;
    const Expected<std::uint64_t> bound = step.params.seed(key);
    if (bound.ok()) step.params.set(key, std::to_string(motion_sample_seed(bound.value(), k)));
  }
  return sample;
}

namespace {

SampleBreak broken_in(const GoalTracker& goals) {
  const int broken = broken_hidden_goal(goals);
  if (broken < 0) return SampleBreak{};
  return SampleBreak{broken, goals.goals()[static_cast<std::size_t>(broken)].frame};
}

}  // namespace

bool held(const SampleBreak& broken, std::vector<GoalFate>& fates) {
  if (broken.goal < 0) return true;
  GoalFate& fate = fates[static_cast<std::size_t>(broken.goal)];
  ++fate.violated;
  if (fate.earliest_violation_frame < 0 || broken.frame < fate.earliest_violation_frame) {
    fate.earliest_violation_frame = broken.frame;
  }
  return false;
}

SampleBreak action_samples_broken(Simulator& sampler, const Simulator::Snapshot& state,
                                  bool initial, const ActionRegistry& registry,
                                  const ActionType& type, const ActionParams& params,
                                  const SearchOptions& options, SearchStats& stats) {
  const std::string key = seed_port(type);
  if (key.empty() || !params.has(key)) return SampleBreak{};
  const Expected<std::uint64_t> bound = params.seed(key);
  if (!bound.ok()) return SampleBreak{};
  for (int k = 1; k < options.motion_samples; ++k) {
    ++stats.motion_checks;
    ActionParams sample = params;
    sample.set(key, std::to_string(motion_sample_seed(bound.value(), k)));
    sampler.restore(state);
    sampler.set_tree(bt::Tree(type.name, bt::action(registry, type.name, sample)));
    bt::Status status = initial ? sampler.advance() : sampler.tick_in_frame();
    for (std::int64_t ran = 0;; ++ran) {
      sampler.settle();
      ++stats.frames;
      const SampleBreak broken = broken_in(sampler.goals());
      if (broken.goal >= 0) return broken;
      // A sample whose motion fails or runs too long broke nothing by what it showed.
      if (status != bt::Status::kRunning || ran >= options.max_action_frames ||
          stats.frames >= options.max_frames) {
        break;
      }
      status = sampler.advance();
    }
  }
  return SampleBreak{};
}

SampleBreak plan_samples_broken(const Problem& problem, const std::vector<PlanStep>& steps,
                                const SearchOptions& options, SearchStats& stats) {
  for (int k = 1; k < options.motion_samples; ++k) {
    ++stats.motion_checks;
    Simulator sample = problem.simulator();
    sample.set_tree(
        sequence_tree(motion_sample(steps, problem.registry(), k), problem.registry(), "sample"));
    while (!sample.idle() && stats.frames < options.max_frames) {
      sample.step();
      ++stats.frames;
    }
    sample.finish_goals();
    const SampleBreak broken = broken_in(sample.goals());
    if (broken.goal >= 0) return broken;
  }
  return SampleBreak{};
}

}  // namespace selfsim::search_detail
