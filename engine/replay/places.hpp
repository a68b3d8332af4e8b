// Where people stand, put things and walk to in the observer mode: places, drops, doors' sides.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/model/regions.hpp"
#include "engine/model/scene.hpp"

namespace selfsim {

/// Half extents of a region on the floor.
Eigen::Vector2d planar_half_extents(const Region& region);

/// The centre of a region on the floor.
Eigen::Vector2d centre_of(const Region& region);

/// `floor_region` (engine/model/regions.hpp) of a point on the floor.
inline int floor_region(const SceneModel& scene, const Eigen::Vector2d& point) {
  return floor_region(scene, point.x(), point.y());
}

/// Where agent `agent` stands in a region, best first: its own place on a ring round the
/// region's middle (one place per agent of the scene, at least 0.8 m apart where the region
/// allows), then other points of the region's own floor (not in a room inside it), nearest
/// first. A region too small to stand in (a container) gives the points round it within reach.
std::vector<Eigen::Vector2d> standing_places(const SceneModel& scene, int region, int agent);

/// Points at `distance` round `target`, the one toward `from` first, then round both ways.
std::vector<Eigen::Vector2d> points_round(const Eigen::Vector2d& target,
                                          const Eigen::Vector2d& from, double distance);

/// Where an object is put in a region: at its centre, objects side by side.
Vec3 drop_point(const SceneModel& scene, int region, int object);

/// Where someone stands to open or close a door: in front of it, on the side of `from`.
Eigen::Vector2d door_side(const Door& door, const Eigen::Vector2d& from);

/// Just outside a room, past its door nearest `from` (past the middle of the side facing `from`
/// for a room without doors).
Eigen::Vector2d outside_door(const SceneModel& scene, int region, const Eigen::Vector2d& from);

/// The heading from `from` to `to` (0 when they coincide).
double heading(const Eigen::Vector2d& from, const Eigen::Vector2d& to);

}  // namespace selfsim
