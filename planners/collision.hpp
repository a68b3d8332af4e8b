// The collision world of one robot in one world state (FCL behind a pimpl): is the robot free at
// a base pose and joint vector, against the scene, the objects, other agents and itself?
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/geometry.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// What a collision world includes and how conservative it is.
struct CollisionOptions {
  /// Every robot shape (and held object) is grown by this much (m): a safety margin that also
  /// covers the motion between two validity checks of a planner (see docs/motion.md).
  double padding = 0.0;
  /// The same for the robot's shapes against each other (self-collision).
  double self_padding = 0.0;
  /// Owners left out of the world for this query: e.g. the object about to be grabbed, or the
  /// table a held object is lifted from. Agents are matched on kind and index (every part).
  std::vector<ShapeOwner> ignored;
  /// Whether objects held by the robot are attached to its hands and checked.
  bool check_held_objects = true;
};

/// One touching pair: a part of the robot and what it touches.
struct Contact {
  ShapeOwner robot_part;    ///< kAgent with part = link, or kObject for a held object
  ShapeOwner other;         ///< anything in the world, or another robot link (self-collision)
  std::string description;  ///< e.g. "link 'left_hand' touches static body 'table'"
};

/// The FCL collision world of robot `agent` in `world`: static bodies, present objects not held
/// by this robot, and other present agents go into a broadphase (DynamicAABBTree); the robot's
/// link shapes and held objects move with the queried state. Self-collision skips adjacent links,
/// RobotModel::allowed_collisions and a held object against its own hand link.
class CollisionWorld {
 public:
  CollisionWorld(std::shared_ptr<const SceneModel> scene, const WorldState& world, int agent,
                 const CollisionOptions& options = {});
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  /// True when the robot at base pose `base` with joints `q` touches nothing.
  bool is_valid(const Pose2& base, const Eigen::VectorXd& q) const;
  /// The first contact found at that state, or nothing when it is free.
  std::optional<Contact> first_contact(const Pose2& base, const Eigen::VectorXd& q) const;
  /// Smallest distance (m) between the robot and the world or its own non-allowed links; <= 0
  /// when touching.
  double min_distance(const Pose2& base, const Eigen::VectorXd& q) const;

  /// Fast path for base motions: fixes the joints (self-collision is then constant and checked
  /// by is_valid at the start), so is_valid_base tests only the world at the base pose.
  void fix_joints(const Eigen::VectorXd& q);
  /// The robot with the joints given to fix_joints at base pose `base`: free of the world?
  bool is_valid_base(const Pose2& base) const;
  /// Largest horizontal distance of any robot shape (and held object) from the base axis, each
  /// as its bounding_radius + padding, with the joints given to fix_joints (for the planner's
  /// distance metric; is_valid_base's broadphase bound holds the padded shapes' true reach).
  double fixed_radius() const;

  /// Base motions along a straight edge whose poses are `step` apart (x, y, and the turn): starts
  /// proving its poses free by the robot's clearance (collision_clearance.hpp), with the joints
  /// given to fix_joints.
  void begin_base_edge(const Vec3& step) const;
  /// How many steps the robot at `base`, the edge's pose `index`, may make either way with every
  /// pose on the way proven free (at most `enough`); below 0 when `base` itself is not proven.
  /// is_valid_base finds every proven pose free: a proof only spares its test.
  double base_free_steps(const Pose2& base, int index, double enough) const;

  /// Fast path for arm motions: only shapes moved by `hand`'s arm joints are checked, the base
  /// stays at `base` and the other joints at `q`.
  void fix_base_for_arm(const Pose2& base, const Eigen::VectorXd& q, int hand);
  /// The robot with joints `q` (whole vector): are the moving shapes free?
  bool is_valid_arm(const Eigen::VectorXd& q) const;
  /// Largest distance of a moving shape's points from the first joint of the arm given to
  /// fix_base_for_arm (a bound on how far a point moves per radian).
  double arm_lever() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A fresh FCL narrow-phase test of two placed primitives, with no broadphase, padding or
/// caching: for independent checks of planned motions.
bool shapes_overlap(const PlacedShape& a, const PlacedShape& b);

}  // namespace selfsim
