// A user's own action in one class, registered by one line, run in a tree by the simulator:
// `wave` raises an arm and swings the forearm a few times, every swing a planned arm motion.
//
//   custom_action_example SCENE TREE   (e.g. examples/competitive_game/scene.json wave.json)
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include "actions/builtins.hpp"
#include "actions/follow.hpp"
#include "dsl/diagnostics.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "engine/sim/simulator.hpp"
#include "planners/motion.hpp"

namespace {

using namespace selfsim;

/// Raises `hand`'s arm, swings it `times` times and lowers it back to where it was.
class Wave : public ClonableAction<Wave> {
 public:
  explicit Wave(std::shared_ptr<MotionPlanner> planner) : planner_(std::move(planner)) {}

  static PortList ports() {
    return {port("hand", PortType::kHand, "the hand that waves"),
            optional_port("times", PortType::kNumber, "how many swings (default 2)")};
  }

  Applicability applicable(const ActionContext& context) const override {
    return actions::robot_applicability(context);
  }

  void valid_parameters(const ActionContext& context,
                        const ParameterVisitor& visit) const override {
    if (!applicable(context).applicable) return;
    for (const RobotHand& hand : context.scene_model().agents[context.agent].robot->hands()) {
      if (!visit(ActionParams{{"hand", hand.name}})) return;
    }
  }

  ActionResult start(ActionContext& context, const ActionParams& params) override {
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
    return plan_next(context);
  }

  ActionResult tick(ActionContext& context) override {
    if (!follower_.advance(context)) return ActionResult::running();
    if (next_ == goals_.size()) return ActionResult::success();
    return plan_next(context);
  }

 private:
  // Each swing is planned from where the arm is, so a swing that would hit something fails the
  // action with the planner's reason instead of passing through it.
  ActionResult plan_next(ActionContext& context) {
    MotionResult motion =
        planner_->plan_arm(context.believed(), context.agent, hand_, goals_[next_++]);
    if (!motion.solved()) return ActionResult::failure(actions::motion_failure("to wave", motion));
    follower_.start(std::move(motion.trajectory));
    return ActionResult::running();
  }

  std::shared_ptr<MotionPlanner> planner_;
  actions::TrajectoryFollower follower_;
  std::vector<std::vector<double>> goals_;
  std::size_t next_ = 0;
  int hand_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: custom_action_example SCENE TREE\n";
    return 2;
  }
  try {
    ActionRegistry registry;
    const Problem problem = Problem::load(argv[1], registry);
    auto planner = std::make_shared<MotionPlanner>(problem.scene().model, 1);
    register_builtin_actions(registry, planner);
    registry.add<Wave>("wave", [planner] { return std::make_unique<Wave>(planner); });  // one line

    Simulator simulator = problem.simulator();
    simulator.set_tree(problem.load_tree(argv[2]));
    ActionLog log;
    simulator.add_listener(&log);
    const RunStatus status = simulator.run_until_idle();
    for (const ActionRecord& record : log.records()) {
      std::printf("%6.3f s .. %6.3f s  %s %s: %s\n", record.start_s, record.end_s,
                  record.action.c_str(), record.params.to_string().c_str(),
                  outcome_name(record.outcome));
    }
    std::printf("%s after %lld frames\n", run_status_name(status),
                static_cast<long long>(simulator.frame()));
    return status == RunStatus::kSucceeded ? 0 : 1;
  } catch (const InputError& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }
}
