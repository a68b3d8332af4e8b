// navigate: drive the robot's base to a region (a standing pose beside it) or to a floor pose,
// along an SE(2) motion planned by OMPL among the scene's bodies.
#pragma once

#include <memory>
#include <optional>

#include "actions/follow.hpp"
#include "engine/action/action.hpp"
#include "planners/motion.hpp"

namespace selfsim::actions {

/// Where the robot would stand to work at `region`: a collision-free base pose on the nearest
/// ring around the region's centre that has one (0.5 m to 1 m), closest to where it is now,
/// facing the centre. Nothing when no ring has a free pose.
std::optional<Pose2> stand_pose(const ActionContext& context, int region, double padding);

/// Ports: `region` or `pose` ("X Y YAW_DEG"), exactly one. Applies to robots. Valid parameters:
/// every region that is not a room and has a standing pose away from where the robot is.
/// No expectations: the base is moved frame by frame along the planned trajectory.
class Navigate : public ClonableAction<Navigate> {
 public:
  explicit Navigate(std::shared_ptr<MotionPlanner> planner) : planner_(std::move(planner)) {}
  static PortList ports();

  Applicability applicable(const ActionContext& context) const override;
  void valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const override;
  ActionResult start(ActionContext& context, const ActionParams& params) override;
  ActionResult tick(ActionContext& context) override;
  void halt(ActionContext& context) override;
  /// The trajectory being followed (empty before start or when already there).
  const Trajectory& trajectory() const { return follower_.trajectory(); }

 private:
  std::shared_ptr<MotionPlanner> planner_;
  TrajectoryFollower follower_;
};

}  // namespace selfsim::actions
