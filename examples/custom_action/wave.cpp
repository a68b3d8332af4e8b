// A user's own action in one class, registered by one line, as a plugin: `wave` raises an arm
// and swings the forearm a few times, every swing a planned arm motion. Built as a shared library
// (libselfsim_wave.so), it is loaded by the command or by the embedding API:
//
//   selfsim simulate examples/competitive_game/scene.json examples/custom_action/wave.json \
//     --plugin build/tests/libselfsim_wave.so
#include <vector>

#include "actions/motion_action.hpp"
#include "engine/action/plugin.hpp"
#include "planners/motion.hpp"

namespace {

using namespace selfsim;

/// Raises `hand`'s arm, swings it `times` times and lowers it back to where it was. A motion
/// action: the base takes the planner from the context and follows each planned trajectory;
/// Wave says only which motions, and plans the next one each time the last ends.
class Wave : public ClonableAction<Wave, actions::MotionAction> {
 public:
  static PortList ports() {
    // with_motion_seed: the optional `seed` port, so that a tree can bind its motions' seed.
    return actions::with_motion_seed(
        {port("hand", PortType::kHand, "the hand that waves"),
         optional_port("times", PortType::kNumber, "how many swings (default 2)")});
  }

  // The query side: asked of a const state (a search asks it of states it branches from).
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override {
    if (!applicable(query).applicable) return;
    for (const RobotHand& hand : query.scene_model().agents[query.agent].robot->hands()) {
      if (!visit(ActionParams{{"hand", hand.name}})) return;
    }
  }

  ActionResult tick(ActionContext& context) override {
    const ActionResult arrived = MotionAction::tick(context);
    if (arrived.status != Status::kSuccess || next_ == goals_.size()) return arrived;
    MotionPlanner* planner = actions::motion_planner(context.query());
    if (planner == nullptr) return ActionResult::failure("the motion planner was withdrawn");
    return plan_next(context, *planner);
  }

 protected:
  ActionResult plan(ActionContext& context, const ActionParams& params,
                    MotionPlanner& planner) override {
    const Expected<int> hand = params.hand("hand", context.scene_model(), context.agent);
    if (!hand.ok()) return ActionResult::failure(hand.error());
    const int times = params.has("times") ? static_cast<int>(params.number("times").value()) : 2;
    hand_ = hand.value();
    // The arm's goals in turn: raised, then swinging the forearm out and in, then back down.
    const RobotModel& robot = *context.scene_model().agents[context.agent].robot;
    std::vector<double> rest;
    for (int index : robot.hands()[hand_].arm_q_indices) {
      rest.push_back(context.believed().agents[context.agent].joints[index]);
    }
    const std::vector<double> raised = {2.2, 0.3, 0.0, 0.9};
    goals_ = {raised};
    for (int k = 0; k < times; ++k) {
      goals_.push_back({2.2, 0.3, 0.5, 0.9});
      goals_.push_back({2.2, 0.3, -0.5, 0.9});
    }
    goals_.push_back(raised);
    goals_.push_back(rest);
    next_ = 0;
    return plan_next(context, planner);
  }

 private:
  // Each swing is planned from where the arm is, so a swing that would hit something fails the
  // action with the planner's reason instead of passing through it; request() carries the
  // action's `seed`, if the tree binds one.
  ActionResult plan_next(ActionContext& context, MotionPlanner& planner) {
    MotionResult motion =
        planner.plan_arm(context.believed(), context.agent, hand_, goals_[next_++], request());
    if (!motion.solved()) return ActionResult::failure(actions::motion_failure("to wave", motion));
    return follow(std::move(motion.trajectory));
  }

  std::vector<std::vector<double>> goals_;
  std::size_t next_ = 0;
  int hand_ = 0;
};

}  // namespace

// The plugin's entry point (docs/actions.md, "Plugins"): one line per action.
SELFSIM_REGISTER_ACTIONS(registry) { registry.add<Wave>("wave"); }
