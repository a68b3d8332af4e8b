// The planner reaches actions through their context, never inside them: actions without one do
// not apply, snapshots carry none, and the query side is asked of a const simulator.
#include <catch2/catch.hpp>

#include "engine/sim/simulator.hpp"
#include "engine/trace/trace.hpp"
#include "game.hpp"
#include "planners/motion.hpp"
#include "tests/support/builtin_registry.hpp"

using namespace selfsim;

namespace {

const Scene& game_scene() {
  static const Scene scene =
      load_scene(std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json");
  return scene;
}

const ActionRegistry& builtins() { return testing::builtin_registry(); }

}  // namespace

TEST_CASE("a motion action without a planner in its context does not apply, and says why") {
  test::Game game;
  ActionQuery bare = game.query();
  bare.services = nullptr;
  for (const std::string name : {"navigate", "turn", "grab", "posture", "look_at", "point_at"}) {
    INFO(name);
    const std::unique_ptr<Action> action = builtins().create(name);
    REQUIRE(action->applicable(game.query()).applicable);
    const Applicability without = action->applicable(bare);
    CHECK_FALSE(without.applicable);
    CHECK(without.reason.find("no motion planner") == 0);
    CHECK(all_valid_parameters(*action, bare).empty());
  }
  // wait needs no planner.
  CHECK(builtins().create("wait")->applicable(bare).applicable);
}

TEST_CASE("the query side is asked of a const simulator's state") {
  MotionPlanner planner(game_scene().model, 1);
  Simulator simulator = Simulator::from_scene(game_scene());
  simulator.services().provide(&planner);
  const Simulator& view = simulator;
  const ActionQuery query = view.action_query();
  REQUIRE(query.world == &view.world());
  REQUIRE(query.service<MotionPlanner>() == &planner);
  const std::unique_ptr<Action> posture = builtins().create("posture");
  REQUIRE(posture->applicable(query).applicable);
  // Three postures other than home for each of the two hands.
  CHECK(all_valid_parameters(*posture, query).size() == 6);
  // At the start the robot stands at the repository, the cylinder within reach: grab's
  // parameter sets and their expectations come from the const state too.
  const std::unique_ptr<Action> grab = builtins().create("grab");
  const std::vector<ActionParams> grabs = all_valid_parameters(*grab, query);
  REQUIRE_FALSE(grabs.empty());
  const std::vector<Expectation> expected = grab->expectations(query, grabs.front());
  REQUIRE(expected.size() == 1);
  CHECK(expected.front().kind == Expectation::Kind::kHeld);
  CHECK(expected.front().agent == view.agent());
  CHECK(view.scene().objects[expected.front().object].id == grabs.front().text("object").value());
}

TEST_CASE("a branch restored from a snapshot plans with its own planner, and the same motion") {
  MotionPlanner first_planner(game_scene().model, 1);
  MotionPlanner branch_planner(game_scene().model, 1);
  Simulator first = Simulator::from_scene(game_scene());
  first.services().provide(&first_planner);
  first.start_action(builtins(), "posture", {{"hand", "right"}, {"posture", "front"}});
  first.step();  // planned now, with the first planner
  REQUIRE(first_planner.cache_stats().misses == 1);
  const Simulator::Snapshot snapshot = first.snapshot();

  Simulator branch = Simulator::from_scene(game_scene());
  branch.services().provide(&branch_planner);
  branch.restore(snapshot);
  // The running posture continues in both from the snapshot without planning again.
  REQUIRE(first.run_until_idle() == RunStatus::kSucceeded);
  REQUIRE(branch.run_until_idle() == RunStatus::kSucceeded);
  CHECK(branch_planner.cache_stats().misses == 0);
  // The next motion of each is planned by that branch's planner alone.
  for (Simulator* simulator : {&first, &branch}) {
    simulator->start_action(builtins(), "posture", {{"hand", "right"}, {"posture", "side"}});
    REQUIRE(simulator->run_until_idle() == RunStatus::kSucceeded);
  }
  CHECK(first_planner.cache_stats().misses == 2);
  CHECK(branch_planner.cache_stats().misses == 1);
  CHECK(state_json(first) == state_json(branch));
}
