// Where people stand, put things and walk through in the observer mode: spots, drops, doors.
#include "engine/replay/places.hpp"

#include <algorithm>
#include <cmath>

namespace selfsim {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

// Half extents of a region on the floor.
Eigen::Vector2d planar_half_extents(const Region& region) {
  if (region.shape.kind == ShapeKind::kBox) return region.shape.size.head<2>() / 2;
  return Eigen::Vector2d(region.shape.radius, region.shape.radius);
}

Eigen::Vector2d centre_of(const Region& region) { return region.pose.translation().head<2>(); }

// Where an agent stands in a region: on a ring around its centre, one place per agent.
Eigen::Vector2d standing_spot(const SceneModel& scene, int region, int agent) {
  const Region& r = scene.regions[region];
  const double radius = 0.6 * planar_half_extents(r).minCoeff();
  const int places = std::max<int>(4, static_cast<int>(scene.agents.size()));
  const double angle = -kPi / 2 + 2 * kPi * agent / places;
  return centre_of(r) + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

// Where an object is put in a region: at its centre, objects side by side.
Vec3 drop_point(const SceneModel& scene, int region, int object) {
  const Region& r = scene.regions[region];
  const int count = static_cast<int>(scene.objects.size());
  const double spacing = std::min(0.15, 2 * planar_half_extents(r).x() / (count + 1));
  Vec3 point = r.pose.translation();
  point.x() += (object - (count - 1) / 2.0) * spacing;
  return point;
}

// The door of a region for an agent at `from`: just outside the middle part of the region's
// side that faces `from`. Agents walk in and out through it, not across the corners of others.
Eigen::Vector2d door_point(const SceneModel& scene, int region, const Eigen::Vector2d& from) {
  const Region& r = scene.regions[region];
  const Eigen::Vector2d centre = centre_of(r);
  const Eigen::Vector2d half = planar_half_extents(r);
  const Eigen::Vector2d relative = from - centre;
  const auto clamp_side = [](double value, double middle, double half_extent) {
    const double margin = std::max(0.0, half_extent - 1.0);
    return std::clamp(value, middle - margin, middle + margin);
  };
  const double side_x = half.x() > 0 ? relative.x() / half.x() : 0;
  const double side_y = half.y() > 0 ? relative.y() / half.y() : 0;
  constexpr double kOutside = 0.6;
  if (std::abs(side_x) >= std::abs(side_y)) {
    return {centre.x() + std::copysign(half.x() + kOutside, side_x),
            clamp_side(from.y(), centre.y(), half.y())};
  }
  return {clamp_side(from.x(), centre.x(), half.x()),
          centre.y() + std::copysign(half.y() + kOutside, side_y)};
}

double heading(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return d.squaredNorm() > 1e-12 ? std::atan2(d.y(), d.x()) : 0.0;
}

}  // namespace selfsim
