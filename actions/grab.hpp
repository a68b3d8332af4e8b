// grab: take a graspable object within reach into a free hand (an OMPL arm motion to it).
#pragma once

#include <string>
#include <vector>

#include "actions/motion_action.hpp"

namespace selfsim::actions {

/// How far above an object's resting centre a hand takes it: enough that the object, turned to
/// the hand's grasp frame, clears the surface it rested on (see docs/actions.md).
double grasp_lift(const Shape& shape);

/// Why `object` cannot be grabbed with `hand` now (held, not graspable, out of reach, hand
/// full), or "" when it can.
std::string grab_problem(const ActionQuery& query, int object, int hand);

/// Ports: `object`, `hand`. Applies to a robot with a free hand and a graspable object within
/// that hand's reach. Valid parameters: each such object for each free hand (hand order, then
/// object order). Moves the arm so the grasp frame reaches the object; expectation: held(object,
/// agent, hand).
class Grab : public ClonableAction<Grab, MotionAction> {
 public:
  static PortList ports();
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override;
  std::vector<Expectation> expectations(const ActionQuery& query,
                                        const ActionParams& params) const override;

 protected:
  Applicability applicable_to_robot(const ActionQuery& query) const override;
  ActionResult plan(ActionContext& context, const ActionParams& params,
                    MotionPlanner& planner) override;
};

}  // namespace selfsim::actions
