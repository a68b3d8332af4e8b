// Concealing headings: the hand that holds a secret turned away from who must not see it.
#include "actions/conceal.hpp"

#include <algorithm>
#include <cmath>

#include "actions/follow.hpp"
#include "planners/concealment.hpp"

namespace selfsim::actions {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSameHeading = kPi / 180;  // headings within a degree are one
constexpr double kHandAtCentre = 0.01;      // m: a hand this near the base axis has no side

void add_heading(double heading, int watcher, std::vector<ConcealingHeading>& headings) {
  heading = wrap_angle(heading);
  for (const ConcealingHeading& known : headings) {
    if (std::abs(wrap_angle(known.heading - heading)) < kSameHeading) return;
  }
  headings.push_back(ConcealingHeading{heading, watcher});
}

// The direction (radians) in the middle of the widest angle between `bearings` (two or more).
double widest_gap_middle(std::vector<double> bearings) {
  for (double& b : bearings) b = wrap_angle(b);
  std::sort(bearings.begin(), bearings.end());
  double widest = -1, middle = 0;
  for (std::size_t k = 0; k < bearings.size(); ++k) {
    const double from = bearings[k];
    const double to = k + 1 < bearings.size() ? bearings[k + 1] : bearings.front() + 2 * kPi;
    if (to - from > widest + 1e-9) {  // ties: the first gap counter-clockwise from -pi
      widest = to - from;
      middle = from + (to - from) / 2;
    }
  }
  return middle;
}

}  // namespace

std::vector<double> concealing_headings(const ActionQuery& query, double x, double y) {
  std::vector<double> headings;
  for (const ConcealingHeading& h : concealing_headings_from(query, x, y)) {
    headings.push_back(h.heading);
  }
  return headings;
}

std::vector<ConcealingHeading> concealing_headings_from(const ActionQuery& query, double x,
                                                        double y) {
  std::vector<ConcealingHeading> headings;
  const Concealment* concealment =
      query.services != nullptr ? query.services->find<Concealment>() : nullptr;
  if (concealment == nullptr) return headings;
  const WorldState& world = *query.world;
  const AgentState& me = world.agents[query.agent];
  for (const Concealment::Secret& secret : concealment->secrets) {
    if (secret.object < 0 || secret.object >= static_cast<int>(world.objects.size())) continue;
    const ObjectState& object = world.objects[secret.object];
    if (object.holder != query.agent || object.hand < 0) continue;
    // Where the hand is beside the body, as a bearing in the robot's own frame.
    const Vec3 hand = grasp_point(query, object.hand);
    const double dx = hand.x() - me.base.x, dy = hand.y() - me.base.y;
    if (std::hypot(dx, dy) < kHandAtCentre) continue;
    const double hand_side = wrap_angle(std::atan2(dy, dx) - me.base.yaw);
    std::vector<double> bearings;
    for (int watcher : secret.watchers) {
      if (watcher == query.agent || watcher < 0 ||
          watcher >= static_cast<int>(world.agents.size()) || !world.agents[watcher].present) {
        continue;
      }
      const Pose2& at = world.agents[watcher].base;
      const double bearing = std::atan2(at.y - y, at.x - x);
      bearings.push_back(bearing);
      add_heading(bearing + kPi - hand_side, watcher,
                  headings);  // the hand straight beyond the body
    }
    if (bearings.size() >= 2) add_heading(widest_gap_middle(bearings) - hand_side, -1, headings);
  }
  return headings;
}

}  // namespace selfsim::actions
