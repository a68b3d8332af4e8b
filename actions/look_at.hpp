// look_at: turn the robot's head (the joints that move its eyes) to look at an object, an agent
// or a region.
#pragma once

#include <string>

#include "actions/motion_action.hpp"

namespace selfsim::actions {

/// The world point a target name stands for: an object's centre, an agent's eyes, a region's
/// centre (looked up in that order); the error names the unknown target.
Expected<Vec3> target_point(const ActionQuery& query, const std::string& name);

/// Ports: `target` (an object, agent or region). Applies to robots. Valid parameters: each
/// present object and each other present agent. A joint-space motion of the eye joints at their
/// speed limits, checked for collision every degree; no expectations.
class LookAt : public ClonableAction<LookAt, MotionAction> {
 public:
  static PortList ports();
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override;

 protected:
  ActionResult plan(ActionContext& context, const ActionParams& params,
                    MotionPlanner& planner) override;
};

}  // namespace selfsim::actions
