// libFuzzer target: any bytes given to the mesh reader as an STL or COLLADA file (through Assimp)
// or an OBJ file (selfsim's own reader) give a mesh or a std::runtime_error with the reason, never
// a crash or a hang. The first byte's remainder by 3 picks the extension (.stl, .dae, .obj; Assimp
// also looks at the content), the second byte's lowest bit a triangle cap of 64 instead of the
// file cap, so that both the cap and the reading past it are reached. A mesh that reads is
// checked as the sight lines use it: every triangle's indices in range, every vertex finite, and
// every node of the hierarchy inside its parent's box with its triangles inside its own.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/model/mesh.hpp"
#include "engine/model/mesh_file.hpp"

namespace {

void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz_mesh: broken mesh: %s\n", what);
    std::abort();
  }
}

bool inside(const selfsim::Vec3& point, const selfsim::TriangleMesh::Node& node) {
  const double slack =
      1e-9 * (1 + node.high.cwiseAbs().maxCoeff() + node.low.cwiseAbs().maxCoeff());
  return (point.array() >= node.low.array() - slack).all() &&
         (point.array() <= node.high.array() + slack).all();
}

// Checks node `index` and its subtree; returns the number of triangles under it.
long check_node(const selfsim::TriangleMesh& mesh, int index, int depth) {
  require(index >= 0 && index < static_cast<int>(mesh.nodes.size()), "node index out of range");
  require(depth < 200, "hierarchy deeper than 200");
  const selfsim::TriangleMesh::Node& node = mesh.nodes[index];
  if (node.count > 0) {
    require(node.first >= 0 && node.first + node.count <= static_cast<int>(mesh.triangles.size()),
            "leaf's triangles out of range");
    for (int t = node.first; t < node.first + node.count; ++t) {
      for (int corner : mesh.triangles[t]) require(inside(mesh.vertices[corner], node), "leaf box");
    }
    return node.count;
  }
  for (const int child : {node.first, node.right}) {
    require(child > index && child < static_cast<int>(mesh.nodes.size()), "child index");
    const selfsim::TriangleMesh::Node& inner = mesh.nodes[child];
    require(inside(inner.low, node) && inside(inner.high, node), "child box outside parent");
  }
  return check_node(mesh, node.first, depth + 1) + check_node(mesh, node.right, depth + 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kExtensions[] = {"stl", "dae", "obj"};
  const std::string extension = kExtensions[size > 0 ? data[0] % 3 : 0];
  // The bytes as read_mesh_file reads them from a file (read from memory: no file written).
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const int cap = size > 1 && (data[1] & 1) != 0 ? 64 : selfsim::kMaxMeshTriangles;
  std::shared_ptr<const selfsim::TriangleMesh> mesh;
  try {
    mesh = selfsim::read_mesh_bytes(bytes, extension, "package://fuzz/mesh." + extension,
                                    selfsim::Vec3::Ones(), cap);
  } catch (const std::runtime_error&) {
    return 0;  // bad input is expected; only crashes, hangs and broken meshes are findings
  }
  require(mesh != nullptr, "null mesh without an error");
  require(!mesh->triangles.empty() && !mesh->nodes.empty(), "a mesh without triangles");
  require(static_cast<int>(mesh->triangles.size()) <= cap, "more triangles than the cap");
  for (const selfsim::Vec3& vertex : mesh->vertices) require(vertex.allFinite(), "vertex");
  for (const auto& triangle : mesh->triangles) {
    for (int corner : triangle) {
      require(corner >= 0 && corner < static_cast<int>(mesh->vertices.size()), "index");
    }
  }
  require(mesh->half_extents.allFinite(), "half extents");
  require(check_node(*mesh, 0, 0) == static_cast<long>(mesh->triangles.size()),
          "the leaves do not hold every triangle once");
  return 0;
}
