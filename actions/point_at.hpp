// point_at: stretch an arm toward an object (an OMPL arm motion), so others see what is meant.
#pragma once

#include <memory>

#include "actions/follow.hpp"
#include "engine/action/action.hpp"
#include "planners/motion.hpp"

namespace selfsim::actions {

/// Ports: `object`, optional `hand` (default: the free hand whose shoulder is nearest the object,
/// else the nearest hand). Applies to robots. Valid parameters: each present object not held by
/// the robot, with its default hand. No expectations.
class PointAt : public ClonableAction<PointAt> {
 public:
  explicit PointAt(std::shared_ptr<MotionPlanner> planner) : planner_(std::move(planner)) {}
  static PortList ports();

  Applicability applicable(const ActionContext& context) const override;
  void valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const override;
  ActionResult start(ActionContext& context, const ActionParams& params) override;
  ActionResult tick(ActionContext& context) override;
  void halt(ActionContext& context) override;
  /// The arm trajectory being followed.
  const Trajectory& trajectory() const { return follower_.trajectory(); }

 private:
  std::shared_ptr<MotionPlanner> planner_;
  TrajectoryFollower follower_;
};

}  // namespace selfsim::actions
