// The embedding side of a plugin: a controller that loads a plugin's actions through the API
// (load_plugin, as `--plugin` does) and runs a tree that uses them in the hypothetical robot.
//
//   custom_action_example PLUGIN SCENE TREE
//   (e.g. libselfsim_wave.so examples/competitive_game/scene.json examples/custom_action/wave.json)
#include <cstdio>
#include <iostream>

#include "actions/builtins.hpp"
#include "dsl/diagnostics.hpp"
#include "engine/action/plugin.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "engine/sim/simulator.hpp"
#include "planners/motion.hpp"

int main(int argc, char** argv) {
  using namespace selfsim;
  if (argc != 4) {
    std::cerr << "usage: custom_action_example PLUGIN SCENE TREE\n";
    return 2;
  }
  try {
    ActionRegistry registry;
    register_builtin_actions(registry);
    load_plugin(argv[1], registry);  // registers `wave`

    // The planner is a mutable service: the simulator hands it to actions through their context
    // and never copies it into a snapshot.
    Problem problem = Problem::load(argv[2], registry);
    MotionPlanner planner(problem.scene().model, 1);
    problem.services().provide(&planner);
    Simulator simulator = problem.simulator();
    simulator.set_tree(problem.load_tree(argv[3]));
    ActionLog log;
    simulator.add_listener(&log);
    const RunStatus status = simulator.run_until_idle();
    for (const ActionRecord& record : log.records()) {
      std::printf("%6.3f s .. %6.3f s  %s %s: %s\n", record.start_s, record.end_s,
                  record.action.c_str(), record.params.to_string().c_str(),
                  status_name(record.outcome));
    }
    std::printf("%s after %lld frames\n", run_status_name(status),
                static_cast<long long>(simulator.frame()));
    return status == RunStatus::kSucceeded ? 0 : 1;
  } catch (const InputError& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }
}
