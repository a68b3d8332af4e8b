// Poses, primitives and their bounding boxes.
#include "engine/model/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "engine/model/mesh.hpp"

namespace selfsim {

Pose to_pose(const Pose2& planar, double z) {
  Pose pose = Pose::Identity();
  pose.translation() = Vec3(planar.x, planar.y, z);
  pose.linear() = Eigen::AngleAxisd(planar.yaw, Vec3::UnitZ()).toRotationMatrix();
  return pose;
}

const char* shape_kind_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kBox:
      return "box";
    case ShapeKind::kCylinder:
      return "cylinder";
    case ShapeKind::kSphere:
      return "sphere";
    case ShapeKind::kCapsule:
      return "capsule";
    case ShapeKind::kMesh:
      return "mesh";
  }
  return "?";
}

Shape Shape::box(double sx, double sy, double sz) {
  Shape s;
  s.kind = ShapeKind::kBox;
  s.size = Vec3(sx, sy, sz);
  return s;
}
Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.kind = ShapeKind::kCylinder;
  s.radius = radius;
  s.length = length;
  return s;
}
Shape Shape::sphere(double radius) {
  Shape s;
  s.kind = ShapeKind::kSphere;
  s.radius = radius;
  return s;
}
Shape Shape::capsule(double radius, double length) {
  Shape s;
  s.kind = ShapeKind::kCapsule;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::triangles(std::shared_ptr<const TriangleMesh> mesh) {
  Shape s;
  s.kind = ShapeKind::kMesh;
  s.size = 2 * mesh->half_extents;
  s.mesh = std::move(mesh);
  return s;
}

void Aabb::extend(const Aabb& other) {
  min = min.cwiseMin(other.min);
  max = max.cwiseMax(other.max);
}

bool Aabb::contains(const Vec3& point) const {
  return (point.array() >= min.array()).all() && (point.array() <= max.array()).all();
}

Aabb bounding_box(const PlacedShape& placed) {
  const Shape& s = placed.shape;
  const Eigen::Matrix3d& r = placed.pose.linear();
  Vec3 half = Vec3::Zero();
  switch (s.kind) {
    case ShapeKind::kBox:
    case ShapeKind::kMesh:  // the box around its bounding box
      half = r.cwiseAbs() * (s.size / 2);
      break;
    case ShapeKind::kSphere:
      half = Vec3::Constant(s.radius);
      break;
    case ShapeKind::kCylinder: {
      // Exact box of a disc pair: axis extent plus the radius across the axis.
      const Vec3 axis = r.col(2);
      const Vec3 across = (Vec3::Ones() - axis.cwiseProduct(axis)).cwiseMax(0).cwiseSqrt();
      half = axis.cwiseAbs() * (s.length / 2) + across * s.radius;
      break;
    }
    case ShapeKind::kCapsule:
      half = r.col(2).cwiseAbs() * (s.length / 2) + Vec3::Constant(s.radius);
      break;
  }
  Aabb box;
  box.min = placed.pose.translation() - half;
  box.max = placed.pose.translation() + half;
  return box;
}

bool contains(const PlacedShape& placed, const Vec3& point) {
  const Vec3 local = placed.pose.inverse() * point;
  const Shape& s = placed.shape;
  switch (s.kind) {
    case ShapeKind::kBox:
    case ShapeKind::kMesh:  // meshes are robot links, never regions or objects: their box
      return (local.cwiseAbs().array() <= (s.size / 2).array()).all();
    case ShapeKind::kSphere:
      return local.norm() <= s.radius;
    case ShapeKind::kCylinder:
      return std::abs(local.z()) <= s.length / 2 && local.head<2>().norm() <= s.radius;
    case ShapeKind::kCapsule: {
      const double z = std::clamp(local.z(), -s.length / 2, s.length / 2);
      return (local - Vec3(0, 0, z)).norm() <= s.radius;
    }
  }
  return false;
}

double wrap_angle(double radians) {
  double wrapped = std::remainder(radians, 2 * M_PI);
  if (wrapped <= -M_PI) wrapped += 2 * M_PI;
  return wrapped;
}

double bounding_radius(const Shape& shape) {
  switch (shape.kind) {
    case ShapeKind::kBox:
    case ShapeKind::kMesh:  // the ball around its bounding box (centred on the origin)
      return shape.size.norm() / 2;
    case ShapeKind::kCylinder:
      // sqrt, not hypot: the sight index computes this for every shape of every frame.
      return std::sqrt(shape.radius * shape.radius + shape.length * shape.length / 4);
    case ShapeKind::kSphere:
      return shape.radius;
    case ShapeKind::kCapsule:
      return shape.length / 2 + shape.radius;
  }
  return 0;
}

double half_height(const Shape& shape) {
  switch (shape.kind) {
    case ShapeKind::kBox:
    case ShapeKind::kMesh:
      return shape.size.z() / 2;
    case ShapeKind::kCylinder:
      return shape.length / 2;
    case ShapeKind::kSphere:
      return shape.radius;
    case ShapeKind::kCapsule:
      return shape.length / 2 + shape.radius;
  }
  return 0;
}

}  // namespace selfsim
