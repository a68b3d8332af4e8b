// navigate: drive the robot's base to a region (a standing pose beside it) or to a floor pose,
// along an SE(2) motion planned by OMPL among the scene's bodies.
#pragma once

#include <optional>

#include "actions/motion_action.hpp"

namespace selfsim::actions {

/// Where the robot would stand to work at `region`: a collision-free base pose on the nearest
/// ring around the region's centre that has one (0.5 m to 1 m), closest to where it is now,
/// facing the centre. Nothing when no ring has a free pose.
std::optional<Pose2> stand_pose(const ActionQuery& query, int region, double padding,
                                bool farthest = false);

/// Ports: `region` or `pose` ("X Y YAW_DEG"), exactly one. Applies to robots. Valid parameters:
/// every region that is not a room and has a standing pose away from where the robot is.
/// No expectations: the base is moved frame by frame along the planned trajectory.
class Navigate : public ClonableAction<Navigate, MotionAction> {
 public:
  static PortList ports();
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override;

 protected:
  bool moves_base() const override { return true; }
  ActionResult plan(ActionContext& context, const ActionParams& params,
                    MotionPlanner& planner) override;
};

}  // namespace selfsim::actions
