// Headings that hide what the robot holds: from where the watchers stand, not from the scene's
// layout (docs/actions.md, "Concealing headings").
#pragma once

#include <vector>

#include "engine/action/action.hpp"

namespace selfsim::actions {

/// The headings (radians, wrapped) at which the acting robot, standing at (`x`, `y`) with its
/// arms as they are now, keeps each object it holds that the search's `Concealment` service
/// names away from that object's watchers: for each watcher, the heading that puts the holding
/// hand straight beyond the robot's body from that watcher (the hand on the far side); with two
/// or more watchers, also the heading that points the hand at the middle of the widest angle
/// between the watchers' bearings (as far from every one of them as the hand can be). In that
/// order, object by object, duplicates within 1 degree left out. Empty without the service, or
/// when the robot holds nothing it names.
std::vector<double> concealing_headings(const ActionQuery& query, double x, double y);

/// A concealing heading and whom it turns the hand away from: a watcher's agent index, or -1 for
/// the heading between the watchers.
struct ConcealingHeading {
  double heading = 0;
  int watcher = -1;
};

/// The same headings, in the same order, each with whom it hides the hand from.
std::vector<ConcealingHeading> concealing_headings_from(const ActionQuery& query, double x,
                                                        double y);

}  // namespace selfsim::actions
