// A cheap, conservative rejection test for collision checks: oriented boxes around shapes, and a
// separating-axis test that says only when two of them are certainly apart.
#pragma once

#include "engine/model/geometry.hpp"

namespace selfsim {

/// Half extents of the smallest box, centred on the shape's origin and aligned with its axes,
/// that holds the shape grown by `padding` (the frame FCL's primitives are centred in: a box's
/// own, a cylinder's or capsule's axis along z, a sphere's centre).
Vec3 bounding_half_extents(const Shape& shape, double padding);

/// Whether the shape grown by any padding lies in the cylinder about its own z axis whose radius
/// and half length are the x and z of its bounding_half_extents: cylinders, capsules, spheres.
inline bool is_round(const Shape& shape) {
  return shape.kind == ShapeKind::kCylinder || shape.kind == ShapeKind::kCapsule ||
         shape.kind == ShapeKind::kSphere;
}

/// Radius of the smallest ball about the shape's origin that holds the shape grown by `padding`
/// as a collision world grows it (make_geometry; a mesh by its margin). A box's or a cylinder's
/// padded corners reach farther than bounding_radius + padding, a box's by up to
/// (sqrt(3) - 1) x padding.
double padded_bounding_radius(const Shape& shape, double padding);

/// True only when the box of half extents `half_a` placed at `a` and the one of `half_b` at `b`
/// are apart by more than `margin` along one of the 15 separating axes of two boxes (their
/// faces' normals and the cross products of their edges). False means "maybe touching": the
/// caller then runs the exact test. Near-parallel edges make the test more cautious, never less.
bool boxes_apart(const Pose& a, const Vec3& half_a, const Pose& b, const Vec3& half_b,
                 double margin = 1e-6);

/// The Euclidean distance between two axis-aligned boxes (0 when they overlap or touch).
inline double box_distance(const Aabb& a, const Aabb& b) {
  const Vec3 gap = (a.min - b.max).cwiseMax(b.min - a.max).cwiseMax(0.0);
  return gap.norm();
}

/// The axis-aligned box around the box of half extents `half` placed at `pose`.
inline Aabb box_around(const Pose& pose, const Vec3& half) {
  const Vec3 reach = pose.linear().cwiseAbs() * half;
  return Aabb{pose.translation() - reach, pose.translation() + reach};
}

/// Do two axis-aligned boxes overlap (touching counts)?
inline bool overlaps(const Aabb& a, const Aabb& b) {
  return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
}

}  // namespace selfsim
