// Two people on opposite sides of the table (tests/data/scenes/game_two_humans.json): every
// concealing heading `turn` offers after the grab, with every arm posture, and every standing
// pose `navigate` offers at the goal, simulated again from the start: who sees the cylinder
// carried, on which frame, and how high it was carried. It is hidden from both only carried low
// on the table's side of the body (below the table's top: the table hides it from alice, the
// body from bob) to a standing pose where the arm fits beside the table and the body stays
// between bob and the hand as it puts the cylinder down (docs/planning.md, "Two humans").
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "actions/builtins.hpp"
#include "actions/navigate.hpp"
#include "dsl/parser.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "planners/concealment.hpp"
#include "planners/motion.hpp"
#include "planners/plan_report.hpp"
#include "planners/search.hpp"
#include "tests/support/builtin_registry.hpp"

namespace selfsim {
namespace {

const char* const kGoals =
    "cylinder in robot_goal; alice sees robot carries cylinder; bob sees robot carries cylinder";

struct TwoHumans {
  TwoHumans()
      : registry(testing::builtin_registry()),
        problem(Problem::load(
            std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/game_two_humans.json", registry)),
        planner(problem.scene().model, 1) {
    const GoalFile file = parse_goal_file("goals g { " + std::string(kGoals) + " }", "t.goals");
    problem.set_goals(file.sets.front().goals, "g");
    problem.services().provide(&planner);
    const SceneModel& scene = problem.model();
    // As the search makes it for `always every human not-sees ...` with `cylinder in robot_goal`.
    concealment.secrets = {{scene.find_object("cylinder"),
                            {scene.find_agent("alice"), scene.find_agent("bob")},
                            {scene.find_region("robot_goal")}}};
    problem.services().provide(&concealment);
  }
  // `steps` simulated from the start; the simulator as it ended. `walk_top`: the highest the
  // cylinder's centre was while the robot carried it during the walk (`navigate`).
  Simulator run(const std::vector<PlanStep>& steps, double* walk_top = nullptr) const {
    Simulator sim = problem.simulator();
    const int robot = sim.agent(), cylinder = sim.scene().find_object("cylinder");
    std::vector<std::pair<std::int64_t, double>> carried;  // (frame, height) while held
    sim.add_frame_hook([&carried, robot, cylinder](const Simulator& s) {
      const ObjectState& held = s.world().objects[cylinder];
      if (held.holder == robot) carried.emplace_back(s.frame(), held.pose.translation().z());
      return true;
    });
    ActionLog log;
    replay_plan(sim, sequence_tree(steps, registry, "t"), log, 30 * 120);
    if (walk_top != nullptr) {
      *walk_top = -1;
      for (const ActionRecord& record : log.records()) {
        if (record.action != "navigate") continue;
        for (const auto& [frame, z] : carried) {
          if (frame > record.start_frame && frame <= record.end_frame)
            *walk_top = std::max(*walk_top, z);
        }
      }
    }
    return sim;
  }
  // What `action` offers in the state `steps` end in.
  std::vector<ActionParams> offers(const std::vector<PlanStep>& steps,
                                   const std::string& action) const {
    const Simulator sim = run(steps);
    return all_valid_parameters(*registry.create(action), sim.action_query());
  }
  const ActionRegistry& registry;
  Problem problem;
  MotionPlanner planner;
  Concealment concealment;
};

PlanStep step(const std::string& action, ActionParams params) {
  params.set("seed", "1");
  return PlanStep{action, std::move(params), 0, 0};
}

// "alice 102" / "bob 55" / "alice 102, bob 55" / "nobody": who saw it carried, first on which
// frame.
std::string seen_by(const Simulator& sim) {
  std::ostringstream out;
  const char* names[] = {"alice", "bob"};
  for (int k = 0; k < 2; ++k) {
    const GoalProgress& goal = sim.goals().goals()[1 + k];
    if (goal.status != GoalStatus::kSatisfied) continue;
    out << (out.tellp() > 0 ? ", " : "") << names[k] << " " << goal.frame;
  }
  return out.tellp() > 0 ? out.str() : "nobody";
}

}  // namespace

TEST_CASE(
    "scenario: watched from both sides the cylinder is hidden from both only carried low beside "
    "the table to where the body hides the place",
    "[scenario]") {
  TwoHumans two;
  const std::vector<PlanStep> grab = {step("grab", {{"object", "cylinder"}, {"hand", "right"}})};
  std::vector<ActionParams> turns;
  for (const ActionParams& p : two.offers(grab, "turn")) {
    if (p.has("heading")) turns.push_back(p);
  }
  REQUIRE(turns.size() == 3);  // beyond the body from alice, from bob, and between them
  turns.push_back({});         // and no turn at all
  const SceneModel& scene = two.problem.model();
  const int goal = scene.find_region("robot_goal");
  const Vec3 centre = scene.regions[goal].pose.translation();
  const double table_top = 0.75;  // tests/data/scenes/game_two_humans.json: the table's height
  std::ostringstream table;
  int tried = 0, hidden_from_both = 0, placed_low = 0;
  for (const ActionParams& turn : turns) {
    for (const char* posture : {"", "home", "front", "side", "behind"}) {
      std::vector<PlanStep> prefix = grab;
      if (!turn.values().empty()) prefix.push_back(step("turn", turn));
      if (*posture != '\0') {
        prefix.push_back(step("posture", {{"hand", "right"}, {"posture", posture}}));
      }
      // Where navigate would stand at the goal: the region, and its standing poses turned to
      // each concealing heading, or between bob and the goal (those within a metre of the
      // goal's centre).
      std::vector<ActionParams> walks = {{{"region", "robot_goal"}}};
      for (const ActionParams& p : two.offers(prefix, "navigate")) {
        if (!p.has("pose")) continue;
        const Pose2 at = p.pose("pose").value();
        if (std::hypot(at.x - centre.x(), at.y - centre.y()) < 1.0 + 1e-6) walks.push_back(p);
      }
      for (const ActionParams& walk : walks) {
        std::vector<PlanStep> steps = prefix;
        steps.push_back(step("navigate", walk));
        steps.push_back(step("place", {{"object", "cylinder"}, {"region", "robot_goal"}}));
        double walk_top = -1;
        const Simulator sim = two.run(steps, &walk_top);
        ++tried;
        const std::string who = seen_by(sim);
        const bool placed = sim.goals().goals()[0].holds_now;
        placed_low += placed && walk_top > 0 && walk_top < table_top;
        if (who == "nobody" && placed) {
          ++hidden_from_both;
          // Carried below the table's top the whole walk, in the low posture...
          CHECK(std::string(posture) == "home");
          CHECK(walk_top > 0);
          CHECK(walk_top < table_top);
          // ...to a pose off the nearest ring, where the arm held low fits beside the table.
          const Pose2 at = sim.world().agents[sim.agent()].base;
          CHECK(std::hypot(at.x - centre.x(), at.y - centre.y()) > 0.5 + 1e-3);
        }
        table << (turn.values().empty() ? "no turn" : "turn " + turn.text("heading").value())
              << " | " << (*posture ? posture : "as grabbed") << " | "
              << (walk.has("region") ? "robot_goal" : walk.text("pose").value()) << " | "
              << (placed ? "placed" : "not placed") << " | carried up to " << walk_top
              << " m | seen by " << who << "\n";
      }
    }
  }
  INFO(table.str());
  CHECK(tried >= 100);
  CHECK(hidden_from_both >= 1);
  CHECK(placed_low > hidden_from_both);  // low is not enough: where it stands decides the rest
  WARN(table.str());
}

}  // namespace selfsim
