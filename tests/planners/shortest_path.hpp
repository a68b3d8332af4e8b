// An independent oracle for base paths: the shortest path of a disk among rectangles and disks on
// the floor, by a visibility graph over polygons inscribed in the grown obstacles (a lower bound
// on the shortest path of any robot whose footprint contains that disk). Used by the motion bench
// and the motion tests; it shares nothing with the planner.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace selfsim::test {

/// A point on the floor.
struct Point2 {
  double x = 0, y = 0;
};

/// Obstacles on the floor: axis-aligned rectangles (centre and half sizes) and disks.
struct FloorObstacles {
  struct Rectangle {
    double cx, cy, half_x, half_y;
  };
  struct Disk {
    double cx, cy, radius;
  };
  std::vector<Rectangle> rectangles;
  std::vector<Disk> disks;
};

namespace shortest_path_detail {

using Polygon = std::vector<Point2>;  // convex, counter-clockwise

// Points on the arc of radius r around c from angle a0 to a1, both ends included.
inline void add_arc(Polygon& out, Point2 c, double r, double a0, double a1, int pieces) {
  for (int i = 0; i <= pieces; ++i) {
    const double a = a0 + (a1 - a0) * i / pieces;
    out.push_back(Point2{c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
}

// Whether the segment a-b passes through the interior of the convex polygon (Cyrus-Beck
// clipping against the polygon shrunk by a hair, so that segments along its edges pass).
inline bool crosses(const Polygon& p, Point2 a, Point2 b) {
  const double hair = 1e-9;
  double t_in = 0, t_out = 1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 u = p[i], v = p[(i + 1) % p.size()];
    // Outward normal of a counter-clockwise edge.
    const double nx = v.y - u.y, ny = u.x - v.x;
    const double length = std::hypot(nx, ny);
    if (length == 0) continue;
    const double offset = (nx * u.x + ny * u.y) / length - hair;
    const double start = (nx * a.x + ny * a.y) / length - offset;  // > 0: a is outside
    const double rate = (nx * (b.x - a.x) + ny * (b.y - a.y)) / length;
    if (rate == 0) {
      if (start >= 0) return false;
      continue;
    }
    const double t = -start / rate;
    if (rate < 0)
      t_in = std::max(t_in, t);
    else
      t_out = std::min(t_out, t);
    if (t_in >= t_out) return false;
  }
  return t_out - t_in > 1e-12;
}

}  // namespace shortest_path_detail

/// The length of the shortest path from `from` to `to` of a disk of `radius` among `obstacles`,
/// or a little less: each grown obstacle (a rectangle grown by the radius has rounded corners) is
/// replaced by an inscribed polygon with `pieces` edges per quarter circle, and the shortest path
/// around those polygons (exact, on their visibility graph) is never longer than the one around
/// the grown obstacles themselves. Obstacles that touch once grown close the way between them (a
/// disk that must stay clear of both cannot pass), so each is grown by a further `seal` that
/// closes the slivers the inscribed polygons leave there (0.15 mm deep at most for a 0.5 m arc);
/// the bound is therefore low to within a few `seal`s. Infinity when no path exists.
inline double shortest_disk_path(const FloorObstacles& obstacles, double radius, Point2 from,
                                 Point2 to, int pieces = 32, double seal = 5e-4) {
  using namespace shortest_path_detail;
  radius += seal;
  std::vector<Polygon> polygons;
  for (const auto& r : obstacles.rectangles) {
    Polygon p;
    const double q = M_PI / 2;
    add_arc(p, {r.cx + r.half_x, r.cy - r.half_y}, radius, -q, 0, pieces);
    add_arc(p, {r.cx + r.half_x, r.cy + r.half_y}, radius, 0, q, pieces);
    add_arc(p, {r.cx - r.half_x, r.cy + r.half_y}, radius, q, 2 * q, pieces);
    add_arc(p, {r.cx - r.half_x, r.cy - r.half_y}, radius, 2 * q, 3 * q, pieces);
    polygons.push_back(p);
  }
  for (const auto& d : obstacles.disks) {
    Polygon p;
    add_arc(p, {d.cx, d.cy}, d.radius + radius, 0, 2 * M_PI, 4 * pieces);
    p.pop_back();  // the last point repeats the first
    polygons.push_back(p);
  }
  std::vector<Point2> nodes{from, to};
  for (const Polygon& p : polygons) nodes.insert(nodes.end(), p.begin(), p.end());
  // A vertex inside another grown obstacle cannot be on a path.
  std::vector<bool> usable(nodes.size(), true);
  for (std::size_t i = 2; i < nodes.size(); ++i)
    for (const Polygon& p : polygons)
      if (crosses(p, nodes[i], nodes[i])) usable[i] = false;
  const auto visible = [&](std::size_t i, std::size_t j) {
    for (const Polygon& p : polygons)
      if (crosses(p, nodes[i], nodes[j])) return false;
    return true;
  };
  // Dijkstra over the visibility graph, edges tested as they are relaxed.
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> best(nodes.size(), infinity);
  std::vector<bool> done(nodes.size(), false);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  best[0] = 0;
  open.push({0, 0});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (done[i]) continue;
    done[i] = true;
    if (i == 1) return d;
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      if (done[j] || !usable[j]) continue;
      const double through = d + std::hypot(nodes[j].x - nodes[i].x, nodes[j].y - nodes[i].y);
      if (through < best[j] && visible(i, j)) {
        best[j] = through;
        open.push({through, j});
      }
    }
  }
  return infinity;
}

}  // namespace selfsim::test
