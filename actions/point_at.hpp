// point_at: stretch an arm toward an object (an OMPL arm motion), so others see what is meant.
#pragma once

#include "actions/motion_action.hpp"

namespace selfsim::actions {

/// Ports: `object`, optional `hand` (default: the free hand whose shoulder is nearest the object,
/// else the nearest hand). Applies to robots with hands. Valid parameters: each present object
/// not held by the robot, with its default hand. No expectations.
class PointAt : public ClonableAction<PointAt, MotionAction> {
 public:
  static PortList ports();
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override;

 protected:
  Applicability applicable_to_robot(const ActionQuery& query) const override;
  ActionResult plan(ActionContext& context, const ActionParams& params,
                    MotionPlanner& planner) override;
};

}  // namespace selfsim::actions
