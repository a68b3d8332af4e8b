// Building a mesh's bounding-volume hierarchy: median splits along the longest axis.
#include "engine/model/mesh.hpp"

#include <algorithm>
#include <numeric>

namespace selfsim {

namespace {

// Triangles a leaf holds at most: a few exact tests beat another level of boxes.
constexpr int kLeafTriangles = 4;

struct Builder {
  const std::vector<Vec3>& vertices;
  const std::vector<std::array<int, 3>>& triangles;
  std::vector<Vec3> centroids;
  std::vector<int> order;
  std::vector<TriangleMesh::Node> nodes;

  void bounds(int first, int count, Vec3& low, Vec3& high) const {
    low = Vec3::Constant(1e300);
    high = Vec3::Constant(-1e300);
    for (int i = first; i < first + count; ++i) {
      for (int corner : triangles[order[i]]) {
        low = low.cwiseMin(vertices[corner]);
        high = high.cwiseMax(vertices[corner]);
      }
    }
  }

  // Builds the subtree over order[first, first + count) and returns its node's index. The
  // recursion is as deep as log2 of the triangles (median splits).
  int build(int first, int count) {
    const int index = int(nodes.size());
    nodes.emplace_back();
    Vec3 low, high;
    bounds(first, count, low, high);
    nodes[index].low = low;
    nodes[index].high = high;
    if (count <= kLeafTriangles) {
      nodes[index].first = first;
      nodes[index].count = count;
      return index;
    }
    Vec3 centre_low = Vec3::Constant(1e300), centre_high = Vec3::Constant(-1e300);
    for (int i = first; i < first + count; ++i) {
      centre_low = centre_low.cwiseMin(centroids[order[i]]);
      centre_high = centre_high.cwiseMax(centroids[order[i]]);
    }
    int axis = 0;
    (centre_high - centre_low).maxCoeff(&axis);
    const int half = count / 2;
    // Ties broken by index, so that the hierarchy is the same on every machine.
    std::nth_element(order.begin() + first, order.begin() + first + half,
                     order.begin() + first + count, [&](int a, int b) {
                       const double ca = centroids[a][axis], cb = centroids[b][axis];
                       return ca < cb || (ca == cb && a < b);
                     });
    build(first, half);
    const int right = build(first + half, count - half);
    nodes[index].first = index + 1;
    nodes[index].right = right;
    return index;
  }
};

}  // namespace

std::shared_ptr<TriangleMesh> TriangleMesh::build(std::vector<Vec3> vertices,
                                                  std::vector<std::array<int, 3>> triangles) {
  auto mesh = std::make_shared<TriangleMesh>();
  Vec3 low = Vec3::Constant(1e300), high = Vec3::Constant(-1e300);
  for (const auto& triangle : triangles) {
    for (int corner : triangle) {
      low = low.cwiseMin(vertices[corner]);
      high = high.cwiseMax(vertices[corner]);
    }
  }
  if (!triangles.empty()) {
    const Vec3 centre = (low + high) / 2;
    for (Vec3& vertex : vertices) vertex -= centre;
    mesh->offset = Vec3::Zero() - centre;  // not -centre: no -0 in traces
    mesh->half_extents = (high - low) / 2;
  }
  Builder builder{vertices, triangles, {}, {}, {}};
  builder.centroids.reserve(triangles.size());
  for (const auto& t : triangles) {
    builder.centroids.push_back((vertices[t[0]] + vertices[t[1]] + vertices[t[2]]) / 3);
  }
  builder.order.resize(triangles.size());
  std::iota(builder.order.begin(), builder.order.end(), 0);
  if (!triangles.empty()) {
    builder.nodes.reserve(2 * triangles.size() / kLeafTriangles + 1);
    builder.build(0, int(triangles.size()));
  }
  mesh->triangles.reserve(triangles.size());
  for (int i : builder.order) mesh->triangles.push_back(triangles[i]);
  mesh->nodes = std::move(builder.nodes);
  mesh->vertices = std::move(vertices);
  return mesh;
}

}  // namespace selfsim
