// turn: rotate the robot's base in place to a heading or to face an agent (an OMPL SE(2) motion).
#pragma once

#include <memory>

#include "actions/follow.hpp"
#include "engine/action/action.hpp"
#include "planners/motion.hpp"

namespace selfsim::actions {

/// Ports: `heading` (degrees, counter-clockwise from +x) or `agent` (face it), exactly one.
/// Applies to robots. Valid parameters: facing each other present agent, when not already
/// facing it. No expectations.
class Turn : public ClonableAction<Turn> {
 public:
  explicit Turn(std::shared_ptr<MotionPlanner> planner) : planner_(std::move(planner)) {}
  static PortList ports();

  Applicability applicable(const ActionContext& context) const override;
  void valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const override;
  ActionResult start(ActionContext& context, const ActionParams& params) override;
  ActionResult tick(ActionContext& context) override;
  void halt(ActionContext& context) override;
  /// The trajectory being followed (empty before start or when already facing the goal).
  const Trajectory& trajectory() const { return follower_.trajectory(); }

 private:
  std::shared_ptr<MotionPlanner> planner_;
  TrajectoryFollower follower_;
};

}  // namespace selfsim::actions
