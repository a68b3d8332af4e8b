// A cooperative goal planned from a story's end (examples/cooperative): the robot, whose model of
// the human holds a false belief built from geometry, finds actions that make the human see the
// truth; Problem::start_from hands the observer's root mind to the search.
#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>

#include "actions/builtins.hpp"
#include "dsl/events.hpp"
#include "dsl/parser.hpp"
#include "engine/goals/compile.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/model/bodies.hpp"
#include "engine/replay/replay.hpp"
#include "engine/sight/perception.hpp"
#include "engine/sight/sight.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "planners/motion.hpp"
#include "planners/plan_report.hpp"
#include "planners/search.hpp"
#include "tests/support/builtin_registry.hpp"

namespace selfsim {
namespace {

const std::string kDir = std::string(SELFSIM_SOURCE_DIR) + "/examples/cooperative/";

// The cooperative problem with `goals` (goal-language text of one set), not yet started.
struct Cooperative {
  explicit Cooperative(const std::string& goals)
      : registry(testing::builtin_registry()),
        problem(Problem::load(kDir + "scene.json", registry)),
        planner(problem.scene().model, 1) {
    const GoalFile file = parse_goal_file("goals g { " + goals + " }", "test.goals");
    problem.set_goals(file.sets.front().goals, "g");
    problem.services().provide(&planner);
  }
  // The story replayed with the robot as the observer's root: its mind where the story ends.
  Mind story_end() const {
    Observer observer(problem.scene().model, problem.scene().initial);
    observer.replay(load_event_script(kDir + "story.events"));
    return observer.root();
  }
  const ActionRegistry& registry;
  Problem problem;
  MotionPlanner planner;
};

// Whether `clause` (goal-language text) holds on `mind`, the robot's root.
bool holds_on(const Cooperative& c, const std::string& clause, const Mind& mind) {
  const GoalFile file = parse_goal_file("goals q { " + clause + " }", "q.goals");
  const SceneModel& scene = c.problem.model();
  return holds(*compile_clause(*file.sets.front().goals.front().clause, scene, c.problem.agent()),
               scene, mind);
}

int believed(const Cooperative& c, const Mind& mind, const std::string& object) {
  const SceneModel& scene = c.problem.model();
  return believed_region(scene, mind,
                         EntityRef{EntityRef::Kind::kObject, scene.find_object(object)});
}

}  // namespace

TEST_CASE("the story leaves the robot's model of the human believing the cup where it last saw it",
          "[search][cooperative]") {
  Cooperative c("human knows cup in shelf");
  const Mind root = c.story_end();
  const SceneModel& scene = c.problem.model();
  REQUIRE(root.owner() == c.problem.agent());
  CHECK(believed(c, root, "cup") == scene.find_region("shelf"));
  const Mind* human = root.model_of(scene.find_agent("human"));
  REQUIRE(human != nullptr);
  CHECK(believed(c, *human, "cup") == scene.find_region("box"));
  CHECK(holds_on(c, "human believes cup in box", root));
  CHECK_FALSE(holds_on(c, "human knows cup in shelf", root));
}

TEST_CASE("a plan from the story's end makes the human know the cup is in the shelf",
          "[search][cooperative]") {
  Cooperative c("human knows cup in shelf");
  const Mind root = c.story_end();
  const std::int64_t story_frames = root.believed().frame;
  c.problem.start_from(root);
  SearchOptions options;
  options.max_depth = 2;
  options.max_sequences = 40;
  options.actions = {"navigate", "turn"};
  const SearchResult result = search(c.problem, options);
  REQUIRE(result.found);
  REQUIRE_FALSE(result.steps.empty());
  CHECK(result.steps.front().start_frame == story_frames + 1);

  // The effect, from the re-simulation: a false belief before, the truth known after.
  Simulator replay = c.problem.simulator();
  const SceneModel& scene = replay.scene();
  CHECK(replay.frame() == story_frames);
  CHECK(holds_on(c, "human believes cup in box", replay.mind()));
  ActionLog log;
  REQUIRE(replay_plan(replay, plan_tree(result, c.registry, "plan"), log, 30 * 600));
  const GoalProgress& truth = replay.goals().goals().front();
  CHECK(truth.text == "finally human knows cup in shelf");
  CHECK(truth.status == GoalStatus::kSatisfied);
  CHECK(truth.frame == replay.frame());
  CHECK(truth.frame > story_frames);
  const Mind* human = replay.mind().model_of(scene.find_agent("human"));
  REQUIRE(human != nullptr);
  CHECK(believed(c, *human, "cup") == scene.find_region("shelf"));
  CHECK(believed(c, replay.mind(), "cup") == scene.find_region("shelf"));  // the cup stayed put
}

TEST_CASE("started from the story, the hypothetical robot sees nothing of its last real frame",
          "[search][cooperative]") {
  Cooperative c("robot sees cup");
  const Mind root = c.story_end();
  REQUIRE(holds_on(c, "robot sees cup", root));  // the observer's robot saw it on that frame
  c.problem.start_from(root);
  const Simulator simulator = c.problem.simulator();
  const int cup = simulator.scene().find_object("cup");
  CHECK_FALSE(holds_on(c, "robot sees cup", simulator.mind()));
  CHECK(simulator.mind().object_meta(cup).how == Knowledge::kMaintained);
  CHECK(simulator.mind().object_meta(cup).last_seen_frame == root.object_meta(cup).last_seen_frame);
  CHECK(believed(c, simulator.mind(), "cup") == simulator.scene().find_region("shelf"));
}

TEST_CASE(
    "walking to the box shows the human the box empty: the false belief is dropped, not "
    "corrected",
    "[search][cooperative]") {
  Cooperative c("human knows cup in shelf");
  c.problem.start_from(c.story_end());
  Simulator simulator = c.problem.simulator();
  ActionParams params;
  params.set("region", "box");
  simulator.start_action(c.registry, "navigate", params);
  REQUIRE(simulator.run_until_idle() == RunStatus::kSucceeded);
  const Mind* human = simulator.mind().model_of(simulator.scene().find_agent("human"));
  REQUIRE(human != nullptr);
  CHECK(believed(c, *human, "cup") == -1);
  CHECK_FALSE(holds_on(c, "human knows cup in shelf", simulator.mind()));
}

TEST_CASE(
    "without the story the plan starts from the scene's initial state, where nothing is "
    "false",
    "[search][cooperative]") {
  Cooperative c("human knows cup in table_top");
  CHECK_FALSE(c.problem.start().has_value());
  Simulator simulator = c.problem.simulator();
  CHECK(simulator.frame() == 0);
  CHECK(believed(c, simulator.mind(), "cup") == simulator.scene().find_region("table_top"));
}

TEST_CASE("a problem starts only from its acting robot's mind", "[search][cooperative]") {
  Cooperative c("human knows cup in shelf");
  const SceneModel& scene = c.problem.model();
  const Mind human(scene, scene.find_agent("human"), c.problem.scene().initial, 1);
  CHECK_THROWS_AS(c.problem.start_from(human), std::invalid_argument);
  CHECK_FALSE(c.problem.start().has_value());
}

TEST_CASE("a goal on what the robot itself will see is met by looking, and its eyes are real",
          "[search][cooperative]") {
  // At the start the cup lies on the table beside the robot, out of its view.
  Cooperative c("robot sees cup");
  const SceneModel& scene = c.problem.model();
  const int robot = c.problem.agent();
  const int cup = scene.find_object("cup");
  {
    const Simulator at_start = c.problem.simulator();
    const WorldState& start = at_start.mind().believed();
    const SightIndex index(world_shapes(scene, start));
    REQUIRE_FALSE(perceive(scene, start, index, robot).sees_object(cup));
  }
  SearchOptions options;
  options.max_depth = 2;
  options.max_sequences = 60;
  options.actions = {"look_at", "turn", "navigate"};
  const SearchResult result = search(c.problem, options);
  REQUIRE(result.found);

  Simulator replay = c.problem.simulator();
  ActionLog log;
  REQUIRE(replay_plan(replay, plan_tree(result, c.registry, "plan"), log, 30 * 600));
  const GoalProgress& goal = replay.goals().goals().front();
  CHECK(goal.status == GoalStatus::kSatisfied);
  // The robot's imagined percepts are what its eyes see of that world, computed afresh.
  const WorldState& end = replay.mind().believed();
  const SightIndex index(world_shapes(scene, end));
  CHECK(perceive(scene, end, index, robot).sees_object(cup));
  CHECK(replay.mind().percepts().sees_object(cup));
}

TEST_CASE("the robot imagines its own sight only when a goal or condition asks it",
          "[search][cooperative]") {
  CHECK(Cooperative("robot sees cup").problem.simulator().mind().imagines_own_sight());
  CHECK(Cooperative("not robot sees cup").problem.simulator().mind().imagines_own_sight());
  CHECK(
      Cooperative("robot believes robot sees cup").problem.simulator().mind().imagines_own_sight());
  CHECK_FALSE(Cooperative("human sees cup").problem.simulator().mind().imagines_own_sight());
  CHECK_FALSE(
      Cooperative("human knows robot sees cup").problem.simulator().mind().imagines_own_sight());
}

}  // namespace selfsim
