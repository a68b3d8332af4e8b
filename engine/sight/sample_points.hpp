// Where perception samples a shape: its centre and points just inside its surface.
#pragma once

#include "engine/model/geometry.hpp"

namespace selfsim {

/// Surface points sampled on each object, and on each shape of an agent's body.
constexpr int kObjectSurfacePoints = 14;
constexpr int kBodySurfacePoints = 6;

/// Sample point `k` of a placed shape, in world coordinates: its centre for k = -1, else the
/// point just inside its surface in direction k from the centre (the six local axes, then the
/// eight diagonals of a cube).
Vec3 sample_point(const PlacedShape& shape, int k);

}  // namespace selfsim
