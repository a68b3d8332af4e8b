// Oriented-box rejection before exact collision tests (the separating-axis theorem for boxes).
#include "planners/box_overlap.hpp"

#include <cmath>

namespace selfsim {

Vec3 bounding_half_extents(const Shape& shape, double padding) {
  switch (shape.kind) {
    case ShapeKind::kBox:
    case ShapeKind::kMesh:  // as its bounding box
      return shape.size / 2 + Vec3::Constant(padding);
    case ShapeKind::kCylinder: {
      const double r = shape.radius + padding;
      return Vec3(r, r, shape.length / 2 + padding);
    }
    case ShapeKind::kSphere:
      return Vec3::Constant(shape.radius + padding);
    case ShapeKind::kCapsule: {
      const double r = shape.radius + padding;
      return Vec3(r, r, shape.length / 2 + r);
    }
  }
  return Vec3::Zero();
}

double padded_bounding_radius(const Shape& shape, double padding) {
  switch (shape.kind) {
    case ShapeKind::kBox:
      return (shape.size / 2 + Vec3::Constant(padding)).norm();
    case ShapeKind::kCylinder:
      return std::hypot(shape.radius + padding, shape.length / 2 + padding);
    case ShapeKind::kSphere:
    case ShapeKind::kCapsule:  // its radius grown, its axis not
    case ShapeKind::kMesh:     // what comes within the margin of its bounding box's ball
      return bounding_radius(shape) + padding;
  }
  return 0;
}

bool boxes_apart(const Pose& a, const Vec3& half_a, const Pose& b, const Vec3& half_b,
                 double margin) {
  // Work in a's frame: r holds b's axes, t the offset of b's centre.
  constexpr double kParallel = 1e-9;  // keeps the cross-product axes of parallel edges cautious
  const Eigen::Matrix3d r = a.linear().transpose() * b.linear();
  const Vec3 t = a.linear().transpose() * (b.translation() - a.translation());
  const Eigen::Matrix3d abs_r = r.cwiseAbs().array() + kParallel;
  for (int i = 0; i < 3; ++i) {  // a's face normals
    if (std::abs(t[i]) > half_a[i] + abs_r.row(i).dot(half_b) + margin) return true;
  }
  for (int j = 0; j < 3; ++j) {  // b's face normals
    if (std::abs(t.dot(r.col(j))) > abs_r.col(j).dot(half_a) + half_b[j] + margin) return true;
  }
  for (int i = 0; i < 3; ++i) {  // a's edge i crossed with b's edge j
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double extent_a = half_a[i1] * abs_r(i2, j) + half_a[i2] * abs_r(i1, j);
      const double extent_b = half_b[j1] * abs_r(i, j2) + half_b[j2] * abs_r(i, j1);
      if (std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j)) > extent_a + extent_b + margin) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace selfsim
