// place: put a held object down in a region within reach (an OMPL arm motion there).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "actions/motion_action.hpp"

namespace selfsim::actions {

/// Where `object` would rest in `region`: upright on the region's floor, at the first spot along
/// the region's x axis (centre first, then outwards) that no other resting object overlaps. When
/// the acting robot holds the object and that spot is beyond its arm's reach (beyond_reach), the
/// free spot of the region's whole floor (a grid of the same steps along both axes) nearest to
/// the arm instead, if the arm reaches it: a deep region is filled from the side it is reached.
std::optional<Pose> resting_pose(const ActionQuery& query, int object, int region);

/// Ports: `object` (held by the robot), `region`. Applies to a robot holding something. Valid
/// parameters: each held object with each region (not a room) whose resting spot is within the
/// holding hand's reach. Moves the arm there; expectation: placed(object, region, resting pose).
class Place : public ClonableAction<Place, MotionAction> {
 public:
  static PortList ports();
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override;
  std::vector<Expectation> expectations(const ActionQuery& query,
                                        const ActionParams& params) const override;

 protected:
  Applicability applicable_to_robot(const ActionQuery& query) const override;
  ActionResult plan(ActionContext& context, const ActionParams& params,
                    MotionPlanner& planner) override;
  void forget() override { resting_.reset(); }

 private:
  std::string problem(const ActionQuery& query, int object, int region) const;
  std::optional<Pose> resting_;  ///< where the object goes, decided at start
};

}  // namespace selfsim::actions
