// Where a person stands in the tree of regions: one look-up for the goals, the minds and the
// observer mode's replay.
#pragma once

#include "engine/model/scene.hpp"

namespace selfsim {

/// The most specific region whose floor holds (x, y), whatever the region's height: the room a
/// person standing there is in (the deepest in the region tree; of two as deep, the first).
/// -1 when no region holds it.
int floor_region(const SceneModel& scene, double x, double y);

/// Is region `inner` region `outer`, or inside it? (-1, no region, is inside none.)
bool region_within(const SceneModel& scene, int inner, int outer);

}  // namespace selfsim
