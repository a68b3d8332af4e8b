// Sample points on shapes' surfaces: where perception casts its sight lines.
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/sight/sight_world.hpp"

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

// Sample k (k >= 0) of `shape` in its own frame: the same for every pose of the shape.
Vec3 local_sample(const Shape& shape, int k) {
  const Vec3& u = sample_direction(k);
  return u * (kSurfaceInset * surface_distance(shape, u));
}

// The local samples of the shapes this thread has placed lately, by their dimensions (a
// scene has few distinct ones: each link, object and body part keeps its shape). Holds only
// what local_sample gives for those dimensions, so the points are the same bits either way.
struct LocalSamples {
  ShapeKind kind;
  double size[3], radius, length;
  Vec3 offsets[kObjectSurfacePoints];
};

bool same_dimensions(const LocalSamples& entry, const Shape& shape) {
  return entry.kind == shape.kind && same_bits(entry.size, shape.size.data(), 3) &&
         same_bits(&entry.radius, &shape.radius, 1) && same_bits(&entry.length, &shape.length, 1);
}

}  // namespace

const Vec3* local_samples(const Shape& shape) {
  constexpr std::size_t kKept = 32;
  thread_local std::vector<LocalSamples> kept;
  if (kept.capacity() < kKept) kept.reserve(kKept);  // no entry ever moves
  for (const LocalSamples& entry : kept) {
    if (same_dimensions(entry, shape)) return entry.offsets;
  }
  if (kept.size() >= kKept) kept.clear();
  LocalSamples& entry = kept.emplace_back();
  entry.kind = shape.kind;
  for (int axis = 0; axis < 3; ++axis) entry.size[axis] = shape.size[axis];
  entry.radius = shape.radius;
  entry.length = shape.length;
  for (int k = 0; k < kObjectSurfacePoints; ++k) entry.offsets[k] = local_sample(shape, k);
  return entry.offsets;
}

Vec3 sample_point(const PlacedShape& shape, int k) {
  if (k < 0) return shape.pose.translation();
  const Vec3 local = local_sample(shape.shape, k);
  return shape.pose * local;
}

}  // namespace selfsim
