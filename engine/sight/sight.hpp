// Sight lines: is the segment from an eye to a point clear of every shape but the ignored ones?
#pragma once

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

/// Radius of the smallest ball about a shape's origin that contains the shape.
double bounding_radius(const Shape& shape);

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
  std::vector<int> candidates_;  ///< indices into the index's prepared shapes, in test order
  /// `from` in each candidate's own frame, computed once for all the bundle's lines.
  std::vector<Vec3> origins_;
};

/// The shapes of one world, prepared for fast segment queries (built once per world and frame).
/// A shape blocks a line when the segment passes through its interior: touching its surface
/// (a grazing line, or a point lying on it) does not block.
class SightIndex {
 public:
  SightIndex() = default;
  explicit SightIndex(std::vector<PlacedShape> shapes);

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
    ShapeKind kind = ShapeKind::kBox;
    ShapeOwner owner;
  };
  bool blocks(const Prepared& shape, const Vec3& from, const Vec3& delta) const;
  /// `blocks` with `from` already in the shape's frame (`origin`; spheres use `from`).
  bool blocks(const Prepared& shape, const Vec3& from, const Vec3& origin, const Vec3& delta) const;
  /// Whether shape `i` may block a segment from `from` to a point within `radius` of `centre`
  /// (`axis` = centre - from); gather's test, shared by both gathers.
  bool may_block(int i, const Vec3& from, const Vec3& axis, double axis_squared,
                 double radius) const;
  void add_candidate(int i, SightBundle& bundle) const;

  std::vector<PlacedShape> shapes_;
  std::vector<Prepared> prepared_;  ///< largest bounding boxes first: likely blockers early
  /// Widened bounding boxes of `prepared_` in single precision, as six arrays of `padded_`
  /// values (min x, y, z, max x, y, z) so that the prefilter runs four or eight boxes at once.
  std::vector<float> bounds_;
  int padded_ = 0;
};

}  // namespace selfsim
