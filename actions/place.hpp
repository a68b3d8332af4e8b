// place: put a held object down in a region within reach (an OMPL arm motion there).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "actions/follow.hpp"
#include "engine/action/action.hpp"
#include "planners/motion.hpp"

namespace selfsim::actions {

/// Where `object` would rest in `region`: upright on the region's floor, at the first spot along
/// the region's x axis (centre first, then outwards) that no other resting object overlaps.
std::optional<Pose> resting_pose(const ActionContext& context, int object, int region);

/// Ports: `object` (held by the robot), `region`. Applies to a robot holding something. Valid
/// parameters: each held object with each region (not a room) whose resting spot is within the
/// holding hand's reach. Moves the arm there; expectation: placed(object, region, resting pose).
class Place : public ClonableAction<Place> {
 public:
  explicit Place(std::shared_ptr<MotionPlanner> planner) : planner_(std::move(planner)) {}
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
  std::string problem(const ActionContext& context, int object, int region) const;
  std::shared_ptr<MotionPlanner> planner_;
  TrajectoryFollower follower_;
  std::optional<Pose> resting_;  ///< where the object goes, decided at start
};

}  // namespace selfsim::actions
