// posture: move one arm to a named posture of the robot's sidecar (front, side, behind, home).
#pragma once

#include <memory>

#include "actions/follow.hpp"
#include "engine/action/action.hpp"
#include "planners/motion.hpp"

namespace selfsim::actions {

/// Ports: `hand`, `posture` (a posture name of that hand). Applies to robots with postures.
/// Valid parameters: each hand with each of its postures it is not in already (hand order, then
/// sidecar order). An OMPL arm motion, carrying what the hand holds; no expectations.
class Posture : public ClonableAction<Posture> {
 public:
  explicit Posture(std::shared_ptr<MotionPlanner> planner) : planner_(std::move(planner)) {}
  static PortList ports();

  Applicability applicable(const ActionContext& context) const override;
  void valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const override;
  ActionResult start(ActionContext& context, const ActionParams& params) override;
  ActionResult tick(ActionContext& context) override;
  void halt(ActionContext& context) override;
  /// The arm trajectory being followed (empty when already in the posture).
  const Trajectory& trajectory() const { return follower_.trajectory(); }

 private:
  std::shared_ptr<MotionPlanner> planner_;
  TrajectoryFollower follower_;
};

}  // namespace selfsim::actions
