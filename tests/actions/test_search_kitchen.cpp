// The search with its defaults in a world unlike the game (tests/data/scenes/kitchen_island.json):
// the cook watches the robot and sees the knife where it lies on the counter, so no posture can
// hide it once it is taken up: the concealing headings and poses are offered although only one
// person must not see it (planners/concealment.hpp), and the plan turns the body between the cook
// and the knife before the grab. Checked from the plan simulated again, never by its actions.
#include <catch2/catch.hpp>
#include <string>

#include "engine/goals/evaluate.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/model/bodies.hpp"
#include "engine/sight/perception.hpp"
#include "engine/sight/sight.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "planners/concealment.hpp"
#include "planners/motion.hpp"
#include "planners/plan_report.hpp"
#include "planners/search.hpp"
#include "tests/support/builtin_registry.hpp"

namespace selfsim {
namespace {

const std::string kData = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/";

struct Kitchen {
  explicit Kitchen(const std::string& set, const std::string& scene = "kitchen_island")
      : problem(Problem::load(kData + "scenes/" + scene + ".json", testing::builtin_registry())),
        planner(problem.scene().model, 1) {
    problem.load_goals(kData + "goals/kitchen.goals", set);
    problem.services().provide(&planner);
  }
  Problem problem;
  MotionPlanner planner;
};

}  // namespace

TEST_CASE("one watcher who sees a secret where it lies brings the concealing headings",
          "[search][conceal]") {
  Kitchen kitchen("sneak");
  const Simulator simulator = kitchen.problem.simulator();
  const SceneModel& scene = simulator.scene();
  const Concealment secrets = concealment_of(scene, simulator.goals());
  REQUIRE(secrets.secrets.size() == 1);
  REQUIRE(secrets.secrets.front().watchers.size() == 1);
  // The cook sees the knife on the counter at the start: offered by default.
  const int knife = scene.find_object("knife"), cook = scene.find_agent("cook");
  const SightIndex index(world_shapes(scene, simulator.world()));
  CHECK(object_visible_fraction(scene, simulator.world(), index, cook, knife) >=
        scene.visibility_threshold);
  CHECK(offers_concealment(secrets, ConcealingHeadings::kAuto, scene, simulator.world()));
  CHECK_FALSE(offers_concealment(secrets, ConcealingHeadings::kOff, scene, simulator.world()));
  // The cook behind the north wall, the knife out of its sight: not offered.
  WorldState away = simulator.world();
  away.agents[cook].base = Pose2{-0.8, 2.8, -1.5708};
  const SightIndex away_index(world_shapes(scene, away));
  REQUIRE(object_visible_fraction(scene, away, away_index, cook, knife) <
          scene.visibility_threshold);
  CHECK_FALSE(offers_concealment(secrets, ConcealingHeadings::kAuto, scene, away));
  CHECK(offers_concealment(secrets, ConcealingHeadings::kOn, scene, away));
}

TEST_CASE("the knife is put in the drawer without the cook seeing it carried",
          "[search][conceal]") {
  Kitchen kitchen("sneak");
  const SearchResult result = search(kitchen.problem, SearchOptions{});
  INFO(result.stats.simulations << " sequences");
  REQUIRE(result.found);
  Simulator replay = kitchen.problem.simulator();
  const SceneModel& scene = replay.scene();
  const int knife = scene.find_object("knife"), cook = scene.find_agent("cook");
  const int robot = replay.agent();
  int carried = 0, believed_carried = 0;
  replay.add_frame_hook([&](const Simulator& s) {
    carried += s.world().objects[knife].holder == robot ? 1 : 0;
    const Mind* model = s.mind().model_of(cook);
    const ObjectState& believed = model->believed().objects[knife];
    believed_carried += believed.present && believed.holder == robot ? 1 : 0;
    return true;
  });
  ActionLog log;
  REQUIRE(
      replay_plan(replay, plan_tree(result, testing::builtin_registry(), "plan"), log, 30 * 600));
  CHECK(carried > 0);
  CHECK(believed_carried == 0);  // the robot's model of the cook never saw it held
  CHECK(region_of(scene, replay.world(), EntityRef{EntityRef::Kind::kObject, knife}) ==
        scene.find_region("drawer"));
  for (const GoalProgress& goal : replay.goals().goals()) {
    INFO(goal.text);
    CHECK(goal.status == GoalStatus::kSatisfied);
  }
}

TEST_CASE("an agent that must not be seen is no object's secret", "[search][conceal]") {
  // The robot is agent 0 and the knife object 0: the agent's index is not taken for an object.
  Kitchen kitchen("unseen_robot");
  const Simulator simulator = kitchen.problem.simulator();
  REQUIRE(simulator.scene().find_agent("robot") == 0);
  CHECK(concealment_of(simulator.scene(), simulator.goals()).secrets.empty());
}

}  // namespace selfsim
