// turn: rotate the robot's base in place to a heading or to face an agent (an OMPL SE(2) motion).
#pragma once

#include "actions/motion_action.hpp"

namespace selfsim::actions {

/// Ports: `heading` (degrees, counter-clockwise from +x) or `agent` (face it), exactly one.
/// Applies to robots. Valid parameters: facing each other present agent, when not already
/// facing it. No expectations.
class Turn : public ClonableAction<Turn, MotionAction> {
 public:
  static PortList ports();
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override;

 protected:
  bool moves_base() const override { return true; }
  ActionResult plan(ActionContext& context, const ActionParams& params,
                    MotionPlanner& planner) override;
};

}  // namespace selfsim::actions
