// The plan's replay and its JSON.
#include "planners/plan_report.hpp"

#include "engine/bt/tree_json.hpp"
#include "engine/trace/trace.hpp"

namespace selfsim {

namespace {

std::string at_frame(std::int64_t frame, double dt) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f", static_cast<double>(frame) * dt);
  return "frame " + std::to_string(frame) + " (" + seconds + " s)";
}

}  // namespace

bool replay_plan(Simulator& simulator, const bt::Tree& tree, ActionLog& log,
                 std::int64_t max_frames) {
  simulator.add_listener(&log);
  simulator.set_tree(tree);
  const RunStatus run = simulator.run_until_idle(max_frames);
  simulator.finish_goals();
  simulator.remove_listener(&log);
  bool met = run == RunStatus::kSucceeded;
  for (const GoalProgress& goal : simulator.goals().goals()) {
    met = met && goal.status == GoalStatus::kSatisfied;
  }
  return met;
}

std::string goal_account(const GoalProgress& goal, std::int64_t last_frame, double dt) {
  const std::string frames = "frames 1.." + std::to_string(last_frame);
  const bool met = goal.status == GoalStatus::kSatisfied;
  switch (goal.modality) {
    case Modality::kEventually:
      return met ? "held first on " + at_frame(goal.frame, dt) : "held on none of " + frames;
    case Modality::kNever:
      return met ? "held on none of " + frames : "held on " + at_frame(goal.frame, dt);
    case Modality::kAlways:
      return met ? "held on every one of " + frames : "broken on " + at_frame(goal.frame, dt);
    case Modality::kFinally:
      return met ? "held on the last frame, " + at_frame(last_frame, dt)
                 : "did not hold on the last frame, " + at_frame(last_frame, dt);
  }
  return "";
}

nlohmann::ordered_json plan_json(const Problem& problem, const SearchResult& result,
                                 const Simulator& replay, const ActionLog& log,
                                 const bt::Tree& tree, bool found) {
  nlohmann::ordered_json report = report_json(replay, log.records());
  nlohmann::ordered_json out;
  out["status"] = found ? "found" : "not_found";
  out["goalset"] = problem.goal_set_name();
  out["seed"] = result.seed;
  out["goals_met"] = result.goals_met;
  out["actions"] = report["actions"];
  nlohmann::ordered_json goals = report["goals"];
  const std::vector<GoalProgress>& progress = replay.goals().goals();
  for (std::size_t i = 0; i < goals.size() && i < progress.size(); ++i) {
    goals[i]["why"] = goal_account(progress[i], replay.frame(), replay.dt());
  }
  out["goals"] = goals;
  nlohmann::ordered_json fates = nlohmann::ordered_json::array();
  for (const GoalFate& fate : result.fates) {
    fates.push_back({{"goal", fate.goal},
                     {"violated_in", fate.violated},
                     {"unmet_in", fate.unmet},
                     {"earliest_violation_frame", fate.earliest_violation_frame}});
  }
  out["fates"] = fates;
  out["final"] = report["final"];
  const SearchStats& stats = result.stats;
  nlohmann::ordered_json s;
  s["strategy"] = stats.strategy;
  s["simulations"] = stats.simulations;
  s["frames"] = stats.frames;
  s["failed_sequences"] = stats.failed_sequences;
  s["expanded"] = stats.expanded;
  s["motion_checks"] = stats.motion_checks;
  s["minimise_checks"] = stats.minimise_checks;
  s["repeated_states"] = stats.repeated_states;
  s["known_failures"] = stats.known_failures;
  s["max_depth_reached"] = stats.max_depth_reached;
  s["stopped_by"] = stats.stopped_by;
  s["wall_ms"] = stats.wall_ms;
  out["stats"] = s;
  out["tree"] = nlohmann::ordered_json::parse(bt::save_tree_json(tree));
  return out;
}

}  // namespace selfsim
