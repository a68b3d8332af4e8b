// The competitive game in the hypothetical robot: carried openly the cylinder is seen, behind
// the back it is not (scripted actions, the real scene, minds and perception).
#include <catch2/catch.hpp>

#include "dsl/parser.hpp"
#include "engine/sim/simulator.hpp"

using namespace selfsim;

namespace {

// Takes `object` into `hand` at once (the reach is not this test's concern).
class Take : public ClonableAction<Take> {
 public:
  static PortList ports() {
    return {port("object", PortType::kObject, "what to take"),
            port("hand", PortType::kHand, "which hand")};
  }
  Applicability applicable(const ActionQuery&) const override { return Applicability::yes(); }
  void valid_parameters(const ActionQuery&, const ParameterVisitor&) const override {}
  ActionResult start(ActionContext&, const ActionParams&) override {
    return ActionResult::success();
  }
  ActionResult tick(ActionContext&) override { return ActionResult::success(); }
  std::vector<Expectation> expectations(const ActionQuery& context,
                                        const ActionParams& params) const override {
    const SceneModel& scene = context.scene_model();
    return {Expectation::held(params.object("object", scene).value(), context.agent,
                              params.hand("hand", scene, context.agent).value())};
  }
};

// Moves one arm to a named posture over 15 frames, joint by joint in a straight line.
class Posture : public ClonableAction<Posture> {
 public:
  static PortList ports() {
    return {port("hand", PortType::kHand, "the arm's hand"),
            port("posture", PortType::kPosture, "the named posture")};
  }
  Applicability applicable(const ActionQuery&) const override { return Applicability::yes(); }
  void valid_parameters(const ActionQuery&, const ParameterVisitor&) const override {}
  ActionResult start(ActionContext& context, const ActionParams& params) override {
    const SceneModel& scene = context.scene_model();
    const int hand = params.hand("hand", scene, context.agent).value();
    const RobotModel& robot = *scene.agents[context.agent].robot;
    const RobotPosture& posture =
        robot.postures()[params.posture("posture", scene, context.agent, hand).value()];
    from_ = context.believed().agents[context.agent].joints;
    to_ = from_;
    const std::vector<int>& indices = robot.hands()[hand].arm_q_indices;
    for (std::size_t i = 0; i < indices.size(); ++i) to_[indices[i]] = posture.arm_values[i];
    done_ = 0;
    return ActionResult::running();
  }
  ActionResult tick(ActionContext& context) override {
    ++done_;
    const double s = done_ / 15.0;
    context.believed().agents[context.agent].joints = from_ + s * (to_ - from_);
    return done_ >= 15 ? ActionResult::success() : ActionResult::running();
  }

 private:
  Eigen::VectorXd from_, to_;
  int done_ = 0;
};

// Slides the base to `x` along its line over 90 frames, keeping its heading (facing the table).
class Slide : public ClonableAction<Slide> {
 public:
  static PortList ports() { return {port("x", PortType::kNumber, "where along the table")}; }
  Applicability applicable(const ActionQuery&) const override { return Applicability::yes(); }
  void valid_parameters(const ActionQuery&, const ParameterVisitor&) const override {}
  ActionResult start(ActionContext& context, const ActionParams& params) override {
    from_ = context.believed().agents[context.agent].base.x;
    to_ = params.number("x").value();
    done_ = 0;
    return ActionResult::running();
  }
  ActionResult tick(ActionContext& context) override {
    ++done_;
    context.believed().agents[context.agent].base.x = from_ + (to_ - from_) * done_ / 90.0;
    return done_ >= 90 ? ActionResult::success() : ActionResult::running();
  }

 private:
  double from_ = 0, to_ = 0;
  int done_ = 0;
};

const ActionRegistry& registry() {
  static const ActionRegistry instance = [] {
    ActionRegistry r;
    r.add<Take>("take");
    r.add<Posture>("posture");
    r.add<Slide>("slide");
    return r;
  }();
  return instance;
}

// Carries the cylinder in the left hand, in `posture`, from the repository to the goal side.
Simulator carry(const std::string& posture) {
  const Scene scene =
      load_scene(std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json");
  Simulator simulator = Simulator::from_scene(scene);
  using namespace selfsim::bt;
  simulator.set_tree(Tree(
      "carry", sequence(action(registry(), "take", {{"object", "cylinder"}, {"hand", "left"}}),
                        action(registry(), "posture", {{"hand", "left"}, {"posture", posture}}),
                        action(registry(), "slide", {{"x", "0.95"}}))));
  const GoalFile goals = parse_goal_file(
      "goals g { human not-sees robot carries cylinder; human sees robot }", "game.goals");
  simulator.set_goals(GoalTracker(simulator.scene(), goals.sets[0].goals, simulator.agent()));
  REQUIRE(simulator.run_until_idle() == RunStatus::kSucceeded);
  simulator.finish_goals();
  return simulator;
}

}  // namespace

TEST_CASE("in the competitive game the human sees the cylinder carried in front",
          "[simulator][game]") {
  const Simulator simulator = carry("front");
  const std::vector<GoalProgress>& goals = simulator.goals().goals();
  REQUIRE(goals[0].status == GoalStatus::kFailed);  // seen on some frame
  REQUIRE(goals[1].status == GoalStatus::kSatisfied);
  // Seen while the robot crosses the open middle of the table, not at the repository.
  REQUIRE(goals[0].frame > 16);
}

TEST_CASE("in the competitive game the cylinder carried behind the back stays hidden",
          "[simulator][game]") {
  const Simulator simulator = carry("behind");
  const std::vector<GoalProgress>& goals = simulator.goals().goals();
  REQUIRE(goals[0].status == GoalStatus::kSatisfied);  // never seen
  REQUIRE(goals[1].status == GoalStatus::kSatisfied);  // while the robot itself was seen
  const Mind* human = simulator.mind().model_of(simulator.scene().find_agent("human"));
  REQUIRE(human != nullptr);
  REQUIRE(human->believed().objects[0].holder != simulator.agent());
}
