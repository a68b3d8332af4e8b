// The key test of the actions, in C++: the hand-written carry trees of the competitive game run
// in the simulator with the built-in actions; carried openly the human sees the cylinder carried,
// behind the back never (the robot's model of the human, by geometry).
#include <catch2/catch.hpp>

#include "actions/builtins.hpp"
#include "dsl/parser.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/simulator.hpp"
#include "planners/motion.hpp"

using namespace selfsim;

namespace {

const std::string kGame = std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/";

// Runs trees/NAME with goals `goals` from the start of the game; returns the finished simulator
// and, in `first_end`, the frame its first action ended on.
Simulator run_tree(const std::string& name, const std::string& goals,
                   std::int64_t* first_end = nullptr) {
  const Scene scene = load_scene(kGame + "scene.json");
  MotionPlanner planner(scene.model, 1);
  ActionRegistry registry;
  register_builtin_actions(registry);
  Simulator simulator = Simulator::from_scene(scene);
  simulator.services().provide(&planner);
  bt::TreeReadOptions read;
  read.registry = &registry;
  read.scene = scene.model.get();
  read.agent = simulator.agent();
  simulator.set_tree(bt::load_tree(kGame + "trees/" + name, read));
  const GoalFile file = parse_goal_file("goals g { " + goals + " }", "test.goals");
  simulator.set_goals(GoalTracker(simulator.scene(), file.sets[0].goals, simulator.agent()));
  ActionLog log;
  simulator.add_listener(&log);
  REQUIRE(simulator.run_until_idle() == RunStatus::kSucceeded);
  simulator.remove_listener(&log);
  simulator.finish_goals();
  if (first_end != nullptr) *first_end = log.records().front().end_frame;
  simulator.services().provide<MotionPlanner>(nullptr);  // the planner dies with this scope
  return simulator;
}

}  // namespace

TEST_CASE("carried openly from the repository to the goal, the cylinder is seen carried") {
  std::int64_t grab_end = -1;
  const Simulator simulator = run_tree(
      "carry_open.json", "cylinder in robot_goal; human sees robot carries cylinder", &grab_end);
  const std::vector<GoalProgress>& goals = simulator.goals().goals();
  CHECK(goals[0].status == GoalStatus::kSatisfied);
  CHECK(goals[1].status == GoalStatus::kSatisfied);
  // Seen once the carry has begun, not before the grab ended.
  CHECK(goals[1].frame > grab_end);
}

TEST_CASE("carried behind the back, the cylinder is never seen carried, yet the robot is") {
  const Simulator simulator =
      run_tree("carry_hidden.json",
               "cylinder in robot_goal; human not-sees robot carries cylinder; human sees robot");
  const std::vector<GoalProgress>& goals = simulator.goals().goals();
  CHECK(goals[0].status == GoalStatus::kSatisfied);
  CHECK(goals[1].status == GoalStatus::kSatisfied);
  CHECK(goals[1].frame == simulator.frame());  // held to the very end
  CHECK(goals[2].status == GoalStatus::kSatisfied);
}
