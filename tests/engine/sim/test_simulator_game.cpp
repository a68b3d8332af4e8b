// The competitive game in the hypothetical robot: carried openly the cylinder is seen, behind
// the back it is not (scripted actions, the real scene, minds and perception).
#include <catch2/catch.hpp>
#include <cstdio>

#include "dsl/parser.hpp"
#include "engine/sim/simulator.hpp"
#include "tests/engine/test_actions.hpp"

using namespace selfsim;

namespace {

constexpr double kPi = 3.14159265358979323846;

const ActionRegistry& registry() {
  static const ActionRegistry instance = [] {
    ActionRegistry r;
    r.add<testing::ToyGrab>("take", [] { return std::make_unique<testing::ToyGrab>(0); });
    r.add<testing::JointPosture>("posture");
    r.add<testing::Drive>("drive");
    return r;
  }();
  return instance;
}

// Carries the cylinder in the left hand, in `posture`, from the repository to the goal side.
Simulator carry(const std::string& posture) {
  const Scene scene =
      load_scene(std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json");
  Simulator simulator = Simulator::from_scene(scene);
  // Along the table to x = 0.95 over 90 frames, keeping the start's y and heading
  // (a pose port's yaw is in degrees).
  const Pose2& start = scene.initial.agents[simulator.agent()].base;
  char pose[96];
  std::snprintf(pose, sizeof pose, "0.95 %.17g %.17g", start.y, start.yaw * 180 / kPi);
  using namespace selfsim::bt;
  simulator.set_tree(Tree(
      "carry", sequence(action(registry(), "take", {{"object", "cylinder"}, {"hand", "left"}}),
                        action(registry(), "posture", {{"hand", "left"}, {"posture", posture}}),
                        action(registry(), "drive", {{"pose", pose}, {"frames", "90"}}))));
  const GoalFile goals = parse_goal_file(
      "goals g { human not-sees robot carries cylinder; human sees robot }", "game.goals");
  simulator.set_goals(GoalTracker(simulator.scene(), goals.sets[0].goals, simulator.agent()));
  REQUIRE(simulator.run_until_idle() == RunStatus::kSucceeded);
  simulator.finish_goals();
  return simulator;
}

}  // namespace

TEST_CASE("in the competitive game the human sees the cylinder carried in front",
          "[simulator][game]") {
  const Simulator simulator = carry("front");
  const std::vector<GoalProgress>& goals = simulator.goals().goals();
  REQUIRE(goals[0].status == GoalStatus::kFailed);  // seen on some frame
  REQUIRE(goals[1].status == GoalStatus::kSatisfied);
  // Seen while the robot crosses the open middle of the table, not at the repository.
  REQUIRE(goals[0].frame > 16);
}

TEST_CASE("in the competitive game the cylinder carried behind the back stays hidden",
          "[simulator][game]") {
  const Simulator simulator = carry("behind");
  const std::vector<GoalProgress>& goals = simulator.goals().goals();
  REQUIRE(goals[0].status == GoalStatus::kSatisfied);  // never seen
  REQUIRE(goals[1].status == GoalStatus::kSatisfied);  // while the robot itself was seen
  const Mind* human = simulator.mind().model_of(simulator.scene().find_agent("human"));
  REQUIRE(human != nullptr);
  REQUIRE(human->believed().objects[0].holder != simulator.agent());
}
