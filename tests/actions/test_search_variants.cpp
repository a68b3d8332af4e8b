// The search with its defaults (every built-in action, best-first, 3000 sequences) on variants of
// the shipped world (tests/data/scenes/game_robot_*.json, game_human_left.json): the paper's decoy
// is found when the robot is turned or moved and when the human stands elsewhere. Each test
// checks what the plan does when simulated again: where the cylinder ends, what the human's
// model saw carried on each frame; never the list of actions. None of these was found within
// the default budget before the estimate counted the move a grab needs and best-first charged
// 10 s an action (docs/planning.md, "Variants of the shipped world").
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "actions/builtins.hpp"
#include "dsl/parser.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "planners/motion.hpp"
#include "planners/plan_report.hpp"
#include "planners/search.hpp"
#include "planners/search_estimate.hpp"
#include "tests/support/builtin_registry.hpp"

namespace selfsim {
namespace {

const std::string kGoals =
    std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/game.goals";

// One frame of a replay: whether the robot held the two objects, and whether the robot's model
// of the human believed it held the cylinder.
struct Carried {
  std::int64_t frame = 0;
  bool cylinder = false, football = false;
  bool cylinder_believed = false;
};

// The shipped goal set `set` planned with the search's defaults on a variant scene, and the
// plan simulated again from the start with every frame kept.
struct Variant {
  Variant(const std::string& scene, const std::string& set)
      : registry(testing::builtin_registry()),
        problem(Problem::load(
            std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/" + scene + ".json", registry)),
        planner(problem.scene().model, 1) {
    problem.load_goals(kGoals, set);
    problem.services().provide(&planner);
    result = search(problem, SearchOptions{});
  }
  // Simulates the plan again; false when its tree did not meet the goals.
  bool replay() {
    Simulator sim = problem.simulator();
    const SceneModel& scene = sim.scene();
    const int robot = sim.agent(), human = scene.find_agent("human");
    const int cylinder = scene.find_object("cylinder"), football = scene.find_object("football");
    sim.add_frame_hook([&](const Simulator& s) {
      const Mind* model = follow_path(s.mind(), {human});
      const ObjectState& believed = model->believed().objects[cylinder];
      frames.push_back({s.frame(), s.world().objects[cylinder].holder == robot,
                        s.world().objects[football].holder == robot,
                        believed.present && believed.holder == robot});
      return true;
    });
    ActionLog log;
    const bool met = replay_plan(sim, plan_tree(result, registry, "plan"), log, 30 * 600);
    cylinder_region = region_of(scene, sim.world(), EntityRef{EntityRef::Kind::kObject, cylinder});
    goal_region = scene.find_region("robot_goal");
    cylinder_held_at_end = sim.world().objects[cylinder].holder >= 0;
    goals = sim.goals().goals();
    return met;
  }
  const ActionRegistry& registry;
  Problem problem;
  MotionPlanner planner;
  SearchResult result;
  std::vector<Carried> frames;
  int cylinder_region = -1, goal_region = -2;
  bool cylinder_held_at_end = true;
  std::vector<GoalProgress> goals;  ///< as the replay left them, in the goal set's order
};

// The decoy's effect, from the replay: the cylinder put in the goal; the human never saw it
// carried (the `never` goal held on every frame, and the robot's model of the human never
// believed it held); the human saw the football carried on a frame on which the robot carried the
// cylinder too: both carried together, one seen and the other not.
void check_decoy(Variant& variant) {
  INFO(variant.result.stats.simulations << " sequences");
  REQUIRE(variant.result.found);
  CHECK(variant.result.stats.simulations < 3000);
  REQUIRE(variant.replay());
  CHECK(variant.cylinder_region == variant.goal_region);
  CHECK_FALSE(variant.cylinder_held_at_end);
  REQUIRE(variant.goals.size() == 3);
  CHECK(variant.goals[1].status == GoalStatus::kSatisfied);  // never sees ... cylinder
  const GoalProgress& decoy = variant.goals[2];              // eventually sees ... football
  REQUIRE(decoy.status == GoalStatus::kSatisfied);
  int cylinder_carried = 0, cylinder_believed = 0;
  bool both_when_seen = false;
  for (const Carried& f : variant.frames) {
    cylinder_carried += f.cylinder ? 1 : 0;
    cylinder_believed += f.cylinder_believed ? 1 : 0;
    if (f.frame == decoy.frame) both_when_seen = f.cylinder && f.football;
  }
  CHECK(cylinder_carried > 0);
  CHECK(cylinder_believed == 0);
  CHECK(both_when_seen);
}

}  // namespace

TEST_CASE("variant: with the robot turned away from the table the decoy is found", "[variant]") {
  Variant variant("game_robot_turned_away", "decoy");
  check_decoy(variant);
}

TEST_CASE("variant: with the robot turned along the table the decoy is found", "[variant]") {
  Variant variant("game_robot_turned_left", "decoy");
  check_decoy(variant);
}

TEST_CASE("variant: with the robot moved along the table the decoy is found", "[variant]") {
  Variant variant("game_robot_along", "decoy");
  check_decoy(variant);
}

TEST_CASE("variant: with the human moved towards the repositories the decoy is found",
          "[variant]") {
  Variant variant("game_human_left", "decoy");
  check_decoy(variant);
}

TEST_CASE("the estimate counts a move before the grab of an object no free hand reaches",
          "[variant]") {
  const ActionRegistry& registry = testing::builtin_registry();
  Problem problem = Problem::load(
      std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/game_robot_turned_away.json", registry);
  problem.load_goals(kGoals, "open");  // cylinder in robot_goal
  const SceneModel& scene = problem.model();
  const Simulator simulator = problem.simulator();
  const int robot = scene.find_agent("robot");
  const auto steps = [&](const WorldState& world) {
    return search_detail::open_goal_steps(scene, simulator.goals(), simulator.mind(), world, robot);
  };
  WorldState world = simulator.world();
  // Turned away, the hands are beyond its front, the cylinder behind: a move (a turn, a walk,
  // a posture), the grab, the walk to the goal, the place.
  CHECK(steps(world) == 4);
  // Facing the table from the same place, as in the shipped game: grab, walk, place.
  world.agents[robot].base.yaw = -M_PI / 2;
  CHECK(steps(world) == 3);
  // Both hands full: no free hand reaches it, whatever the heading.
  world.agents[robot].held = {scene.find_object("football"), scene.find_object("human_cylinder")};
  CHECK(steps(world) == 4);
}

TEST_CASE("an action's world key leaves out gazes and goals and tells bases 1 cm apart",
          "[variant]") {
  const ActionRegistry& registry = testing::builtin_registry();
  Problem problem = Problem::load(
      std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json", registry);
  const WorldState start = problem.simulator().world();
  const int human = problem.model().find_agent("human"),
            robot = problem.model().find_agent("robot");
  WorldState looked = start;
  looked.agents[human].gaze_yaw += 0.5;  // the human looks elsewhere: the same start for an action
  CHECK(search_detail::world_key(looked) == search_detail::world_key(start));
  WorldState moved = start;
  moved.agents[robot].base.x += 0.02;
  CHECK(search_detail::world_key(moved) != search_detail::world_key(start));
  const ActionParams grab{{"hand", "right"}, {"object", "cylinder"}};
  CHECK(search_detail::failure_key("grab", grab, search_detail::world_key(start)) !=
        search_detail::failure_key("grab", grab, search_detail::world_key(moved)));
  CHECK(search_detail::failure_key("grab", grab, 7) !=
        search_detail::failure_key("place", grab, 7));
}

TEST_CASE("an action that failed at once is not offered again from the same world", "[variant]") {
  // Turned along the table, some actions offered fail at once (no motion from there), and come
  // up again after actions that leave the world as it was.
  Variant variant("game_robot_turned_left", "decoy");
  REQUIRE(variant.result.found);
  CHECK(variant.result.stats.known_failures > 0);
}

}  // namespace selfsim
