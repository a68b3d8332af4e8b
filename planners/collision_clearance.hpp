// Clearance proofs for base motions: how far a robot whose joints are fixed may move from a base
// pose, along a straight edge, with every pose on the way certainly free of the boxes around what
// it may touch, so that most states of a base motion need no exact test (docs/motion.md,
// "Clearance proofs").
#pragma once

#include <vector>

#include "engine/model/geometry.hpp"

namespace selfsim {

/// A box: where it is and its half extents.
struct PlacedBox {
  Pose pose = Pose::Identity();
  Vec3 half = Vec3::Zero();
};

/// Proves base poses of a robot with fixed joints free of a world of boxes. A base motion moves
/// the robot in the plane: a point at horizontal distance rho from the base axis moves by at most
/// the translation plus rho times the turn (radians, the short way round), and its height not at
/// all. So a shape whose heights and a box's are apart never meets it; and a shape apart from a box
/// by g along a direction n fixed in the world (one of the box's face normals), or by g in every
/// direction, stays apart while the translation's part along n (or all of it) plus rho times the
/// turn (times n's horizontal part) stays below g. Poses proven so are truly free: an exact test
/// would find them free too, so a proof changes no answer, it only spares the test.
class BaseClearance {
 public:
  /// What a proof keeps back from every gap (m): against rounding, and against an exact test
  /// that calls two shapes touching a hair before they do.
  static constexpr double kCertainty = 1e-4;

  /// Adds a box around something the robot may touch.
  void add_world(const PlacedBox& box);
  /// Forgets the robot's shapes, to describe it with other joint values.
  void clear_robot();
  /// Adds a shape of the robot with its joints fixed: a box in the base frame that holds the
  /// shape (as grown for the world), the radius of the ball about the box's centre that holds
  /// the grown shape itself, and whether the grown shape lies in the cylinder about the box's z
  /// axis with the box's x and z half extents as radius and half length (box_overlap's is_round).
  void add_robot(const PlacedBox& box, double reach, bool round);

  /// An upright box around the robot at `base`, whatever its heading: it holds every ball.
  Aabb bound(const Pose2& base) const;
  /// The farthest a point of the robot is from the base axis (m).
  double lever() const { return lever_; }

  /// Starts proofs along a straight edge whose poses are `step` apart (x, y, and the turn).
  void begin_edge(const Vec3& step) const;
  /// How many steps of the edge the robot at `base`, the edge's pose `index`, may make forward or
  /// back with every pose on the way proven free; at most `enough` is worked out. Below 0 when
  /// the robot at `base` itself is not proven free (it may touch: an exact test decides). A
  /// proof of a shape-box pair made at another pose of the edge serves for what is left of it.
  double free_steps(const Pose2& base, int index, double enough) const;

 private:
  struct World {
    PlacedBox box;
    Aabb around;
    Vec3 flat = Vec3::Zero();  // the horizontal length of each face normal
  };
  struct Shape {
    PlacedBox box;
    double reach = 0;
    double lever = 0;  // how far its points are from the base axis at most
    bool round = false;
  };
  // A shape and a box at heights that meet, and its last proof: made at pose `index` of the
  // edge `edge`, free for `steps` steps.
  struct Pair {
    int shape = 0, world = 0;
    long long edge = -1;
    int index = 0;
    double steps = 0;
  };
  void pair_up() const;
  // The pair's proof at the pose `lift`: how many steps of step_ (below 0: none), worked out
  // only as far as `best` when the cheap test alone proves that far.
  double pair_steps(const Pair& pair, const Pose& lift, double best) const;

  std::vector<World> world_;
  std::vector<Shape> shapes_;
  Vec3 bound_half_ = Vec3::Zero();
  double bound_z_ = 0;
  double lever_ = 0;
  double z_low_ = 1e300, z_high_ = -1e300;  // of the balls
  mutable std::vector<Pair> pairs_;         // by world box
  mutable std::vector<int> first_pair_;     // of each world box, and their number
  mutable bool paired_ = false;
  mutable Vec3 step_ = Vec3::Zero();             // of the edge of begin_edge, its turn >= 0
  mutable long long edge_ = 0;                   // how many edges were begun
  mutable int tightest_ = 0;                     // the pair that bounded the last answer
  mutable std::vector<Eigen::Matrix3d> placed_;  // each shape's turn at the pose, once needed
  mutable std::vector<char> is_placed_;
};

}  // namespace selfsim
