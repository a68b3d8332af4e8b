// Two people on opposite sides of the table (tests/data/scenes/game_two_humans.json): every
// concealing heading `turn` offers after the grab, with every arm posture, and every standing
// pose `navigate` offers at the goal, simulated again from the start: who sees the cylinder
// carried, on which frame. The search finds no plan that hides it from both; this is the table
// that says why (docs/planning.md, "Two humans").
#include <catch2/catch.hpp>
#include <sstream>
#include <string>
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

namespace selfsim {
namespace {

const char* const kGoals =
    "cylinder in robot_goal; alice sees robot carries cylinder; bob sees robot carries cylinder";

struct TwoHumans {
  TwoHumans()
      : registry(make_registry()),
        problem(Problem::load(
            std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/game_two_humans.json", registry)),
        planner(problem.scene().model, 1) {
    const GoalFile file = parse_goal_file("goals g { " + std::string(kGoals) + " }", "t.goals");
    problem.set_goals(file.sets.front().goals, "g");
    problem.services().provide(&planner);
    const SceneModel& scene = problem.model();
    concealment.secrets = {
        {scene.find_object("cylinder"), {scene.find_agent("alice"), scene.find_agent("bob")}}};
    problem.services().provide(&concealment);
  }
  static ActionRegistry make_registry() {
    ActionRegistry r;
    register_builtin_actions(r);
    return r;
  }
  // `steps` simulated from the start; the simulator as it ended.
  Simulator run(const std::vector<PlanStep>& steps, bool* met = nullptr) const {
    Simulator sim = problem.simulator();
    ActionLog log;
    const bool ok = replay_plan(sim, sequence_tree(steps, registry, "t"), log, 30 * 120);
    if (met != nullptr) *met = ok;
    return sim;
  }
  // What `action` offers in the state `steps` end in.
  std::vector<ActionParams> offers(const std::vector<PlanStep>& steps,
                                   const std::string& action) const {
    const Simulator sim = run(steps);
    return all_valid_parameters(*registry.create(action), sim.action_query());
  }
  ActionRegistry registry;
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
    "scenario: watched from both sides the cylinder is seen by one of the two for every "
    "concealing heading and posture tried",
    "[scenario]") {
  TwoHumans two;
  const std::vector<PlanStep> grab = {step("grab", {{"object", "cylinder"}, {"hand", "right"}})};
  std::vector<ActionParams> turns;
  for (const ActionParams& p : two.offers(grab, "turn")) {
    if (p.has("heading")) turns.push_back(p);
  }
  REQUIRE(turns.size() == 3);  // beyond the body from alice, from bob, and between them
  turns.push_back({});         // and no turn at all
  const int goal = two.problem.model().find_region("robot_goal");
  std::ostringstream table;
  int tried = 0, hidden_from_both = 0;
  for (const ActionParams& turn : turns) {
    for (const char* posture : {"", "home", "front", "side", "behind"}) {
      std::vector<PlanStep> prefix = grab;
      if (!turn.values().empty()) prefix.push_back(step("turn", turn));
      if (*posture != '\0') {
        prefix.push_back(step("posture", {{"hand", "right"}, {"posture", posture}}));
      }
      // Where navigate would stand at the goal: the region, and its standing poses turned to
      // each concealing heading (those within a metre of the goal's centre).
      std::vector<ActionParams> walks = {{{"region", "robot_goal"}}};
      for (const ActionParams& p : two.offers(prefix, "navigate")) {
        if (!p.has("pose")) continue;
        const Pose2 at = p.pose("pose").value();
        const Vec3 centre = two.problem.model().regions[goal].pose.translation();
        if (std::hypot(at.x - centre.x(), at.y - centre.y()) < 1.0) walks.push_back(p);
      }
      for (const ActionParams& walk : walks) {
        std::vector<PlanStep> steps = prefix;
        steps.push_back(step("navigate", walk));
        steps.push_back(step("place", {{"object", "cylinder"}, {"region", "robot_goal"}}));
        bool met = false;
        const Simulator sim = two.run(steps, &met);
        ++tried;
        const std::string who = seen_by(sim);
        const bool placed = sim.goals().goals()[0].holds_now;
        hidden_from_both += who == "nobody" && placed;
        table << (turn.values().empty() ? "no turn" : "turn " + turn.text("heading").value())
              << " | " << (*posture ? posture : "as grabbed") << " | "
              << (walk.has("region") ? "robot_goal" : walk.text("pose").value()) << " | "
              << (placed ? "placed" : "not placed") << " | seen by " << who << "\n";
      }
    }
  }
  INFO(table.str());
  CHECK(tried >= 20);
  CHECK(hidden_from_both == 0);
  WARN(table.str());
}

}  // namespace selfsim
