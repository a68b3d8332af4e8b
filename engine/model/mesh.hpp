// Triangle meshes of robot links: the triangles in the shape's frame and a bounding-volume
// hierarchy over them, built once when the robot is read and shared by every copy of the shape.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/geometry.hpp"

namespace selfsim {

/// The most triangles one mesh file may give (after triangulation), and the most a robot's
/// meshes may give together: a file past either is refused with its place.
inline constexpr int kMaxMeshTriangles = 200000;
inline constexpr int kMaxRobotTriangles = 1000000;

/// A mesh's triangles in its shape frame (centred on the bounding box), with a BVH over them.
/// Constant once built; shared as shared_ptr<const TriangleMesh> by Shape::mesh.
struct TriangleMesh {
  /// A node of the hierarchy: its box, and either two children (`count` 0: `first` is the left
  /// child, the right follows the left's subtree at `right`) or `count` triangles from `first`.
  struct Node {
    Vec3 low = Vec3::Zero();
    Vec3 high = Vec3::Zero();
    int first = 0;
    int count = 0;
    int right = 0;
  };
  std::string source;  ///< the file it was read from, as the URDF names it (for traces)
  Vec3 scale = Vec3::Ones();
  /// Where the file's origin (scaled) lies in the shape frame: vertex = file vertex * scale
  /// + offset.
  Vec3 offset = Vec3::Zero();
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices, in the hierarchy's leaf order
  std::vector<Node> nodes;                    ///< nodes[0] is the root (none when no triangles)
  Vec3 half_extents = Vec3::Zero();           ///< of the bounding box, centred on the origin

  /// Builds a mesh from triangles in the file's frame: centres it on its bounding box (the
  /// shift goes to `offset`) and builds the hierarchy. Triangles with an index out of range
  /// must not be given.
  static std::shared_ptr<TriangleMesh> build(std::vector<Vec3> vertices,
                                             std::vector<std::array<int, 3>> triangles);
};

}  // namespace selfsim
