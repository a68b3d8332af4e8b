// Where people stand, put things and walk through in the observer mode: spots, drops, doors.
#pragma once

#include <Eigen/Core>

#include "engine/model/scene.hpp"

namespace selfsim {

/// Half extents of a region on the floor.
Eigen::Vector2d planar_half_extents(const Region& region);

/// The centre of a region on the floor.
Eigen::Vector2d centre_of(const Region& region);

/// Where an agent stands in a region: on a ring around its centre, one place per agent.
Eigen::Vector2d standing_spot(const SceneModel& scene, int region, int agent);

/// Where an object is put in a region: at its centre, objects side by side.
Vec3 drop_point(const SceneModel& scene, int region, int object);

/// The door of a region for an agent at `from`: just outside the middle part of the region's
/// side that faces `from`. Agents walk in and out through it, not across the corners of others.
Eigen::Vector2d door_point(const SceneModel& scene, int region, const Eigen::Vector2d& from);

/// The heading from `from` to `to` (0 when they coincide).
double heading(const Eigen::Vector2d& from, const Eigen::Vector2d& to);

}  // namespace selfsim
