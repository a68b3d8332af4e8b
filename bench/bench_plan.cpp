// The search on the paper's three conditions: plan time and sequences tried with each strategy
// (a fresh motion planner each time, so motion planning is paid in full), and the paper's literal
// loop (every sequence re-simulated from the start) against the snapshot search on the same goals,
// with the motion cache and without it (the paper's loop has no memo of motions: each re-run
// plans every motion again), with a few actions at depths 5-7 and in the main configuration (all
// built-in actions, depth 8), and how many actions it simulates again per sequence. Times are wall
// time and this thread's CPU time (what one core spent, less disturbed by a busy machine).
#include <time.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "actions/builtins.hpp"
#include "engine/sim/problem.hpp"
#include "planners/motion.hpp"
#include "planners/search.hpp"

using namespace selfsim;

namespace {

const std::string kGame = std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/";

struct Run {
  SearchResult result;
  double ms = 0;      // wall
  double cpu_ms = 0;  // this thread's CPU time
};

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

Run plan(const std::string& goals, SearchStrategy strategy, const std::vector<std::string>& actions,
         int max_depth, long long max_sequences, bool motion_cache = true,
         SearchListener* listener = nullptr) {
  ActionRegistry registry;
  register_builtin_actions(registry);
  Problem problem = Problem::load(kGame + "scene.json", registry);
  problem.load_goals(kGame + "game.goals", goals);
  MotionSettings settings;
  settings.use_cache = motion_cache;
  MotionPlanner planner(problem.scene().model, 1, settings);
  problem.services().provide(&planner);
  SearchOptions options;
  options.strategy = strategy;
  options.actions = actions;
  options.max_depth = max_depth;
  options.max_sequences = max_sequences;
  options.listener = listener;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_ms();
  Run run;
  run.result = search(problem, options);
  run.cpu_ms = thread_cpu_ms() - cpu_start;
  run.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return run;
}

void print(const char* goals, const char* strategy, const Run& run) {
  const SearchStats& s = run.result.stats;
  std::printf(
      "%-6s %-22s %-9s %2zu actions %5lld sequences %7lld frames %9.1f ms wall %9.1f ms cpu%s%s\n",
      goals, strategy, run.result.found ? "found" : "NOT FOUND", run.result.steps.size(),
      s.simulations, s.frames, run.ms, run.cpu_ms, s.stopped_by.empty() ? "" : "  stopped by ",
      s.stopped_by.c_str());
}

// Which of the sequences tried the literal loop simulates again from the start, and the actions
// it simulates again for them: every sequence but one that goes on from the one just before it
// (which ended its last action with the goals still open: `unmet`), and but one of a single action
// (no prefix to simulate again). dfs tries the same sequences in the same order.
struct Restarts : SearchListener {
  long long sequences = 0, restarts = 0, prefix_actions = 0;
  long long last_id = -1;
  bool last_goes_on = false;
  void sequence_tried(const TriedSequence& tried) override {
    ++sequences;
    if (!(tried.parent == last_id && last_goes_on) && tried.steps.size() > 1) {
      ++restarts;
      prefix_actions += static_cast<long long>(tried.steps.size()) - 1;
    }
    last_id = tried.id;
    last_goes_on = tried.end == "unmet";
  }
};

}  // namespace

// bench_plan [all | best-first | literal] [CONDITION]: everything (the default), or one part;
// with a condition (open, hide, decoy), only its lines (e.g. to profile one under callgrind).
int main(int argc, char** argv) {
  const std::string part = argc > 1 ? argv[1] : "all";
  const std::string only = argc > 2 ? argv[2] : "";
  if ((part != "all" && part != "best-first" && part != "literal") ||
      (!only.empty() && only != "open" && only != "hide" && only != "decoy") || argc > 3) {
    std::fprintf(stderr, "usage: bench_plan [all | best-first | literal] [open | hide | decoy]\n");
    return 2;
  }
  if (part != "literal")
    std::printf(
        "== each condition, each strategy (all built-in actions, depth 8, 3000 sequences)\n");
  for (const char* goals : {"open", "hide", "decoy"}) {
    for (SearchStrategy strategy : {SearchStrategy::kBestFirst, SearchStrategy::kDepthFirst,
                                    SearchStrategy::kIterativeDeepening}) {
      if (part == "literal" || (part == "best-first" && strategy != SearchStrategy::kBestFirst) ||
          (!only.empty() && only != goals))
        continue;
      print(goals, strategy_name(strategy), plan(goals, strategy, {}, 8, 3000));
    }
  }
  if (part == "best-first") return 0;
  // The literal loop tries the sequences dfs tries, in the same order: the comparison holds on a
  // budget of sequences too, when neither finds a plan (decoy: deeper sequences).
  struct Comparison {
    const char* goals;
    int depth;
    long long sequences;
    std::vector<std::string> actions;  // empty: every built-in action
  };
  const std::vector<std::string> four = {"grab", "navigate", "place", "posture"};
  const std::vector<Comparison> comparisons = {{"open", 5, 300, four},  {"hide", 5, 300, four},
                                               {"decoy", 7, 120, four}, {"open", 8, 600, {}},
                                               {"hide", 8, 600, {}},    {"decoy", 8, 600, {}}};
  for (const Comparison& c : comparisons) {
    if (!only.empty() && only != c.goals) continue;
    if (&c == &comparisons.front())
      std::printf(
          "\n== the literal loop against snapshots (dfs order; grab, navigate, place, "
          "posture)\n");
    if (&c == &comparisons[3])
      std::printf("\n== the same in the main configuration (all built-in actions, depth 8)\n");
    const char* goals = c.goals;
    std::printf("-- %s: depth %d, %lld sequences at most\n", goals, c.depth, c.sequences);
    const std::vector<std::string>& actions = c.actions;
    Restarts restarts;
    const Run snapshots =
        plan(goals, SearchStrategy::kDepthFirst, actions, c.depth, c.sequences, true, &restarts);
    const Run literal = plan(goals, SearchStrategy::kLiteral, actions, c.depth, c.sequences);
    const Run paper = plan(goals, SearchStrategy::kLiteral, actions, c.depth, c.sequences, false);
    print(goals, "dfs (snapshots, cache)", snapshots);
    print(goals, "literal, motion cache", literal);
    print(goals, "literal, no cache", paper);
    const double frames = static_cast<double>(literal.result.stats.frames) /
                          static_cast<double>(snapshots.result.stats.frames);
    std::printf(
        "%-6s literal with the cache / snapshots: %.2fx cpu, %.2fx wall, %.2fx the frames\n", goals,
        literal.cpu_ms / snapshots.cpu_ms, literal.ms / snapshots.ms, frames);
    std::printf("%-6s literal without it / snapshots:   %.2fx cpu, %.2fx wall (the same frames)\n",
                goals, paper.cpu_ms / snapshots.cpu_ms, paper.ms / snapshots.ms);
    const double mean_prefix =
        restarts.restarts > 0
            ? static_cast<double>(restarts.prefix_actions) / static_cast<double>(restarts.restarts)
            : 0.0;
    std::printf(
        "%-6s %lld of %lld sequences restart, mean prefix %.2f actions: 1 + %.2f actions "
        "simulated again per sequence\n",
        goals, restarts.restarts, restarts.sequences, mean_prefix,
        static_cast<double>(restarts.prefix_actions) / static_cast<double>(restarts.sequences));
  }
  return 0;
}
