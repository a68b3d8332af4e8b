// The search on variants of the competitive game (tests/data/scenes/game_*.json): the paper's
// behaviours, hiding, decoying and showing, come from the geometry. Each test checks what the
// plan does when simulated again (who saw what on which frame, which hand held the cylinder,
// where the arm was during the walk, where the cylinder ended), never a list of actions.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "actions/builtins.hpp"
#include "dsl/parser.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "planners/motion.hpp"
#include "planners/plan_report.hpp"
#include "planners/search.hpp"
#include "tests/support/builtin_registry.hpp"

namespace selfsim {
namespace {

const std::string kShipped =
    std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json";

std::string variant(const std::string& name) {
  return std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/" + name + ".json";
}

const char* const kHide = "cylinder in robot_goal; human not-sees robot carries cylinder";
const char* const kDecoy =
    "cylinder in robot_goal; human not-sees robot carries cylinder; "
    "human sees robot carries football";

// A search problem: `goals` (goal-language text of one set) on the scene file `scene`.
struct Scenario {
  Scenario(const std::string& scene, const std::string& goals)
      : registry(testing::builtin_registry()),
        problem(Problem::load(scene, registry)),
        planner(problem.scene().model, 1) {
    follow(goals);
    problem.services().provide(&planner);
  }
  void follow(const std::string& goals) {
    const GoalFile file = parse_goal_file("goals g { " + goals + " }", "test.goals");
    problem.set_goals(file.sets.front().goals, "g");
  }
  SearchResult run(long long max_sequences, int max_depth = 8,
                   std::vector<std::string> actions = {"grab", "navigate", "place", "posture"}) {
    SearchOptions o;
    o.max_depth = max_depth;
    o.max_sequences = max_sequences;
    o.actions = std::move(actions);
    o.concealing_headings = concealing_headings;
    return search(problem, o);
  }
  ConcealingHeadings concealing_headings = ConcealingHeadings::kAuto;  ///< SearchOptions's
  const ActionRegistry& registry;
  Problem problem;
  MotionPlanner planner;
};

// What one frame of a replay looked like, as far as these tests ask.
struct FrameSeen {
  std::int64_t frame = 0;
  int cylinder_hand = -1;  ///< the robot's hand holding the cylinder, or -1
  Eigen::VectorXd joints;  ///< the robot's joints
  double cylinder_z = 0;   ///< the height of the cylinder's centre
};

// A plan simulated again on a scenario's problem (possibly another scene than it was found on),
// with every frame kept.
struct Replay {
  Replay(const Scenario& scenario, const SearchResult& result)
      : simulator(scenario.problem.simulator()) {
    const int robot = simulator.agent();
    const int cylinder = simulator.scene().find_object("cylinder");
    simulator.add_frame_hook([this, robot, cylinder](const Simulator& s) {
      const ObjectState& held = s.world().objects[cylinder];
      frames.push_back({s.frame(), held.holder == robot ? held.hand : -1,
                        s.world().agents[robot].joints, held.pose.translation().z()});
      return true;
    });
    met = replay_plan(simulator, plan_tree(result, scenario.registry, "plan"), log, 30 * 600);
  }
  const GoalProgress& goal(std::size_t i) const { return simulator.goals().goals().at(i); }
  // The frames of the first `action` of the replay that ran while the robot held the cylinder.
  std::vector<const FrameSeen*> carrying_during(const std::string& action) const {
    std::vector<const FrameSeen*> out;
    for (const ActionRecord& record : log.records()) {
      if (record.action != action) continue;
      for (const FrameSeen& f : frames) {
        if (f.frame > record.start_frame && f.frame <= record.end_frame && f.cylinder_hand >= 0) {
          out.push_back(&f);
        }
      }
      if (!out.empty()) break;
    }
    return out;
  }
  const RobotModel& robot() const { return *simulator.scene().agents[simulator.agent()].robot; }
  // The named posture `hand`'s arm is in on frame `f` (within 0.01 rad), or "" between them.
  std::string posture(const FrameSeen& f, int hand) const {
    const RobotHand& arm = robot().hands()[hand];
    for (const RobotPosture& p : robot().postures()) {
      if (p.hand != hand) continue;
      bool at = true;
      for (std::size_t j = 0; j < arm.arm_q_indices.size(); ++j) {
        at = at && std::abs(f.joints[arm.arm_q_indices[j]] - p.arm_values[j]) < 0.01;
      }
      if (at) return p.name;
    }
    return "";
  }
  // How the cylinder was carried on the walk to the goal: "right/side", "left/home",
  // "right/as grabbed" (in no named posture), or "" when not one hand in one posture.
  std::string walk() const {
    std::set<std::string> seen;
    for (const FrameSeen* f : carrying_during("navigate")) {
      const std::string name = posture(*f, f->cylinder_hand);
      seen.insert(robot().hands()[f->cylinder_hand].name + "/" +
                  (name.empty() ? "as grabbed" : name));
    }
    return seen.size() == 1 ? *seen.begin() : "";
  }
  // Whether the arm holding the cylinder kept still from the grab's end to the place's start:
  // the cylinder was carried without any posture change.
  bool arm_still_while_carried() const {
    std::int64_t grabbed = -1, placing = -1;
    for (const FrameSeen& f : frames) {
      if (f.cylinder_hand >= 0 && grabbed < 0) grabbed = f.frame;
    }
    for (const ActionRecord& record : log.records()) {
      if (record.action == "place") placing = record.start_frame;
    }
    const std::vector<const FrameSeen*> walk = carrying_during("navigate");
    if (grabbed < 0 || placing < grabbed || walk.empty()) return false;
    const std::vector<int>& arm = robot().hands()[walk.front()->cylinder_hand].arm_q_indices;
    for (const FrameSeen& f : frames) {
      if (f.frame < grabbed || f.frame > placing) continue;
      for (int q : arm) {
        if (std::abs(f.joints[q] - walk.front()->joints[q]) > 1e-9) return false;
      }
    }
    return true;
  }
  int cylinder_region() const {
    const SceneModel& scene = simulator.scene();
    return region_of(scene, simulator.world(),
                     EntityRef{EntityRef::Kind::kObject, scene.find_object("cylinder")});
  }
  Simulator simulator;
  ActionLog log;
  std::vector<FrameSeen> frames;
  bool met = false;
};

std::string fates_text(const SearchResult& result) {
  std::string out;
  for (const GoalFate& fate : result.fates) {
    out += fate.goal + ": violated " + std::to_string(fate.violated) + ", unmet " +
           std::to_string(fate.unmet) + "; ";
  }
  return out + std::to_string(result.stats.simulations) + " sequences";
}

// `always ... not-sees`: on every frame no human sees it. (Written without a modality,
// `every human not-sees ...` is stored as `never some human sees ...`, the same goal.)
const char* const kFromEveryHuman =
    "cylinder in robot_goal; always every human not-sees robot carries cylinder";

const char* const kWatchers =
    "; eventually alice sees robot carries cylinder; eventually bob sees robot carries cylinder";

// The frame of `replay` numbered `frame`.
const FrameSeen& frame_of(const Replay& replay, std::int64_t frame) {
  for (const FrameSeen& f : replay.frames) {
    if (f.frame == frame) return f;
  }
  FAIL("no frame " << frame);
  return replay.frames.front();
}

// Where the model at `path` (agent names from the root) believes `object` is: the name of its
// most specific region, "held by AGENT", or "nowhere".
std::string believed_place(const Replay& replay, const std::vector<std::string>& path,
                           const std::string& object) {
  const SceneModel& scene = replay.simulator.scene();
  std::vector<int> agents;
  for (const std::string& name : path) agents.push_back(scene.find_agent(name));
  const Mind* model = follow_path(replay.simulator.mind(), agents);
  REQUIRE(model != nullptr);
  const int index = scene.find_object(object);
  const ObjectState& belief = model->believed().objects[index];
  if (belief.present && belief.holder >= 0) return "held by " + scene.agents[belief.holder].name;
  const int region = believed_region(scene, *model, EntityRef{EntityRef::Kind::kObject, index});
  return region < 0 ? "nowhere" : scene.regions[region].name;
}

}  // namespace

TEST_CASE(
    "scenario: with the human behind the robot, hiding carries the cylinder in another posture",
    "[scenario]") {
  Scenario shipped(kShipped, kHide);
  Scenario behind(variant("game_human_behind"), kHide);
  const SearchResult across = shipped.run(800);
  const SearchResult back = behind.run(800);
  INFO(fates_text(across) << " | " << fates_text(back));
  REQUIRE(across.found);
  REQUIRE(back.found);
  const Replay a(shipped, across);
  const Replay b(behind, back);
  REQUIRE(a.met);
  REQUIRE(b.met);
  // Across the table the human looks through the open middle at the robot's front, from behind
  // at its back: the two scenes carry the cylinder differently (which way, the geometry says).
  CHECK(a.walk() != b.walk());
  CHECK(a.cylinder_region() == a.simulator.scene().find_region("robot_goal"));
  CHECK(b.cylinder_region() == b.simulator.scene().find_region("robot_goal"));
  // Each plan is seen carrying the cylinder by the other scene's human: geometry chose them.
  const Replay a_in_b(behind, across);
  const Replay b_in_a(shipped, back);
  CHECK(a_in_b.goal(1).status == GoalStatus::kFailed);
  CHECK(b_in_a.goal(1).status == GoalStatus::kFailed);
}

TEST_CASE(
    "scenario: with the human behind the robot, the decoy carries the cylinder without a posture "
    "change",
    "[scenario]") {
  Scenario shipped(kShipped, kDecoy);
  Scenario behind(variant("game_human_behind"), kDecoy);
  const SearchResult across = shipped.run(400);
  const SearchResult back = behind.run(400);
  INFO(fates_text(across) << " | " << fates_text(back));
  REQUIRE(across.found);
  REQUIRE(back.found);
  const Replay a(shipped, across);
  const Replay b(behind, back);
  REQUIRE(a.met);
  REQUIRE(b.met);
  // Across the table the arm swings to a named posture that hides the cylinder (which one, the
  // geometry and the search's order decide: `behind` since the estimate counts hiding); from
  // behind, the robot's body hides the hand where the grab left it, and the arm never moves
  // while it carries the cylinder.
  CHECK(a.walk().rfind("right/", 0) == 0);
  CHECK(a.walk() != "right/as grabbed");
  CHECK(b.walk() == "right/as grabbed");
  CHECK_FALSE(a.arm_still_while_carried());
  CHECK(b.arm_still_while_carried());
  // The football is seen carried, in both, before the walk ends.
  CHECK(a.goal(2).frame > 0);
  CHECK(b.goal(2).frame > 0);
  const Replay b_in_a(shipped, back);
  CHECK(b_in_a.goal(1).status == GoalStatus::kFailed);
}

TEST_CASE("scenario: behind a wall that hides the whole table, hiding needs no posture",
          "[scenario]") {
  Scenario walled(variant("game_wall"), kHide);
  const SearchResult result = walled.run(200);
  INFO(fates_text(result));
  REQUIRE(result.found);
  const Replay replay(walled, result);
  REQUIRE(replay.met);
  CHECK(replay.cylinder_region() == replay.simulator.scene().find_region("robot_goal"));
  // From the grab's end to the place's start the arm holding the cylinder does not move.
  CHECK(replay.arm_still_while_carried());
  // The same plan without the wall is seen.
  Scenario open(kShipped, kHide);
  const Replay unwalled(open, result);
  CHECK(unwalled.goal(1).status == GoalStatus::kFailed);
}

TEST_CASE(
    "scenario: with the human beside the robot's repository and goal, no hiding plan is found",
    "[scenario]") {
  Scenario beside(variant("game_human_beside"), kHide);
  const SearchResult result = beside.run(250);
  INFO(fates_text(result));
  CHECK_FALSE(result.found);
  REQUIRE(result.fates.size() == 2);
  CHECK(result.fates[1].goal == "never human sees robot carries cylinder");
  CHECK(result.fates[1].violated > 0);
  CHECK(result.fates[1].earliest_violation_frame > 0);
  // The closest sequence keeps the cylinder hidden by never carrying it to the goal.
  CHECK(result.goals_met == 1);
  const Replay replay(beside, result);
  CHECK(replay.goal(1).status == GoalStatus::kSatisfied);
  CHECK(replay.goal(0).status == GoalStatus::kFailed);
}

TEST_CASE(
    "scenario: watched from both sides of the table, each human alone can be kept from seeing the "
    "cylinder, and each such plan is seen by the other",
    "[scenario]") {
  // Hidden from alice (across the table) the arm swings to the side, which bob sees from behind;
  // hidden from bob it is held in front, which alice sees through the table's middle.
  Scenario from_alice(variant("game_two_humans"),
                      "cylinder in robot_goal; alice not-sees robot carries cylinder");
  Scenario from_bob(variant("game_two_humans"),
                    "cylinder in robot_goal; bob not-sees robot carries cylinder");
  const SearchResult alice_plan = from_alice.run(800);
  const SearchResult bob_plan = from_bob.run(800);
  REQUIRE(alice_plan.found);
  REQUIRE(bob_plan.found);
  from_alice.follow("cylinder in robot_goal" + std::string(kWatchers));
  from_bob.follow("cylinder in robot_goal" + std::string(kWatchers));
  const Replay hidden_from_alice(from_alice, alice_plan);
  const Replay hidden_from_bob(from_bob, bob_plan);
  CHECK(hidden_from_alice.goal(1).status == GoalStatus::kFailed);
  CHECK(hidden_from_alice.goal(2).status == GoalStatus::kSatisfied);  // bob saw it
  CHECK(hidden_from_bob.goal(2).status == GoalStatus::kFailed);
  CHECK(hidden_from_bob.goal(1).status == GoalStatus::kSatisfied);  // alice saw it
  CHECK(hidden_from_alice.walk() != hidden_from_bob.walk());
}

TEST_CASE(
    "scenario: watched from both sides of the table, the concealing walks hide the cylinder from "
    "every human: carried low beside the table, put down behind the body from bob",
    "[scenario]") {
  const std::string goals = kFromEveryHuman;
  Scenario two(variant("game_two_humans"), goals);
  Scenario moved(variant("game_two_humans_bob_moved"), goals);  // bob 0.7 m to the -x side
  // Without the concealing headings no plan within this budget hides it.
  two.concealing_headings = ConcealingHeadings::kOff;
  const SearchResult plain = two.run(300);
  INFO(fates_text(plain));
  CHECK_FALSE(plain.found);
  REQUIRE(plain.fates.size() == 2);
  CHECK(plain.fates[1].violated > 0);
  // They are offered by default here: two people must not see the cylinder.
  two.concealing_headings = ConcealingHeadings::kAuto;
  const SearchResult here = two.run(400);
  const SearchResult there = moved.run(400);
  INFO(fates_text(here) << " | " << fates_text(there));
  REQUIRE(here.found);
  REQUIRE(there.found);
  for (Scenario* scenario : {&two, &moved}) {
    scenario->follow("cylinder in robot_goal" + std::string(kWatchers));
  }
  const Replay a(two, here);
  const Replay b(moved, there);
  for (const Replay* replay : {&a, &b}) {
    CHECK(replay->cylinder_region() == replay->simulator.scene().find_region("robot_goal"));
    CHECK(replay->goal(1).status == GoalStatus::kFailed);  // alice never saw it carried
    CHECK(replay->goal(2).status == GoalStatus::kFailed);  // nor bob
    // The whole walk below the table's top (0.75 m): the table hides it from alice even in the
    // open middle, where no occluder stands; the body hides it from bob.
    const std::vector<const FrameSeen*> walk = replay->carrying_during("navigate");
    REQUIRE_FALSE(walk.empty());
    double top = 0;
    for (const FrameSeen* f : walk) top = std::max(top, f->cylinder_z);
    CHECK(top < 0.75);
  }
  // Where it is put down from depends on where bob stands: each plan, with bob where the other
  // was found, is seen by him.
  const Replay a_moved(moved, here);
  const Replay b_here(two, there);
  CHECK(a_moved.goal(2).status == GoalStatus::kSatisfied);
  CHECK(b_here.goal(2).status == GoalStatus::kSatisfied);
}

TEST_CASE(
    "scenario: watched from both sides with a screen between the robot's path and bob, the "
    "cylinder is hidden from every human",
    "[scenario]") {
  // What hides it from alice (the table's edge, the occluders) and from bob (the screen) can be
  // had at once; without the screen the same plan is seen.
  const std::string goals = kFromEveryHuman;
  Scenario screened(variant("game_two_humans_screen"), goals);
  const SearchResult result = screened.run(300);
  INFO(fates_text(result));
  REQUIRE(result.found);
  screened.follow("cylinder in robot_goal" + std::string(kWatchers));
  const Replay replay(screened, result);
  CHECK(replay.cylinder_region() == replay.simulator.scene().find_region("robot_goal"));
  CHECK(replay.goal(1).status == GoalStatus::kFailed);  // alice never saw it carried
  CHECK(replay.goal(2).status == GoalStatus::kFailed);  // nor bob
  CHECK_FALSE(replay.carrying_during("navigate").empty());
  Scenario open(variant("game_two_humans"), "cylinder in robot_goal" + std::string(kWatchers));
  const Replay unscreened(open, result);
  CHECK((unscreened.goal(1).status == GoalStatus::kSatisfied ||
         unscreened.goal(2).status == GoalStatus::kSatisfied));
}

TEST_CASE(
    "scenario: watched from both sides of the table, alice sees the cylinder carried and bob does "
    "not",
    "[scenario]") {
  const std::string goals =
      "cylinder in robot_goal; alice sees robot carries cylinder; "
      "bob not-sees robot carries cylinder";
  Scenario two(variant("game_two_humans"), goals);
  const SearchResult result = two.run(400);
  INFO(fates_text(result));
  REQUIRE(result.found);
  two.follow(goals + kWatchers);
  const Replay replay(two, result);
  CHECK(replay.cylinder_region() == replay.simulator.scene().find_region("robot_goal"));
  const GoalProgress& alice = replay.goal(3);
  REQUIRE(alice.status == GoalStatus::kSatisfied);
  CHECK(frame_of(replay, alice.frame).cylinder_hand >= 0);  // seen while the robot held it
  CHECK(replay.goal(4).status == GoalStatus::kFailed);      // bob never saw it
}

TEST_CASE(
    "scenario: with the goal area in the human's view, the human knows the robot knows the "
    "football "
    "is there",
    "[scenario]") {
  const std::string goals =
      "football in robot_goal; human knows robot knows football in robot_goal";
  Scenario open(variant("game_open_goal"), goals);
  const SearchResult result =
      open.run(200, 8, {"grab", "navigate", "place", "posture", "look_at", "turn"});
  INFO(fates_text(result));
  REQUIRE(result.found);
  const Replay replay(open, result);
  REQUIRE(replay.met);
  CHECK(believed_place(replay, {}, "football") == "robot_goal");
  CHECK(believed_place(replay, {"human"}, "football") == "robot_goal");
  CHECK(believed_place(replay, {"human", "robot"}, "football") == "robot_goal");
  // With the goal's occluder in place, the same plan leaves the human not knowing.
  Scenario shipped(kShipped, goals);
  const Replay hidden(shipped, result);
  CHECK(hidden.goal(0).status == GoalStatus::kSatisfied);
  CHECK(hidden.goal(1).status == GoalStatus::kFailed);
  // The human saw it carried behind the occluder and not put down: it believes it still held.
  CHECK(believed_place(hidden, {"human"}, "football") == "held by robot");
}

TEST_CASE(
    "scenario: with the goal area behind the occluder, no plan makes the human know the robot "
    "knows",
    "[scenario]") {
  Scenario shipped(kShipped,
                   "football in robot_goal; human knows robot knows football in robot_goal");
  const SearchResult result =
      shipped.run(300, 8, {"grab", "navigate", "place", "posture", "look_at", "turn"});
  INFO(fates_text(result));
  CHECK_FALSE(result.found);
  REQUIRE(result.fates.size() == 2);
  CHECK(result.fates[1].goal == "finally human knows robot knows football in robot_goal");
  CHECK(result.fates[1].violated == 0);
  CHECK(result.fates[1].unmet > 0);
  // The closest sequence puts the football in the goal; only the knowing is missing.
  CHECK(result.goals_met == 1);
  const Replay replay(shipped, result);
  CHECK(replay.goal(0).status == GoalStatus::kSatisfied);
  CHECK(replay.goal(1).status == GoalStatus::kFailed);
}

}  // namespace selfsim
