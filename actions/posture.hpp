// posture: move one arm to a named posture of the robot's sidecar (front, side, behind, home).
#pragma once

#include "actions/motion_action.hpp"

namespace selfsim::actions {

/// Ports: `hand`, `posture` (a posture name of that hand). Applies to robots with postures.
/// Valid parameters: each hand with each of its postures it is not in already (hand order, then
/// sidecar order). An OMPL arm motion, carrying what the hand holds; no expectations.
class Posture : public ClonableAction<Posture, MotionAction> {
 public:
  static PortList ports();
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override;

 protected:
  Applicability applicable_to_robot(const ActionQuery& query) const override;
  ActionResult plan(ActionContext& context, const ActionParams& params,
                    MotionPlanner& planner) override;
};

}  // namespace selfsim::actions
