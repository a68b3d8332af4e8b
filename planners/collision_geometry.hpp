// FCL geometry for selfsim's shapes (primitives, and meshes as FCL BVH models built once per
// mesh), and the exact test of two placed FCL objects with a margin for unpadded meshes. FCL's
// types are only declared here: FCL stays out of the headers users include.
#pragma once

#include <memory>

#include "engine/model/geometry.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
template <typename S>
class CollisionObject;
}  // namespace fcl

namespace selfsim {

/// The FCL geometry of `shape` grown by `padding` (m). A mesh is never grown (its triangles are
/// FCL's BVHModel<OBBRSS>, built once per mesh and shared): callers add the padding as the
/// margin of `objects_touch`.
std::shared_ptr<fcl::CollisionGeometry<double>> make_geometry(const Shape& shape, double padding);

/// Whether the placed FCL objects `a` and `b` touch, or come within `margin` (m) of each other
/// (0: FCL's collision test alone; above 0, for meshes, its distance as well).
bool objects_touch(const fcl::CollisionObject<double>* a, const fcl::CollisionObject<double>* b,
                   double margin);

}  // namespace selfsim
