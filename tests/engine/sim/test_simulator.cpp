// The hypothetical robot: the frame loop, the action timeline, expectations, snapshots, goals.
#include <catch2/catch.hpp>
#include <sstream>

#include "dsl/parser.hpp"
#include "engine/bt/tree_xml.hpp"
#include "engine/model/bodies.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/simulator.hpp"
#include "engine/trace/trace.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using selfsim::testing::Drive;
using selfsim::testing::Drop;
using selfsim::testing::ScriptedAction;
using selfsim::testing::ToyGrab;

namespace {

constexpr double kPi = 3.14159265358979323846;

const ActionRegistry& registry() {
  static const ActionRegistry instance = [] {
    ActionRegistry r;
    r.add<ScriptedAction>("scripted");
    r.add<ToyGrab>("grab");
    r.add<Drive>("drive");
    r.add<Drop>("drop");
    return r;
  }();
  return instance;
}

// Two humans: `actor` at the origin facing +x, `watcher` at (4, 0) looking back at it; a
// cylinder on a stand in front of the actor; a goal area at (2, 2).
Scene two_people() {
  auto model = std::make_shared<SceneModel>();
  model->name = "two_people";
  ObjectModel cylinder;
  cylinder.id = "cylinder";
  cylinder.kind = "cylinder";
  cylinder.shape = Shape::cylinder(0.05, 0.2);
  model->objects = {cylinder};
  AgentModel actor;
  actor.name = "actor";
  AgentModel watcher;
  watcher.name = "watcher";
  watcher.gaze.mode = Gaze::Mode::kTrack;
  watcher.gaze.target = 0;
  model->agents = {actor, watcher};
  Region goal;
  goal.name = "robot_goal";
  goal.kind = "area";
  goal.shape = Shape::box(1, 1, 2);
  goal.pose = to_pose(Pose2{2, 2, 0}, 1.0);
  model->regions = {goal};
  model->mind_depth = 2;
  Scene scene;
  scene.model = model;
  scene.initial.objects.resize(1);
  scene.initial.objects[0].pose = to_pose(Pose2{0.6, 0, 0}, 1.0);
  scene.initial.agents.resize(2);
  scene.initial.agents[0].held = {-1, -1};
  scene.initial.agents[1].held = {-1, -1};
  scene.initial.agents[1].base = Pose2{4, 0, kPi};
  scene.initial.agents[1].gaze_yaw = kPi;
  return scene;
}

Simulator make_simulator() {
  SimulatorOptions options;
  options.agent = 0;
  return Simulator::from_scene(two_people(), options);
}

// A simulator with its action log and trace recorder attached (they point into this value).
struct Watched {
  Simulator simulator = make_simulator();
  ActionLog log;
  TraceRecorder trace;
  Watched() {
    simulator.add_listener(&log);
    simulator.add_listener(&trace);
  }
  Watched(const Watched&) = delete;
  Watched& operator=(const Watched&) = delete;
};

bt::Tree carry_tree() {
  using namespace selfsim::bt;
  return Tree(
      "carry",
      sequence(action(registry(), "grab", {{"object", "cylinder"}, {"hand", "left"}}),
               action(registry(), "drive", {{"pose", "1.5 2 0"}, {"frames", "30"}}),
               action(registry(), "drop", {{"object", "cylinder"}, {"region", "robot_goal"}})));
}

GoalTracker goals(const Simulator& simulator, const std::string& text) {
  const GoalFile file = parse_goal_file(text, "test.goals");
  return GoalTracker(simulator.scene(), file.sets.at(0).goals, simulator.agent());
}

}  // namespace

TEST_CASE("the virtual clock advances one frame per step and records each action's times",
          "[simulator]") {
  Watched watched;
  Simulator& simulator = watched.simulator;
  using namespace selfsim::bt;
  simulator.set_tree(Tree("t", sequence(action(registry(), "scripted", {{"frames", "2"}}),
                                        action(registry(), "scripted", {{"frames", "3"}}))));
  REQUIRE(simulator.run_until_idle() == RunStatus::kSucceeded);
  REQUIRE(simulator.frame() == 6);  // started on frame 1, 2 + 3 frames of motion
  REQUIRE(simulator.time() == Approx(6.0 / 30));
  const std::vector<ActionRecord>& actions = watched.log.records();
  REQUIRE(actions.size() == 2);
  REQUIRE(actions[0].start_frame == 1);
  REQUIRE(actions[0].end_frame == 3);
  REQUIRE(actions[1].start_frame == 3);  // no idle frame between actions
  REQUIRE(actions[1].end_frame == 6);
  REQUIRE(actions[1].end_s == Approx(6.0 / 30));
  REQUIRE(actions[1].outcome == Status::kSuccess);
}

TEST_CASE("a grabbed object follows the hand and stays where it is put down", "[simulator]") {
  Simulator simulator = make_simulator();
  simulator.set_tree(carry_tree());
  for (int i = 0; i < 5; ++i) simulator.step();  // grabbed on frame 4, driving since
  REQUIRE(simulator.world().objects[0].holder == 0);
  const Pose hand = hand_pose(simulator.scene(), simulator.world(), 0, 0);
  REQUIRE(simulator.world().objects[0].pose.translation().isApprox(hand.translation()));
  REQUIRE(simulator.run_until_idle() == RunStatus::kSucceeded);
  const ObjectState& cylinder = simulator.world().objects[0];
  REQUIRE(cylinder.holder == -1);
  REQUIRE(cylinder.pose.translation().isApprox(Vec3(2, 2, 1)));
  REQUIRE(simulator.world().agents[0].base.x == Approx(1.5));
  for (int i = 0; i < 3; ++i) simulator.step();  // idle frames: nothing moves it
  REQUIRE(simulator.world().objects[0].pose.translation().isApprox(Vec3(2, 2, 1)));
}

TEST_CASE("a restored snapshot gives a simulator equal to the saved one", "[simulator]") {
  Watched watched;
  Simulator& simulator = watched.simulator;
  simulator.set_tree(carry_tree());
  simulator.set_goals(goals(simulator, "goals g { cylinder in robot_goal }"));
  for (int i = 0; i < 10; ++i) simulator.step();  // in the middle of the drive
  const Simulator::Snapshot saved = simulator.snapshot();
  const std::string at_snapshot = state_json(simulator).dump();
  REQUIRE(simulator.run_until_idle() == RunStatus::kSucceeded);
  const std::string first_end = state_json(simulator).dump();
  const std::size_t end_frame = static_cast<std::size_t>(simulator.frame());
  REQUIRE(first_end != at_snapshot);
  simulator.restore(saved);
  REQUIRE(state_json(simulator).dump() == at_snapshot);
  REQUIRE(simulator.run_until_idle() == RunStatus::kSucceeded);
  REQUIRE(state_json(simulator).dump() == first_end);  // the running drive resumed exactly
  // The listeners are outside the snapshot: restoring did not rewind what they heard, so the
  // trace holds the first run's frames and then the second's from frame 11 on.
  REQUIRE(watched.trace.frames().size() == end_frame + (end_frame - 10));
  REQUIRE(watched.trace.frames()[end_frame]["frame"] == 11);
  // The drive resumed (it does not start again); the drop is heard a second time.
  REQUIRE(watched.log.records().size() == 3 + 1);
}

TEST_CASE("a restored snapshot brings back the tree's blackboard", "[simulator][blackboard]") {
  Simulator simulator = make_simulator();
  bt::TreeReadOptions read;
  read.registry = &registry();
  // `n` counts the frames: each cycle adds 1 and runs a one-frame action.
  simulator.set_tree(bt::load_tree_xml(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"count\"><Sequence><Script code=\"n := 0\"/>"
      "<Repeat num_cycles=\"20\"><Sequence><Script code=\"n += 1\"/><scripted frames=\"1\"/>"
      "</Sequence></Repeat></Sequence></BehaviorTree></root>",
      "count.xml", read));
  const auto n = [&] { return simulator.tree().blackboard().entries.at("n").to_text(); };
  for (int i = 0; i < 3; ++i) simulator.step();
  REQUIRE(n() == "3");
  const Simulator::Snapshot saved = simulator.snapshot();
  for (int i = 0; i < 5; ++i) simulator.step();
  REQUIRE(n() == "8");
  simulator.restore(saved);
  REQUIRE(n() == "3");
  for (int i = 0; i < 5; ++i) simulator.step();
  REQUIRE(n() == "8");  // the run from the snapshot goes on as the first one did
}

TEST_CASE("a snapshot is a value: running on does not change it", "[simulator]") {
  Simulator simulator = make_simulator();
  simulator.set_tree(carry_tree());
  simulator.step();
  const Simulator::Snapshot saved = simulator.snapshot();
  simulator.run_until_idle();
  REQUIRE(saved.mind.believed().frame == 1);
  REQUIRE(saved.mind.believed().objects[0].holder == -1);
  REQUIRE(saved.tree.status() == bt::Status::kRunning);
}

TEST_CASE("the models of others are updated from the hypothetical robot's world", "[simulator]") {
  Simulator simulator = make_simulator();
  const Mind* watcher = simulator.mind().model_of(1);
  REQUIRE(watcher != nullptr);
  simulator.set_tree(carry_tree());
  simulator.run_until_idle();
  watcher = simulator.mind().model_of(1);
  // The watcher looks at the actor the whole time, so it saw the cylinder carried to the goal
  // (by the expectation, its model of the world follows what the hypothetical robot did).
  REQUIRE(watcher->believed().objects[0].pose.translation().isApprox(Vec3(2, 2, 1), 1e-9));
  REQUIRE(watcher->believed().frame == simulator.frame());
}

TEST_CASE("goals are followed on every frame and decided when the plan ends", "[simulator]") {
  Simulator simulator = make_simulator();
  simulator.set_tree(carry_tree());
  simulator.set_goals(
      goals(simulator, "goals g { cylinder in robot_goal; eventually actor carries cylinder }"));
  simulator.run_until_idle();
  REQUIRE(simulator.goals().goals()[1].status == GoalStatus::kSatisfied);
  REQUIRE(simulator.goals().goals()[1].frame == 4);  // the frame the grab ended
  REQUIRE(simulator.goals().goals()[0].status == GoalStatus::kPending);
  simulator.finish_goals();
  REQUIRE(simulator.goals().goals()[0].status == GoalStatus::kSatisfied);
  REQUIRE(simulator.goals().goals()[0].frame == simulator.frame());
}

TEST_CASE("a condition node is answered on the hypothetical robot's mind", "[simulator]") {
  Simulator simulator = make_simulator();
  using namespace selfsim::bt;
  simulator.set_tree(Tree(
      "t", sequence(action(registry(), "grab", {{"object", "cylinder"}, {"hand", "right"}}),
                    condition("actor carries cylinder"), condition("cylinder in robot_goal"))));
  REQUIRE(simulator.run_until_idle() == RunStatus::kFailed);
  REQUIRE(simulator.failure_reason() == "condition does not hold: cylinder in robot_goal");
}

TEST_CASE("frame hooks run after every frame and can stop the run", "[simulator]") {
  Simulator simulator = make_simulator();
  simulator.set_tree(carry_tree());
  std::vector<std::int64_t> frames;
  simulator.add_frame_hook([&frames](const Simulator& s) {
    frames.push_back(s.frame());
    return s.frame() != 4;  // stop on frame 4 (the grab ends)
  });
  REQUIRE(simulator.run_until_idle() == RunStatus::kStoppedByHook);
  REQUIRE(frames == std::vector<std::int64_t>{1, 2, 3, 4});
  REQUIRE(simulator.run_until_idle(5) == RunStatus::kFrameLimit);
  REQUIRE(simulator.frame() == 9);
}

TEST_CASE("the action log keeps its first actions and counts the rest", "[simulator]") {
  Watched watched;
  Simulator& simulator = watched.simulator;
  using namespace selfsim::bt;
  // 200,000 instant failures in one tick: within the tick's work limit, beyond the log's.
  simulator.set_tree(Tree(
      "t",
      retry(retry(action(registry(), "scripted", {{"frames", "0"}, {"outcome", "failure"}}), 1000),
            200)));
  REQUIRE(simulator.run_until_idle() == RunStatus::kFailed);
  REQUIRE(simulator.frame() == 1);
  REQUIRE(watched.log.records().size() == kMaxActionRecords);
  REQUIRE(watched.log.omitted() == 200000 - static_cast<std::int64_t>(kMaxActionRecords));
  REQUIRE(watched.log.records().back().outcome == Status::kFailure);
}

TEST_CASE("a tick past the work limit ends the run as work_limit", "[simulator]") {
  Simulator simulator = make_simulator();
  using namespace selfsim::bt;
  simulator.set_tree(Tree(
      "t",
      retry(retry(retry(action(registry(), "scripted", {{"frames", "0"}, {"outcome", "failure"}}),
                        1000),
                  1000),
            1000)));
  REQUIRE(simulator.run_until_idle() == RunStatus::kWorkLimit);
  REQUIRE(simulator.frame() == 1);
  REQUIRE(simulator.idle());
  REQUIRE(simulator.failure_reason().find("the limit of a tick's work") != std::string::npos);
}

TEST_CASE("a new tree halts the running one and the timeline says so", "[simulator]") {
  Watched watched;
  Simulator& simulator = watched.simulator;
  simulator.set_tree(carry_tree());
  for (int i = 0; i < 6; ++i) simulator.step();
  simulator.start_action(registry(), "scripted", {{"frames", "1"}});
  REQUIRE(watched.log.records()[1].action == "drive");
  REQUIRE(watched.log.records()[1].outcome == Status::kHalted);
  REQUIRE(simulator.run_until_idle() == RunStatus::kSucceeded);
  REQUIRE(watched.log.records().back().action == "scripted");
}

TEST_CASE("the trace holds every frame's shapes, holdings, sight and goals", "[simulator]") {
  Watched watched;
  Simulator& simulator = watched.simulator;
  simulator.set_tree(carry_tree());
  simulator.set_goals(goals(simulator, "goals g { watcher sees actor carries cylinder }"));
  simulator.run_until_idle();
  const nlohmann::ordered_json trace = watched.trace.trace_json(simulator, watched.log.records());
  REQUIRE(trace["format"] == "selfsim-trace");
  REQUIRE(trace["frames"].size() == static_cast<std::size_t>(simulator.frame()));
  const nlohmann::ordered_json& frame = trace["frames"][10];
  REQUIRE(frame["frame"] == 11);
  REQUIRE(frame["holding"][0]["object"] == "cylinder");
  REQUIRE(frame["holding"][0]["hand"] == "left");
  // One cylinder and two humans of two parts each.
  REQUIRE(frame["shapes"].size() == 5);
  REQUIRE(frame["shapes"][0]["primitive"] == "cylinder");
  REQUIRE(frame["shapes"][0]["position"].size() == 3);
  REQUIRE(frame["shapes"][0]["rotation"].size() == 4);
  const nlohmann::ordered_json& sees = frame["sees"];
  REQUIRE(sees[0]["path"] == nlohmann::ordered_json::array({"watcher"}));
  REQUIRE(sees[0]["carries"][0]["object"] == "cylinder");
  REQUIRE(frame["goals"][0]["status"] == "satisfied");
  REQUIRE(trace["actions"].size() == 3);
}

TEST_CASE("the report gives each action's times, where things ended up, and the goals",
          "[simulator]") {
  Watched watched;
  Simulator& simulator = watched.simulator;
  simulator.set_tree(carry_tree());
  simulator.set_goals(goals(simulator, "goals g { cylinder in robot_goal }"));
  simulator.run_until_idle();
  simulator.finish_goals();
  const nlohmann::ordered_json report = report_json(simulator, watched.log.records());
  REQUIRE(report["status"] == "success");
  REQUIRE(report["actions"].size() == 3);
  REQUIRE(report["actions"][1]["action"] == "drive");
  REQUIRE(report["actions"][1]["start_frame"] == 4);
  REQUIRE(report["actions"][1]["end_frame"] == 34);
  REQUIRE(report["final"]["objects"][0]["region"] == "robot_goal");
  REQUIRE(report["final"]["objects"][0]["holder"] == "");
  REQUIRE(report["goals"][0]["status"] == "satisfied");
  REQUIRE(report["goals"][0]["frame"] == 34);
}

TEST_CASE("the same tree from the same state gives the same trace, byte for byte", "[simulator]") {
  std::string traces[2];
  for (std::string& trace : traces) {
    Watched watched;
    watched.simulator.set_tree(carry_tree());
    watched.simulator.run_until_idle();
    trace = watched.trace.trace_json(watched.simulator, watched.log.records()).dump();
  }
  REQUIRE(traces[0] == traces[1]);
}

TEST_CASE("the streamed trace is the recorded trace, written as the frames are made",
          "[simulator]") {
  Watched watched;
  std::ostringstream streamed;
  TraceWriter writer(streamed);
  watched.simulator.add_listener(&writer);
  watched.simulator.set_tree(carry_tree());
  for (int frame = 0; frame < 5; ++frame) watched.simulator.step();
  // Five frames are in the text already: none is kept back for the end.
  REQUIRE(writer.frames() == 5);
  const std::string early = streamed.str();
  REQUIRE(nlohmann::ordered_json::parse(early + "]}")["frames"].size() == 5);
  watched.simulator.run_until_idle();
  writer.finish(watched.simulator, watched.log.records());
  REQUIRE(streamed.str() ==
          watched.trace.trace_json(watched.simulator, watched.log.records()).dump());
  REQUIRE(streamed.str().compare(0, early.size(), early) == 0);
}

TEST_CASE("a streamed trace of no frames is still a whole trace", "[simulator]") {
  Watched watched;
  std::ostringstream streamed;
  TraceWriter writer(streamed);
  writer.finish(watched.simulator, {});
  const nlohmann::ordered_json trace = nlohmann::ordered_json::parse(streamed.str());
  REQUIRE(trace["format"] == "selfsim-trace");
  REQUIRE(trace["frames"].empty());
  REQUIRE(trace["actions"].empty());
}
