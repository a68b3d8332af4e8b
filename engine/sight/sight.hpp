// Sight lines: is the segment from an eye to a point clear of every shape but the ignored ones?
#pragma once

#include <optional>
#include <vector>

#include "engine/model/geometry.hpp"

namespace selfsim {

/// A query's exclusions: shapes of these owners never block (the target, the observer's head).
struct SightIgnore {
  ShapeOwner owners[4];
  int count = 0;
  /// Whole owner ignored regardless of `part` when `whole_owner` is set for that entry.
  bool whole_owner[4] = {false, false, false, false};
  void add(ShapeOwner owner, bool whole) {
    owners[count] = owner;
    whole_owner[count] = whole;
    ++count;
  }
  bool ignores(const ShapeOwner& owner) const {
    for (int i = 0; i < count; ++i) {
      const ShapeOwner& ignored = owners[i];
      if (ignored.kind == owner.kind && ignored.index == owner.index &&
          (whole_owner[i] || ignored.part == owner.part)) {
        return true;
      }
    }
    return false;
  }
};

/// The shapes that may block lines from one eye to points near one target, gathered once by
/// `SightIndex::gather` so that each such line tests only them. Reuse one bundle for many
/// gathers: it then allocates nothing.
class SightBundle {
 public:
  const Vec3& from() const { return from_; }
  /// How many shapes the bundle's lines are tested against.
  int size() const { return int(candidates_.size()); }

 private:
  friend class SightIndex;
  Vec3 from_ = Vec3::Zero();
  Vec3 centre_ = Vec3::Zero();
  double radius_ = 0;
  /// A shape the bundle's lines are tested against, with what every line's test needs of it
  /// computed once for all of them.
  struct Candidate {
    int shape = 0;        ///< index into the index's prepared shapes
    bool sphere = false;  ///< a sphere: no bounding-box test before the exact one
    Vec3 origin;          ///< `from` in the shape's own frame (spheres: `from` itself)
    Vec3 low;             ///< the shape's widened bounding box, less `from`
    Vec3 high;
  };
  std::vector<Candidate> candidates_;  ///< in test order
};

/// The shapes of an index as one eye sees them: the direction to each one's bounding ball, its
/// angular radius and how near it comes, computed once per eye (`SightIndex::look_from`) so
/// that gathering the bundle of each target seen from that eye asks a few numbers per shape.
class SightFan {
 public:
  const Vec3& eye() const { return eye_; }

 private:
  friend class SightIndex;
  Vec3 eye_ = Vec3::Zero();
  // Per prepared shape: the unit direction to its ball's centre, the cosine and sine of the
  // ball's angular radius, and the distance of its nearest point (an eye inside the ball sees
  // it everywhere: direction 0, cosine -1, sine 0, distance -infinity).
  struct Seen {
    double x, y, z, cos, sin, near;
  };
  std::vector<Seen> shapes_;
};

/// The shapes of one world, prepared for fast segment queries (built once per world and frame).
/// A shape blocks a line when the segment passes through its interior: touching its surface
/// (a grazing line, or a point lying on it) does not block. A mesh blocks a line that crosses
/// one of its triangles (engine/sight/mesh_sight.hpp).
class SightIndex {
 public:
  SightIndex() = default;
  explicit SightIndex(std::vector<PlacedShape> shapes);
  /// Becomes the index of `shapes` (swapped in: `shapes` gets the old ones, for their storage).
  /// With `keep_same`, a shape equal bit for bit to the one at the same place in the old list
  /// keeps what was prepared of it (kept()): the same as preparing it again.
  void assign(std::vector<PlacedShape>& shapes, bool keep_same);
  /// Whether shape `shape` is the same as the previous assign()'s at the same place (kept).
  bool kept(int shape) const { return kept_[shape] != 0; }

  /// True when no non-ignored shape intersects the open segment from `from` to `to`.
  bool line_clear(const Vec3& from, const Vec3& to, const SightIgnore& ignore) const;
  const std::vector<PlacedShape>& shapes() const { return shapes_; }

  /// Gathers into `bundle` the shapes not ignored that may block a segment from `from` to any
  /// point within `radius` of `centre` (perception: one eye, one target shape's sample points).
  void gather(const Vec3& from, const Vec3& centre, double radius, const SightIgnore& ignore,
              SightBundle& bundle) const;
  /// The same bundle as `gather(within.from(), centre, radius, ignore, bundle)` (same shapes, same
  /// order), found among `within`'s shapes only: `within` was gathered with the same `ignore`
  /// for a ball that holds this one (one target's shapes: gather for all, then for each).
  void gather_within(const SightBundle& within, const Vec3& centre, double radius,
                     SightBundle& bundle) const;

  /// Whether shape `shape` (an index into shapes()) may block a segment from `from` to a point
  /// within `radius` of `centre`: the test by which `gather` takes a shape, so false means it
  /// blocks none of those segments.
  bool shape_may_block(int shape, const Vec3& from, const Vec3& centre, double radius) const;

  /// Prepares `fan` for gathers from `eye` (reusing its storage).
  void look_from(const Vec3& eye, SightFan& fan) const;
  /// Gathers from `fan`'s eye: a bundle that holds every shape that may block a segment from
  /// the eye to a point within `radius` of `centre` (so its lines give line_clear's answers),
  /// found by the cone of those segments: a shape is taken when its ball's angular disc meets
  /// the cone's and it comes nearer than the cone's far end, and then its bounding box grown by
  /// `radius` meets the segment to `centre` (as in `gather`). In index order.
  void gather(const SightFan& fan, const Vec3& centre, double radius, const SightIgnore& ignore,
              SightBundle& bundle) const;
  /// The same, among `within`'s shapes only (gathered from `fan` with the same `ignore` for a
  /// ball that holds this one).
  void gather_within(const SightFan& fan, const SightBundle& within, const Vec3& centre,
                     double radius, SightBundle& bundle) const;
  /// The same answer as `line_clear(bundle.from(), to, ignore)` for `to` within the gathered
  /// ball, testing only the bundle's shapes.
  bool line_clear(const SightBundle& bundle, const Vec3& to) const;

 private:
  /// One shape ready for the exact test: its frame inverted, its dimensions halved.
  struct Prepared {
    Eigen::Matrix3d shape_from_world_rotation;
    Vec3 centre;             ///< world position of the shape's origin
    Vec3 half;               ///< box: half extents; others: (radius, radius, half length)
    double ball_radius = 0;  ///< of the bounding ball about `centre`
    Vec3 low;                ///< the widened bounding box of the prefilter, in double precision
    Vec3 high;
    ShapeKind kind = ShapeKind::kBox;
    ShapeOwner owner;
    const TriangleMesh* mesh = nullptr;  ///< meshes: the triangles (the shape keeps them alive)
  };
  bool blocks(const Prepared& shape, const Vec3& from, const Vec3& delta) const;
  /// `blocks` with `from` already in the shape's frame (`origin`; spheres use `from`).
  bool blocks(const Prepared& shape, const Vec3& from, const Vec3& origin, const Vec3& delta) const;
  /// Whether shape `i` may block a segment from `from` to a point within `radius` of `centre`
  /// (`axis` = centre - from); gather's test, shared by both gathers.
  bool may_block(int i, const Vec3& from, const Vec3& axis, double axis_squared,
                 double radius) const;
  void add_candidate(int i, SightBundle& bundle) const;
  /// The bounding-box half of `may_block`: shape `i`'s box grown by `radius` meets the segment
  /// from `from` to `from + axis` (`inverse_axis`: 1 / axis per axis, tiny parts stood in for).
  bool box_meets(int i, const Vec3& from, const Vec3& inverse_axis, double radius) const;
  /// The cone of segments from the fan's eye to a ball, for `fan_admits`.
  struct Cone {
    Vec3 direction;
    double cos_half = 0;
    double sin_half = 0;
    double far = 0;
  };
  /// Whether shape `i`'s ball, as `fan` sees it, may meet `cone` (with a slack above rounding).
  static bool fan_admits(const SightFan& fan, int i, const Cone& cone) {
    const SightFan::Seen& seen = fan.shapes_[i];
    if (seen.near > cone.far) return false;
    const double dot =
        seen.x * cone.direction.x() + seen.y * cone.direction.y() + seen.z * cone.direction.z();
    return dot >= cone.cos_half * seen.cos - cone.sin_half * seen.sin - 1e-9;
  }

  std::vector<PlacedShape> shapes_;
  std::vector<Prepared> prepared_;  ///< largest bounding boxes first: likely blockers early
  std::vector<int> slot_of_;        ///< per shape of shapes_: where it is in prepared_
  std::vector<char> kept_;          ///< per shape of shapes_: see kept()
  std::vector<Aabb> boxes_;         ///< per shape of shapes_: its bounding box
  // Storage of the last assign(), reused by the next.
  std::vector<Prepared> old_prepared_;
  std::vector<int> old_slot_of_;
  std::vector<int> order_;
  std::vector<double> volumes_;
  /// Widened bounding boxes of `prepared_` in single precision, as six arrays of `padded_`
  /// values (min x, y, z, max x, y, z) so that the prefilter runs four or eight boxes at once.
  std::vector<float> bounds_;
  int padded_ = 0;
};

/// Where the segment from `from` to `to` first enters the interior of `placed`, as the fraction
/// t of the way along it (0 when `from` is inside), or nullopt when it does not pass through the
/// interior: the test of SightIndex::line_clear, for one shape, telling where (for traces).
std::optional<double> segment_entry(const PlacedShape& placed, const Vec3& from, const Vec3& to);

}  // namespace selfsim
