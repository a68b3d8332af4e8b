// Sight lines: is the segment from an eye to a point clear of every shape but the ignored ones?
#pragma once

#include <vector>

#include "engine/geometry.hpp"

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
  bool ignores(const ShapeOwner& owner) const;
};

/// The shapes of one world, prepared for fast segment queries (built once per world and frame).
class SightIndex {
 public:
  SightIndex() = default;
  explicit SightIndex(std::vector<PlacedShape> shapes);

  /// True when no non-ignored shape intersects the open segment from `from` to `to`.
  bool line_clear(const Vec3& from, const Vec3& to, const SightIgnore& ignore) const;
  const std::vector<PlacedShape>& shapes() const { return shapes_; }

 private:
  struct Prepared;
  std::vector<PlacedShape> shapes_;
  std::vector<Aabb> boxes_;
  std::vector<Pose> shape_from_world_;
};

}  // namespace selfsim
