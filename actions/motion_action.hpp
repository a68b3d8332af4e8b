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

namespace selfsim {
struct Contact;
}  // namespace selfsim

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

/// The hand whose arm `contact` (of robot `agent` in `world`) puts on an object at rest: a link
/// moved by that arm's joints touching an object no one holds. -1 for any other contact.
int arm_on_resting_object(const SceneModel& scene, const WorldState& world, int agent,
                          const Contact& contact);

/// The objects at rest (held by no one) that the links moved by one arm of the acting robot
/// touch where it stands now, its shapes grown by `padding` (that of the motion to come): what its
/// hand has just let go of (`place` leaves the hand on it). `hand` is that arm's hand, or -1 when
/// nothing is touched so (or when a second arm touches one too: then the motion's start is simply
/// refused).
struct ReleasedTouch {
  int hand = -1;
  std::vector<ShapeOwner> objects;
};
ReleasedTouch released_in_touch(const ActionQuery& query, double padding);

/// A motion action: start() takes the planner from the context and asks plan() for a motion,
/// tick() follows it frame by frame, halt() forgets it. Derive as
/// `class Turn : public ClonableAction<Turn, MotionAction>`; the planner is never held, so a copy
/// (a simulator snapshot) shares nothing mutable with the original.
class MotionAction : public Action {
 public:
  /// motion_ready, then what applicable_to_robot() asks.
  Applicability applicable(const ActionQuery& query) const override;
  /// Forgets any earlier motion, then plans; fails when the context provides no planner. When
  /// an arm starts on an object its hand let go of (released_in_touch), that hand is first
  /// lifted straight off it (the only motion checked without the object), and plan() plans from
  /// there; the two motions are followed as one.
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
  /// Whether plan() moves the base (its start is then checked with the planner's base padding,
  /// else with the arm's); the default: no.
  virtual bool moves_base() const { return false; }
  /// Forgets what plan() decided besides the trajectory (start and halt call it).
  virtual void forget() {}
  /// Starts following `trajectory`: what plan() returns once it has a motion.
  ActionResult follow(Trajectory trajectory);
  /// The request every query of plan() makes: the action's bound `seed`, if it has one.
  MotionRequest request() const;

 private:
  /// A motion that lifts the hand of `touched` straight up off its objects (4 to 16 cm, the end
  /// free of everything with `padding`), planned with those objects alone left out; or why
  /// there is none.
  Expected<Trajectory> move_off(const ActionQuery& query, const ReleasedTouch& touched,
                                double padding, MotionPlanner& planner) const;

  TrajectoryFollower follower_;
  std::optional<std::uint64_t> seed_;  // the `seed` parameter of the motion being made
};

}  // namespace selfsim::actions
