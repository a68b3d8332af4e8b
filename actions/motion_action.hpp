// The base of the motion actions: the planner taken from the context, a planned trajectory
// followed one frame per tick, halting; each motion action holds only what differs.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "actions/follow.hpp"
#include "engine/action/action.hpp"
#include "planners/motion.hpp"
#include "planners/trajectory.hpp"

namespace selfsim::actions {

/// The motion planner the query's services provide, or nullptr.
MotionPlanner* motion_planner(const ActionQuery& query);

/// The optional `seed` port every motion action declares: the motion planner's seed for this
/// action's motion, so that a plan replays the motions that were checked (docs/actions.md).
PortSpec motion_seed_port();
/// `ports` with motion_seed_port() after them: a motion action's `static PortList ports()`.
PortList with_motion_seed(PortList ports);

/// Applicability every motion action shares: the acting agent is a robot of the scene and the
/// context provides a motion planner.
Applicability motion_ready(const ActionQuery& query);

/// The objects at rest (held by no one) that a link moved by one of the acting robot's arms
/// touches where it stands now, grown by the planner's arm padding: what a hand has just let go
/// of (`place` leaves the hand on it). A motion from there leaves them out of its collision
/// check, since no motion could otherwise start (docs/motion.md); anything else touched, and an
/// object touched by the base or the head, still makes the start invalid.
std::vector<ShapeOwner> released_in_touch(const ActionQuery& query);

/// A motion action: start() takes the planner from the context and asks plan() for a motion,
/// tick() follows it frame by frame, halt() forgets it. Derive as
/// `class Turn : public ClonableAction<Turn, MotionAction>`; the planner is never held, so a copy
/// (a simulator snapshot) shares nothing mutable with the original.
class MotionAction : public Action {
 public:
  /// motion_ready, then what applicable_to_robot() asks.
  Applicability applicable(const ActionQuery& query) const override;
  /// Forgets any earlier motion, then plans; fails when the context provides no planner.
  ActionResult start(ActionContext& context, const ActionParams& params) override;
  /// One frame along the trajectory; success at its end.
  ActionResult tick(ActionContext& context) override;
  /// Forgets the motion (and what plan() decided besides it).
  void halt(ActionContext& context) override;
  /// The trajectory being followed (empty before start, after a halt, or when nothing moved).
  const Trajectory& trajectory() const { return follower_.trajectory(); }

 protected:
  /// What this type needs beyond motion_ready to apply; the default: nothing.
  virtual Applicability applicable_to_robot(const ActionQuery& query) const;
  /// Decides the motion for `params`: `return follow(trajectory)`, success when there is nothing
  /// to do, or failure with the reason.
  virtual ActionResult plan(ActionContext& context, const ActionParams& params,
                            MotionPlanner& planner) = 0;
  /// Forgets what plan() decided besides the trajectory (start and halt call it).
  virtual void forget() {}
  /// Starts following `trajectory`: what plan() returns once it has a motion.
  ActionResult follow(Trajectory trajectory);
  /// The request every query of plan() makes: the action's bound `seed`, if it has one, and
  /// the objects at rest that an arm touches where the motion starts, left out of its check
  /// (released_in_touch).
  MotionRequest request(const ActionQuery& query) const;
  /// The bound `seed` alone (a motion that starts touching a released object then fails as
  /// `start_invalid`): for plugins written before request(query).
  MotionRequest request() const;

 private:
  TrajectoryFollower follower_;
  std::optional<std::uint64_t> seed_;  // the `seed` parameter of the motion being made
};

}  // namespace selfsim::actions
