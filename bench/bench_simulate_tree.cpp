// Simulated frames per second while a hand-written tree of the competitive game runs with the
// built-in actions (motion planning included), against the same simulator stepping with no tree.
#include <chrono>
#include <cstdio>

#include "actions/builtins.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/sim/simulator.hpp"
#include "planners/motion.hpp"

using namespace selfsim;

namespace {

const std::string kGame = std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main() {
  const Scene scene = load_scene(kGame + "scene.json");
  MotionPlanner planner(scene.model, 1);
  ActionRegistry registry;
  register_builtin_actions(registry);
  bt::TreeReadOptions read;
  read.registry = &registry;
  read.scene = scene.model.get();
  Simulator start = Simulator::from_scene(scene);
  start.services().provide(&planner);  // copies of `start` share the pointer, not a planner
  read.agent = start.agent();
  const bt::Tree tree = bt::load_tree(kGame + "trees/carry_hidden.json", read);

  // Baseline: the same number of frames with no tree (minds and goals only).
  const int runs = 5;
  long long tree_frames = 0;
  double cold_s = 0, warm_s = 0;
  for (int run = 0; run < runs; ++run) {
    if (run == 0) planner.clear_cache();
    Simulator simulator = start;
    simulator.set_tree(tree);
    const auto t0 = std::chrono::steady_clock::now();
    simulator.run_until_idle();
    (run == 0 ? cold_s : warm_s) += seconds_since(t0);
    tree_frames = simulator.frame();
  }
  warm_s /= runs - 1;
  Simulator idle = start;
  idle.set_tree(bt::Tree(
      "idle", bt::action(registry, "wait", {{"seconds", std::to_string(tree_frames / 30.0)}})));
  const auto t0 = std::chrono::steady_clock::now();
  idle.run_until_idle();
  const double idle_s = seconds_since(t0);
  std::printf("carry_hidden: %lld frames\n", tree_frames);
  std::printf("  tree, cold motion cache: %.1f ms, %.0f frames/s\n", cold_s * 1e3,
              tree_frames / cold_s);
  std::printf("  tree, warm motion cache: %.1f ms, %.0f frames/s\n", warm_s * 1e3,
              tree_frames / warm_s);
  std::printf("  baseline (wait, same frames): %.1f ms, %.0f frames/s\n", idle_s * 1e3,
              idle.frame() / idle_s);
  std::printf("  ratio tree/baseline frames/s: cold %.3f, warm %.3f\n", idle_s / cold_s,
              idle_s / warm_s);
  return 0;
}
