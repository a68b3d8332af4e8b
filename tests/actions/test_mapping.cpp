// Mapping back: a found plan's objects mapped to the real robot's beliefs by identity, then by
// kind, colour and place; including an object whose believed pose the simulation changed.
#include <catch2/catch.hpp>
#include <string>

#include "actions/builtins.hpp"
#include "dsl/parser.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "planners/mapping.hpp"
#include "planners/motion.hpp"
#include "planners/plan_report.hpp"
#include "planners/search.hpp"
#include "tests/support/builtin_registry.hpp"

namespace selfsim {
namespace {

struct Planned {
  Planned()
      : registry(testing::builtin_registry()),
        problem(Problem::load(
            std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json", registry)),
        planner(problem.scene().model, 1) {
    const GoalFile file = parse_goal_file("goals g { cylinder in robot_goal }", "test.goals");
    problem.set_goals(file.sets.front().goals, "g");
    problem.services().provide(&planner);
    SearchOptions options;
    options.actions = {"grab", "navigate", "place"};
    result = search(problem, options);
    Simulator replay = problem.simulator();
    ActionLog log;
    replay.add_listener(&starts);
    replay_plan(replay, plan_tree(result, registry, "p"), log, 30 * 600);
  }
  const SceneModel& scene() const { return problem.model(); }
  int object(const std::string& id) const { return scene().find_object(id); }
  const ActionRegistry& registry;
  Problem problem;
  MotionPlanner planner;
  SearchResult result;
  ActionStartWorlds starts;
};

const MappedObject& object_of(const Mapping& mapping, const std::string& action) {
  for (const MappedStep& step : mapping.steps) {
    if (step.step.action == action && !step.objects.empty()) return step.objects.front();
  }
  FAIL("no step " << action << " with an object");
  return mapping.steps.front().objects.front();
}

}  // namespace

TEST_CASE("mapping back: beliefs as the plan had them map every object to itself", "[mapping]") {
  Planned p;
  REQUIRE(p.result.found);
  REQUIRE(p.starts.worlds().size() == p.result.steps.size());
  // The real robot believes what the plan's first step started from.
  const Mapping mapping = map_to_beliefs(p.result.steps, p.starts.worlds(), p.scene(), p.registry,
                                         p.starts.worlds().front());
  CHECK(mapping.complete);
  const MappedObject& grab = object_of(mapping, "grab");
  CHECK(grab.rule == "same id");
  CHECK(grab.mapped == "cylinder");
  CHECK(grab.distance_m < 1e-9);
}

TEST_CASE("mapping back: an object the simulation moved keeps its id, and says it moved",
          "[mapping]") {
  Planned p;
  REQUIRE(p.result.found);
  // Before acting, the real robot still believes the cylinder in its repository; the plan's
  // `place` was imagined with the cylinder carried to the goal.
  const WorldState& real = p.problem.scene().initial;
  const Mapping mapping =
      map_to_beliefs(p.result.steps, p.starts.worlds(), p.scene(), p.registry, real);
  const MappedObject& place = object_of(mapping, "place");
  CHECK(place.mapped == "cylinder");
  CHECK(place.rule == "same id, moved");
  CHECK(place.distance_m > 1.0);  // carried across the table in the simulation
  CHECK(mapping.complete);
}

TEST_CASE("mapping back: an object believed elsewhere maps to a like one where the plan had it",
          "[mapping]") {
  Planned p;
  REQUIRE(p.result.found);
  WorldState real = p.starts.worlds().front();
  const int cylinder = p.object("cylinder");
  const int other = p.object("human_cylinder");  // same kind and colour
  REQUIRE(p.scene().objects[other].kind == p.scene().objects[cylinder].kind);
  // The real robot believes its cylinder moved away, and a like one where the plan grabbed it.
  const Pose where = real.objects[cylinder].pose;
  real.objects[cylinder].pose.translation() += Vec3(1.5, 0, 0);
  real.objects[other].pose = where;
  real.objects[other].pose.translation() += Vec3(0.05, 0, 0);
  const Mapping mapping =
      map_to_beliefs(p.result.steps, p.starts.worlds(), p.scene(), p.registry, real);
  const MappedObject& grab = object_of(mapping, "grab");
  CHECK(grab.rule == "similar");
  CHECK(grab.mapped == "human_cylinder");
  CHECK(grab.distance_m == Approx(0.05).margin(1e-9));
  CHECK(mapping.steps.front().step.params.values().at("object") == "human_cylinder");

  // Nothing like it anywhere: the mapping is not complete and says so.
  real.objects[cylinder].present = false;
  real.objects[other].present = false;
  const Mapping none =
      map_to_beliefs(p.result.steps, p.starts.worlds(), p.scene(), p.registry, real);
  CHECK_FALSE(none.complete);
  CHECK(object_of(none, "grab").rule == "none");
}

}  // namespace selfsim
