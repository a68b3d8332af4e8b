// Single sight lines told in full: the first shape each one enters, and where.
#include "engine/sight/sight_lines.hpp"

namespace selfsim {

TracedLine trace_line(const SightIndex& index, const Vec3& from, const Vec3& to,
                      const SightIgnore& ignore) {
  TracedLine line;
  line.from = from;
  line.to = to;
  double first = 2;
  const std::vector<PlacedShape>& shapes = index.shapes();
  for (int i = 0; i < static_cast<int>(shapes.size()); ++i) {
    if (ignore.ignores(shapes[i].owner)) continue;
    const std::optional<double> t = segment_entry(shapes[i], from, to);
    if (t && *t < first) {
      first = *t;
      line.blocker = i;
    }
  }
  line.clear = line.blocker < 0;
  if (!line.clear) line.blocked_at = from + first * (to - from);
  return line;
}

std::vector<TracedLine> target_lines(SightWorld& world, int observer, const ShapeOwner& target) {
  std::vector<TracedLine> lines;
  if (!world.places(observer)) return lines;
  if (target.kind == ShapeOwner::Kind::kAgent && target.index == observer) return lines;
  const Viewpoint& view = world.viewpoint(observer);
  SightIgnore ignore;
  ignore.add(target, true);
  ignore.add(view.head, false);
  const int surface_points =
      target.kind == ShapeOwner::Kind::kObject ? kObjectSurfacePoints : kBodySurfacePoints;
  for (const PlacedShape& placed : world.index().shapes()) {
    if (placed.owner.kind != target.kind || placed.owner.index != target.index) continue;
    for (int k = -1; k < surface_points; ++k) {
      const Vec3 point = sample_point(placed, k);
      TracedLine line = trace_line(world.index(), view.eye, point, ignore);
      line.on = placed.owner;
      line.in_view = view.in_view(point);
      lines.push_back(line);
    }
  }
  return lines;
}

}  // namespace selfsim
