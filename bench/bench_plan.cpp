// The search on the paper's three conditions: plan time and sequences tried with each strategy
// (a fresh motion planner each time, so motion planning is paid in full), and the paper's literal
// loop (every sequence re-simulated from the start) against the snapshot search on the same goals.
#include <chrono>
#include <cstdio>
#include <string>

#include "actions/builtins.hpp"
#include "engine/sim/problem.hpp"
#include "planners/motion.hpp"
#include "planners/search.hpp"

using namespace selfsim;

namespace {

const std::string kGame = std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/";

struct Run {
  SearchResult result;
  double ms = 0;
};

Run plan(const std::string& goals, SearchStrategy strategy, const std::vector<std::string>& actions,
         int max_depth, long long max_sequences) {
  ActionRegistry registry;
  register_builtin_actions(registry);
  Problem problem = Problem::load(kGame + "scene.json", registry);
  problem.load_goals(kGame + "game.goals", goals);
  MotionPlanner planner(problem.scene().model, 1);
  problem.services().provide(&planner);
  SearchOptions options;
  options.strategy = strategy;
  options.actions = actions;
  options.max_depth = max_depth;
  options.max_sequences = max_sequences;
  const auto start = std::chrono::steady_clock::now();
  Run run;
  run.result = search(problem, options);
  run.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return run;
}

void print(const char* goals, const char* strategy, const Run& run) {
  const SearchStats& s = run.result.stats;
  std::printf("%-6s %-20s %-9s %6zu actions %7lld sequences %9lld frames %9.1f ms%s%s\n", goals,
              strategy, run.result.found ? "found" : "NOT FOUND", run.result.steps.size(),
              s.simulations, s.frames, run.ms, s.stopped_by.empty() ? "" : "  stopped by ",
              s.stopped_by.c_str());
}

}  // namespace

int main() {
  std::printf("== each condition, each strategy (all built-in actions, depth 8, 3000 sequences)\n");
  for (const char* goals : {"open", "hide", "decoy"}) {
    for (SearchStrategy strategy : {SearchStrategy::kBestFirst, SearchStrategy::kDepthFirst,
                                    SearchStrategy::kIterativeDeepening}) {
      print(goals, strategy_name(strategy), plan(goals, strategy, {}, 8, 3000));
    }
  }
  std::printf(
      "\n== the literal loop against snapshots (dfs order; grab, navigate, place, posture;"
      " depth 5, 300 sequences)\n");
  for (const char* goals : {"open", "hide"}) {
    const std::vector<std::string> actions = {"grab", "navigate", "place", "posture"};
    const Run snapshots = plan(goals, SearchStrategy::kDepthFirst, actions, 5, 300);
    const Run literal = plan(goals, SearchStrategy::kLiteral, actions, 5, 300);
    print(goals, "dfs (snapshots)", snapshots);
    print(goals, "literal", literal);
    std::printf("%-6s literal / snapshots: %.2fx the time, %.2fx the frames\n", goals,
                literal.ms / snapshots.ms,
                static_cast<double>(literal.result.stats.frames) /
                    static_cast<double>(snapshots.result.stats.frames));
  }
  return 0;
}
