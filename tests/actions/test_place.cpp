// Putting down in a deep region reached from its side (tests/data/scenes/kitchen_island.json):
// the region's middle is beyond the arm where the robot can stand, so the resting spot is the
// free spot nearest the arm; and the search then finds `apple in island_top`.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <string>

#include "actions/grab.hpp"
#include "actions/place.hpp"
#include "actions/reach.hpp"
#include "dsl/parser.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "planners/motion.hpp"
#include "planners/plan_report.hpp"
#include "planners/search.hpp"
#include "tests/support/builtin_registry.hpp"

namespace selfsim {
namespace {

const std::string kScene =
    std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/kitchen_island.json";

struct Kitchen {
  explicit Kitchen(const std::string& goals)
      : problem(Problem::load(kScene, testing::builtin_registry())),
        planner(problem.scene().model, 1) {
    const GoalFile file = parse_goal_file("goals g { " + goals + " }", "test.goals");
    problem.set_goals(file.sets.front().goals, "g");
    problem.services().provide(&planner);
  }
  // Runs `action` with `params` to its end on `simulator`; whether it succeeded.
  bool run(Simulator& simulator, const std::string& action, const ActionParams& params) const {
    simulator.start_action(testing::builtin_registry(), action, params);
    return simulator.run_until_idle() == RunStatus::kSucceeded;
  }
  Problem problem;
  MotionPlanner planner;
};

// Whether `point` lies inside `region`'s box.
bool inside(const Region& region, const Vec3& point) {
  const Vec3 local = region.pose.inverse() * point;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(local[axis]) > region.shape.size[axis] / 2 + 1e-9) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("a deep region reached from its side is filled from that side", "[place]") {
  Kitchen k("apple in island_top");
  Simulator simulator = k.problem.simulator();
  const SceneModel& scene = simulator.scene();
  const int apple = scene.find_object("apple");
  const int island = scene.find_region("island_top");
  const Region& top = scene.regions[island];
  // At rest on the counter, the apple's spot in the island is the region's middle.
  const std::optional<Pose> resting =
      actions::resting_pose(simulator.action_query(), apple, island);
  REQUIRE(resting);
  CHECK(resting->translation().x() == Approx(top.pose.translation().x()));
  CHECK(resting->translation().y() == Approx(top.pose.translation().y()));

  // Held, the arm folded, standing north of the island facing it: the middle is out of reach.
  ActionParams grab, home, go;
  grab = ActionParams{{"hand", "right"}, {"object", "apple"}, {"seed", "1"}};
  home = ActionParams{{"hand", "right"}, {"posture", "home"}, {"seed", "1"}};
  go = ActionParams{{"pose", "0.1812 0.6761 -105"}, {"seed", "1"}};
  REQUIRE(k.run(simulator, "grab", grab));
  REQUIRE(k.run(simulator, "posture", home));
  REQUIRE(k.run(simulator, "navigate", go));
  const ActionQuery query = simulator.action_query();
  const int hand = simulator.world().objects[apple].hand;
  REQUIRE(hand >= 0);
  const Vec3 lift(0, 0, actions::grasp_lift(scene.objects[apple].shape));
  CHECK(actions::beyond_reach(query, hand, resting->translation() + lift) > 0.01);
  const std::optional<Pose> spot = actions::resting_pose(query, apple, island);
  REQUIRE(spot);
  CHECK(inside(top, spot->translation()));
  CHECK(spot->translation().y() > top.pose.translation().y());  // on the robot's side
  CHECK(actions::beyond_reach(query, hand, spot->translation() + lift) <= 0.01);
  // And the apple is put there: inside the region, at that spot.
  const ActionParams put{{"object", "apple"}, {"region", "island_top"}, {"seed", "1"}};
  REQUIRE(k.run(simulator, "place", put));
  const Vec3 at = simulator.world().objects[apple].pose.translation();
  CHECK(inside(top, at));
  CHECK((at - spot->translation()).norm() < 1e-6);
}

TEST_CASE("the search puts the apple on the island from the counter", "[place][search]") {
  Kitchen k("apple in island_top");
  SearchOptions options;
  options.max_sequences = 300;
  const SearchResult result = search(k.problem, options);
  REQUIRE(result.found);
  Simulator replay = k.problem.simulator();
  ActionLog log;
  REQUIRE(
      replay_plan(replay, plan_tree(result, testing::builtin_registry(), "plan"), log, 30 * 600));
  CHECK(replay.goals().goals().front().status == GoalStatus::kSatisfied);
  const SceneModel& scene = replay.scene();
  const int apple = scene.find_object("apple");
  CHECK(inside(scene.regions[scene.find_region("island_top")],
               replay.world().objects[apple].pose.translation()));
  CHECK(replay.world().objects[apple].holder < 0);
}
TEST_CASE("a round region's spot lies within its radius", "[place]") {
  // The robot north-east of a round island top, holding the apple: the middle is beyond the
  // arm, and of the grid's spots nearest the arm only those within the radius are taken.
  const Problem problem = Problem::load(
      std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/kitchen_round_island.json",
      testing::builtin_registry());
  MotionPlanner planner(problem.scene().model, 1);
  Simulator simulator = problem.simulator();
  simulator.services().provide(&planner);
  const SceneModel& scene = simulator.scene();
  const int apple = scene.find_object("apple");
  const Region& top = scene.regions[scene.find_region("island_top")];
  const ActionQuery query = simulator.action_query();
  const int hand = simulator.world().objects[apple].hand;
  REQUIRE(hand >= 0);
  const Vec3 lift(0, 0, actions::grasp_lift(scene.objects[apple].shape));
  REQUIRE(actions::beyond_reach(query, hand, top.pose.translation() + lift) > 0.01);
  const std::optional<Pose> spot =
      actions::resting_pose(query, apple, scene.find_region("island_top"));
  REQUIRE(spot);
  const Vec3 offset = spot->translation() - top.pose.translation();
  CHECK(std::hypot(offset.x(), offset.y()) + 0.04 <= top.shape.radius + 1e-9);
  CHECK(scene.region_at(spot->translation()) == scene.find_region("island_top"));
}

}  // namespace selfsim
