// Geometry shared by everything: poses, primitive shapes, and shapes placed in the world.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>

namespace selfsim {

using Vec3 = Eigen::Vector3d;
using Pose = Eigen::Isometry3d;  ///< world-from-local rigid transform

/// A planar pose: position on the floor and heading (radians, counter-clockwise from +x).
struct Pose2 {
  double x = 0;
  double y = 0;
  double yaw = 0;
  bool operator==(const Pose2& other) const {
    return x == other.x && y == other.y && yaw == other.yaw;
  }
};

/// The 3-D pose of a planar pose lifted to height z.
Pose to_pose(const Pose2& planar, double z = 0);

/// The kinds of shape; cylinders and capsules have their axis along local z. A mesh is a robot
/// link's triangles (engine/model/mesh.hpp), centred on its bounding box.
enum class ShapeKind { kBox, kCylinder, kSphere, kCapsule, kMesh };

struct TriangleMesh;

/// Name of a shape kind as written in scene files ("box", "cylinder", "sphere", "capsule") and
/// traces ("mesh").
const char* shape_kind_name(ShapeKind kind);

/// A primitive (or a mesh) in its own frame, centred at the origin.
struct Shape {
  ShapeKind kind = ShapeKind::kBox;
  Vec3 size = Vec3::Zero();  ///< box: full extents along x, y, z; mesh: its bounding box's
  double radius = 0;         ///< cylinder, sphere, capsule
  double length = 0;         ///< cylinder, capsule: length of the axis (capsule: without caps)
  /// Mesh: the triangles, shared by every copy of the shape (never copied per frame).
  std::shared_ptr<const TriangleMesh> mesh;

  static Shape box(double sx, double sy, double sz);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);
  static Shape capsule(double radius, double length);
  /// A mesh shape: `mesh`'s triangles, whose bounding box is centred on the origin.
  static Shape triangles(std::shared_ptr<const TriangleMesh> mesh);
};

/// Radius of the smallest ball about a shape's origin that contains the shape.
double bounding_radius(const Shape& shape);

/// Half the extent of a shape along its local z: how far an upright shape's centre sits above
/// what it rests on.
double half_height(const Shape& shape);

/// Who a placed shape belongs to: a static body, a movable object or a link of an agent.
struct ShapeOwner {
  enum class Kind : std::uint8_t { kStatic, kObject, kAgent };
  Kind kind = Kind::kStatic;
  int index = 0;  ///< index into the scene's static bodies, objects or agents
  int part = 0;   ///< for agents: link index (robot) or body part (human: 0 torso, 1 head)
  bool operator==(const ShapeOwner& other) const {
    return kind == other.kind && index == other.index && part == other.part;
  }
};

/// A primitive placed in the world.
struct PlacedShape {
  Shape shape;
  Pose pose = Pose::Identity();  ///< world from shape
  ShapeOwner owner;
};

/// Axis-aligned bounding box of a placed shape.
struct Aabb {
  Vec3 min = Vec3::Constant(1e300);
  Vec3 max = Vec3::Constant(-1e300);
  void extend(const Aabb& other);
  bool contains(const Vec3& point) const;
};
Aabb bounding_box(const PlacedShape& placed);

/// Is `point` (world) inside the placed shape?
bool contains(const PlacedShape& placed, const Vec3& point);

/// Wraps an angle into (-pi, pi].
double wrap_angle(double radians);

}  // namespace selfsim
