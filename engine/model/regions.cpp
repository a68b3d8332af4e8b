#include "engine/model/regions.hpp"

#include "engine/model/geometry.hpp"

namespace selfsim {
namespace {

// Regions above `region` in the tree (a cycle, which the loader refuses, stops at 1000).
int region_depth(const SceneModel& scene, int region) {
  int depth = 0;
  for (int r = scene.regions[region].parent; r >= 0 && depth < 1000; r = scene.regions[r].parent)
    ++depth;
  return depth;
}

}  // namespace

int floor_region(const SceneModel& scene, double x, double y) {
  int best = -1;
  int best_depth = -1;
  for (int r = 0; r < static_cast<int>(scene.regions.size()); ++r) {
    const Region& region = scene.regions[r];
    const Vec3 point(x, y, region.pose.translation().z());
    if (!contains(PlacedShape{region.shape, region.pose, {}}, point)) continue;
    const int depth = region_depth(scene, r);
    if (depth > best_depth) {
      best = r;
      best_depth = depth;
    }
  }
  return best;
}

bool region_within(const SceneModel& scene, int inner, int outer) {
  for (int r = inner, guard = 0; r >= 0 && guard < 1000; r = scene.regions[r].parent, ++guard) {
    if (r == outer) return true;
  }
  return false;
}

}  // namespace selfsim
