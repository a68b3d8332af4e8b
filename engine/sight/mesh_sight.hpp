// Sight lines through meshes: does a segment cross a mesh's triangles? Through the mesh's own
// bounding-volume hierarchy (engine/model/mesh.hpp), fast enough for every line of every frame.
#pragma once

#include <optional>

#include "engine/model/mesh.hpp"

namespace selfsim {

/// Whether the segment origin + t * delta, 0 < t < 1 (in the mesh's frame), crosses a triangle
/// of `mesh`: a line that enters a closed mesh crosses its surface. A segment lying in a
/// triangle's plane, or meeting the surface only at an end point, does not.
bool segment_crosses_mesh(const TriangleMesh& mesh, const Vec3& origin, const Vec3& delta);

/// Where the segment first crosses a triangle of `mesh`, as the fraction t of `delta`, or
/// nullopt when it crosses none (the same crossings as segment_crosses_mesh, every triangle
/// tested: for traces, which tell where a line is blocked).
std::optional<double> segment_mesh_entry(const TriangleMesh& mesh, const Vec3& origin,
                                         const Vec3& delta);

/// The same answer by testing every triangle: the oracle of the tests and the baseline of the
/// sight-line benchmark.
bool segment_crosses_mesh_brute_force(const TriangleMesh& mesh, const Vec3& origin,
                                      const Vec3& delta);

}  // namespace selfsim
