// Segments against triangles (Moller-Trumbore), pruned by the mesh's box hierarchy.
#include "engine/sight/mesh_sight.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace selfsim {

namespace {

// End points of a segment are not part of it: a point on the surface is seen, not hidden.
constexpr double kEndSlack = 1e-9;

// Where the segment crosses the triangle, as its fraction t, or -1 when it does not.
inline double triangle_crossing(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& origin,
                                const Vec3& delta) {
  const Vec3 e1 = b - a;
  const Vec3 e2 = c - a;
  const Vec3 p = delta.cross(e2);
  const double det = e1.dot(p);
  if (det == 0) return -1;  // in the triangle's plane: grazing
  const double inverse = 1.0 / det;
  const Vec3 s = origin - a;
  const double u = s.dot(p) * inverse;
  if (u < 0 || u > 1) return -1;
  const Vec3 q = s.cross(e1);
  const double v = delta.dot(q) * inverse;
  if (v < 0 || u + v > 1) return -1;
  const double t = e2.dot(q) * inverse;
  return t > kEndSlack && t < 1 - kEndSlack ? t : -1;
}

inline bool crosses_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& origin,
                             const Vec3& delta) {
  return triangle_crossing(a, b, c, origin, delta) >= 0;
}

inline bool crosses(const TriangleMesh& mesh, int triangle, const Vec3& origin, const Vec3& delta) {
  const auto& corners = mesh.triangles[triangle];
  return crosses_triangle(mesh.vertices[corners[0]], mesh.vertices[corners[1]],
                          mesh.vertices[corners[2]], origin, delta);
}

// Does the segment (t in [0, 1]) meet the node's box, grown a little against rounding?
inline bool meets_box(const TriangleMesh::Node& node, const Vec3& origin, const Vec3& inverse) {
  constexpr double kGrow = 1e-9;
  double lo = 0, hi = 1;
  for (int axis = 0; axis < 3; ++axis) {
    double t0 = (node.low[axis] - kGrow - origin[axis]) * inverse[axis];
    double t1 = (node.high[axis] + kGrow - origin[axis]) * inverse[axis];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

}  // namespace

bool segment_crosses_mesh(const TriangleMesh& mesh, const Vec3& origin, const Vec3& delta) {
  if (mesh.nodes.empty()) return false;
  // A tiny component gets a tiny stand-in of its sign: no 0 * infinity in the slab tests.
  const auto invert = [](double d) {
    constexpr double kTiny = 1e-30;
    return 1.0 / (std::abs(d) < kTiny ? std::copysign(kTiny, d) : d);
  };
  const Vec3 inverse(invert(delta.x()), invert(delta.y()), invert(delta.z()));
  // Median splits keep the hierarchy about log2(triangles) deep: 64 levels hold any mesh.
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const TriangleMesh::Node& node = mesh.nodes[stack[--top]];
    if (!meets_box(node, origin, inverse)) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        if (crosses(mesh, i, origin, delta)) return true;
      }
      continue;
    }
    stack[top++] = node.right;
    stack[top++] = node.first;
  }
  return false;
}

bool segment_crosses_mesh_brute_force(const TriangleMesh& mesh, const Vec3& origin,
                                      const Vec3& delta) {
  for (int i = 0; i < int(mesh.triangles.size()); ++i) {
    if (crosses(mesh, i, origin, delta)) return true;
  }
  return false;
}

std::optional<double> segment_mesh_entry(const TriangleMesh& mesh, const Vec3& origin,
                                         const Vec3& delta) {
  std::optional<double> first;
  for (const auto& corners : mesh.triangles) {
    const double t = triangle_crossing(mesh.vertices[corners[0]], mesh.vertices[corners[1]],
                                       mesh.vertices[corners[2]], origin, delta);
    if (t >= 0 && (!first || t < *first)) first = t;
  }
  return first;
}

}  // namespace selfsim
