// look_at: turn the robot's head (the joints that move its eyes) to look at an object, an agent
// or a region.
#pragma once

#include <memory>

#include "actions/follow.hpp"
#include "engine/action/action.hpp"
#include "planners/motion.hpp"

namespace selfsim::actions {

/// The world point a target name stands for: an object's centre, an agent's eyes, a region's
/// centre (looked up in that order); the error names the unknown target.
Expected<Vec3> target_point(const ActionContext& context, const std::string& name);

/// Ports: `target` (an object, agent or region). Applies to robots whose eyes can turn. Valid
/// parameters: each present object and each other present agent. A joint-space motion of the
/// eye joints at their speed limits, checked for collision every degree; no expectations.
class LookAt : public ClonableAction<LookAt> {
 public:
  explicit LookAt(std::shared_ptr<MotionPlanner> planner) : planner_(std::move(planner)) {}
  static PortList ports();

  Applicability applicable(const ActionContext& context) const override;
  void valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const override;
  ActionResult start(ActionContext& context, const ActionParams& params) override;
  ActionResult tick(ActionContext& context) override;
  void halt(ActionContext& context) override;
  /// The head trajectory being followed.
  const Trajectory& trajectory() const { return follower_.trajectory(); }

 private:
  std::shared_ptr<MotionPlanner> planner_;
  TrajectoryFollower follower_;
};

}  // namespace selfsim::actions
