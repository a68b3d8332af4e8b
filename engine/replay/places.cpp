// Where people stand, put things and walk to in the observer mode: places, drops, doors' sides.
#include "engine/replay/places.hpp"

#include <algorithm>
#include <cmath>

namespace selfsim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSpacing = 0.8;   // between neighbours on a ring of places (m)
constexpr double kReach = 0.45;    // how close someone stands to what it reaches for (m)
constexpr double kPastDoor = 0.8;  // how far past a door someone stands outside it (m)
constexpr double kGridStep = 0.5;  // the spacing of the other places tried in a region (m)
constexpr int kMostPlaces = 400;   // of those, the nearest kept

}  // namespace

Eigen::Vector2d planar_half_extents(const Region& region) {
  if (region.shape.kind == ShapeKind::kBox) return region.shape.size.head<2>() / 2;
  return Eigen::Vector2d(region.shape.radius, region.shape.radius);
}

Eigen::Vector2d centre_of(const Region& region) { return region.pose.translation().head<2>(); }

std::vector<Eigen::Vector2d> points_round(const Eigen::Vector2d& target,
                                          const Eigen::Vector2d& from, double distance) {
  Eigen::Vector2d toward = from - target;
  const double first = toward.squaredNorm() > 1e-12 ? std::atan2(toward.y(), toward.x()) : -kPi / 2;
  std::vector<Eigen::Vector2d> points;
  for (const int eighths : {0, 1, -1, 2, -2, 3, -3, 4}) {
    const double angle = first + eighths * kPi / 4;
    points.push_back(target + distance * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return points;
}

std::vector<Eigen::Vector2d> standing_places(const SceneModel& scene, int region, int agent) {
  const Region& r = scene.regions[region];
  const Eigen::Vector2d centre = centre_of(r);
  const Eigen::Vector2d half = planar_half_extents(r);
  if (half.minCoeff() < 0.6)
    return points_round(centre, centre + Eigen::Vector2d(0, -1), kReach + half.minCoeff());
  // One place per agent of the scene on a ring: far enough out for neighbours to stand
  // kSpacing apart, but inside the walls.
  const int places = std::max<int>(4, static_cast<int>(scene.agents.size()));
  const double wanted = places * kSpacing / (2 * kPi);
  const double radius = std::min(std::max(0.6 * half.minCoeff(), wanted), half.minCoeff() - 0.5);
  const double angle = -kPi / 2 + 2 * kPi * agent / places;
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d own = centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  if (floor_region(scene, own) == region) out.push_back(own);
  // Then the region's own floor, nearest that place first (a grid, so the same in every run).
  std::vector<std::pair<double, Eigen::Vector2d>> grid;
  const int nx = static_cast<int>(std::floor(half.x() / kGridStep));
  const int ny = static_cast<int>(std::floor(half.y() / kGridStep));
  for (int i = -nx; i <= nx; ++i) {
    for (int j = -ny; j <= ny; ++j) {
      const Vec3 local(i * kGridStep, j * kGridStep, 0);
      const Eigen::Vector2d point = (r.pose * local).head<2>();
      if (floor_region(scene, point) != region) continue;
      grid.push_back({(point - own).squaredNorm(), point});
    }
  }
  std::stable_sort(grid.begin(), grid.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t k = 0; k < grid.size() && out.size() < kMostPlaces; ++k)
    out.push_back(grid[k].second);
  return out;
}

Vec3 drop_point(const SceneModel& scene, int region, int object) {
  const Region& r = scene.regions[region];
  const int count = static_cast<int>(scene.objects.size());
  const double spacing = std::min(0.15, 2 * planar_half_extents(r).x() / (count + 1));
  Vec3 point = r.pose.translation();
  point.x() += (object - (count - 1) / 2.0) * spacing;
  return point;
}

Eigen::Vector2d door_side(const Door& door, const Eigen::Vector2d& from) {
  const double side = (from - door.at).dot(door.outward) >= 0 ? 1.0 : -1.0;
  return door.at + side * 0.7 * door.outward;
}

Eigen::Vector2d outside_door(const SceneModel& scene, int region, const Eigen::Vector2d& from) {
  const Door* nearest = nullptr;
  for (const Door& door : scene.doors) {
    if (door.region != region) continue;
    if (nearest == nullptr || (door.at - from).squaredNorm() < (nearest->at - from).squaredNorm())
      nearest = &door;
  }
  if (nearest != nullptr) return nearest->at + kPastDoor * nearest->outward;
  const Region& r = scene.regions[region];
  const Eigen::Vector2d centre = centre_of(r);
  const Eigen::Vector2d half = planar_half_extents(r);
  const Eigen::Vector2d relative = from - centre;
  const double side_x = half.x() > 0 ? relative.x() / half.x() : 0;
  const double side_y = half.y() > 0 ? relative.y() / half.y() : 0;
  if (std::abs(side_x) >= std::abs(side_y))
    return {centre.x() + std::copysign(half.x() + kPastDoor, side_x), centre.y()};
  return {centre.x(), centre.y() + std::copysign(half.y() + kPastDoor, side_y)};
}

double heading(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return d.squaredNorm() > 1e-12 ? std::atan2(d.y(), d.x()) : 0.0;
}

}  // namespace selfsim
