// Single sight lines told in full, for traces and figures: where each one ends, whether it is in
// view, and which shape blocks it first, and where.
#pragma once

#include <vector>

#include "engine/sight/sight.hpp"
#include "engine/sight/sight_world.hpp"

namespace selfsim {

/// One line from an eye to a point, and what stands in its way.
struct TracedLine {
  Vec3 from = Vec3::Zero();
  Vec3 to = Vec3::Zero();
  ShapeOwner on;         ///< the owner (with its part) of the shape `to` is a sample point of
  bool in_view = false;  ///< `to` within the field of view and range
  bool clear = false;    ///< no shape but the ignored ones blocks the segment
  int blocker = -1;      ///< index into the index's shapes of the first shape it enters, or -1
  Vec3 blocked_at = Vec3::Zero();  ///< where it enters that shape
};

/// The segment from `from` to `to` against every shape of `index` that `ignore` does not
/// exclude, with the first one it enters (the same answer as `index.line_clear`).
TracedLine trace_line(const SightIndex& index, const Vec3& from, const Vec3& to,
                      const SightIgnore& ignore);

/// The lines from `observer`'s eye to every sample point of `target` (an object, or an agent's
/// whole body) in `world`, shape by shape, centre first, as perception casts them (the target
/// and the observer's own head never block). Empty when either is absent.
std::vector<TracedLine> target_lines(SightWorld& world, int observer, const ShapeOwner& target);

}  // namespace selfsim
