// grab: take a graspable object within reach into a free hand (an OMPL arm motion to it).
#pragma once

#include <memory>
#include <string>

#include "actions/follow.hpp"
#include "engine/action/action.hpp"
#include "planners/motion.hpp"

namespace selfsim::actions {

/// How far above an object's resting centre a hand takes it: enough that the object, turned to
/// the hand's grasp frame, clears the surface it rested on (see docs/actions.md).
double grasp_lift(const Shape& shape);

/// Why `object` cannot be grabbed with `hand` now (held, not graspable, out of reach, hand
/// full), or "" when it can.
std::string grab_problem(const ActionContext& context, int object, int hand);

/// Ports: `object`, `hand`. Applies to a robot with a free hand and a graspable object within
/// that hand's reach. Valid parameters: each such object for each free hand (hand order, then
/// object order). Moves the arm so the grasp frame reaches the object; expectation: held(object,
/// agent, hand).
class Grab : public ClonableAction<Grab> {
 public:
  explicit Grab(std::shared_ptr<MotionPlanner> planner) : planner_(std::move(planner)) {}
  static PortList ports();

  Applicability applicable(const ActionContext& context) const override;
  void valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const override;
  ActionResult start(ActionContext& context, const ActionParams& params) override;
  ActionResult tick(ActionContext& context) override;
  void halt(ActionContext& context) override;
  std::vector<Expectation> expectations(const ActionContext& context,
                                        const ActionParams& params) const override;
  /// The arm trajectory being followed.
  const Trajectory& trajectory() const { return follower_.trajectory(); }

 private:
  std::shared_ptr<MotionPlanner> planner_;
  TrajectoryFollower follower_;
};

}  // namespace selfsim::actions
