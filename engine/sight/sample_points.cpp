// Where perception samples a shape: its centre and points just inside its surface.
#include "engine/sight/sample_points.hpp"

#include <algorithm>
#include <cmath>

namespace selfsim {

namespace {

// Surface samples sit this fraction of the way out from the centre, just inside the surface,
// so that an object resting on a table is not decided by a line ending exactly on the table.
constexpr double kSurfaceInset = 0.95;

// Directions from a shape's centre to its surface samples: the six local axes, then the eight
// diagonals of a cube.
const Vec3& sample_direction(int k) {
  static const double d = 1 / std::sqrt(3.0);
  static const Vec3 directions[14] = {
      Vec3(1, 0, 0),  Vec3(-1, 0, 0),  Vec3(0, 1, 0),   Vec3(0, -1, 0),  Vec3(0, 0, 1),
      Vec3(0, 0, -1), Vec3(d, d, d),   Vec3(-d, d, d),  Vec3(d, -d, d),  Vec3(-d, -d, d),
      Vec3(d, d, -d), Vec3(-d, d, -d), Vec3(d, -d, -d), Vec3(-d, -d, -d)};
  return directions[k];
}

// How far from the centre the surface is along the unit local direction `u`.
double surface_distance(const Shape& shape, const Vec3& u) {
  constexpr double kHuge = 1e300;
  const double across = std::sqrt(u.x() * u.x() + u.y() * u.y());
  const double half_length = shape.length / 2;
  switch (shape.kind) {
    case ShapeKind::kBox:
    case ShapeKind::kMesh: {  // as its bounding box
      double distance = kHuge;
      for (int axis = 0; axis < 3; ++axis) {
        if (u[axis] != 0) distance = std::min(distance, shape.size[axis] / 2 / std::abs(u[axis]));
      }
      return distance;
    }
    case ShapeKind::kSphere:
      return shape.radius;
    case ShapeKind::kCylinder:
      return std::min(across > 0 ? shape.radius / across : kHuge,
                      u.z() != 0 ? half_length / std::abs(u.z()) : kHuge);
    case ShapeKind::kCapsule: {
      if (across > 0 && std::abs(u.z()) * shape.radius / across <= half_length) {
        return shape.radius / across;
      }
      // On a cap: |s u - (0, 0, +-h)| = r, the far root.
      const double along = half_length * std::abs(u.z());
      return along +
             std::sqrt(along * along - half_length * half_length + shape.radius * shape.radius);
    }
  }
  return 0;
}

}  // namespace

Vec3 sample_point(const PlacedShape& shape, int k) {
  if (k < 0) return shape.pose.translation();
  const Vec3& u = sample_direction(k);
  return shape.pose * (u * (kSurfaceInset * surface_distance(shape.shape, u)));
}

}  // namespace selfsim
