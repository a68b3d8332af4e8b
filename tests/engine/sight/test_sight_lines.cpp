// Single sight lines told in full: the first shape entered, where, agreeing with line_clear.
#include <catch2/catch.hpp>
#include <random>

#include "engine/model/geometry.hpp"
#include "engine/model/mesh.hpp"
#include "engine/sight/sight.hpp"
#include "engine/sight/sight_lines.hpp"

using namespace selfsim;

namespace {

PlacedShape shape_at(Shape shape, const Vec3& at, int index, const Eigen::Matrix3d& rotation) {
  PlacedShape result;
  result.shape = shape;
  result.pose = Pose::Identity();
  result.pose.linear() = rotation;
  result.pose.translation() = at;
  result.owner = ShapeOwner{ShapeOwner::Kind::kStatic, index, 0};
  return result;
}

}  // namespace

TEST_CASE("a traced line names the nearest blocker and the point where it enters it", "[sight]") {
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const SightIndex index({shape_at(Shape::box(0.2, 2, 2), Vec3(3, 0, 0), 0, identity),
                          shape_at(Shape::sphere(0.5), Vec3(1.5, 0, 0), 1, identity)});
  const TracedLine line = trace_line(index, Vec3(0, 0, 0), Vec3(5, 0, 0), SightIgnore{});
  REQUIRE_FALSE(line.clear);
  REQUIRE(index.shapes()[line.blocker].owner.index == 1);  // the sphere comes first
  REQUIRE(line.blocked_at.x() == Approx(1.0));
  SightIgnore ignore;
  ignore.add(ShapeOwner{ShapeOwner::Kind::kStatic, 1, 0}, true);
  const TracedLine past = trace_line(index, Vec3(0, 0, 0), Vec3(5, 0, 0), ignore);
  REQUIRE(index.shapes()[past.blocker].owner.index == 0);
  REQUIRE(past.blocked_at.x() == Approx(2.9));
  REQUIRE(trace_line(index, Vec3(0, 0, 0), Vec3(1, 0, 0), SightIgnore{}).clear);
}

TEST_CASE("traced lines agree with line_clear on random segments among every primitive",
          "[sight]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  const auto rotation = [&] {
    return Eigen::Quaterniond(
               Eigen::Vector4d(unit(random), unit(random), unit(random), unit(random)).normalized())
        .toRotationMatrix();
  };
  std::vector<PlacedShape> shapes;
  const Shape kinds[] = {Shape::box(0.4, 0.3, 0.6), Shape::sphere(0.3), Shape::cylinder(0.25, 0.7),
                         Shape::capsule(0.2, 0.5)};
  for (int i = 0; i < 16; ++i) {
    shapes.push_back(shape_at(kinds[i % 4], Vec3(2 * unit(random), 2 * unit(random), unit(random)),
                              i, rotation()));
  }
  const SightIndex index(shapes);
  int blocked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Vec3 from(3 * unit(random), 3 * unit(random), 2 * unit(random));
    const Vec3 to(3 * unit(random), 3 * unit(random), 2 * unit(random));
    const TracedLine line = trace_line(index, from, to, SightIgnore{});
    REQUIRE(line.clear == index.line_clear(from, to, SightIgnore{}));
    if (line.clear) continue;
    ++blocked;
    // The segment up to the entry point is clear; a little past it, it is blocked.
    const Vec3 before = from + (line.blocked_at - from) * (1 - 1e-6);
    if ((before - from).norm() > 1e-6) REQUIRE(index.line_clear(from, before, SightIgnore{}));
    // Where the segment leaves the (convex) blocker: its entry from the other end.
    const PlacedShape& blocker = index.shapes()[line.blocker];
    const std::optional<double> back = segment_entry(blocker, to, from);
    REQUIRE(back);
    const Vec3 exit = to + *back * (from - to);
    if ((exit - line.blocked_at).norm() > 1e-3) {
      REQUIRE(contains(blocker, line.blocked_at + (to - from).normalized() * 1e-4));
    }
  }
  REQUIRE(blocked > 100);
}

TEST_CASE("traced lines through a mesh name it and where they cross its surface", "[sight]") {
  // A closed box of 12 triangles, 0.6 x 0.4 x 0.8, turned and placed among two primitives.
  std::vector<Vec3> corners;
  for (int k = 0; k < 8; ++k) {
    corners.emplace_back(k & 1 ? 0.3 : -0.3, k & 2 ? 0.2 : -0.2, k & 4 ? 0.4 : -0.4);
  }
  const std::vector<std::array<int, 3>> faces = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5},
                                                 {0, 4, 5}, {0, 5, 1}, {2, 3, 7}, {2, 7, 6},
                                                 {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  const Shape box_mesh = Shape::triangles(TriangleMesh::build(corners, faces));
  const Eigen::Matrix3d turned =
      Eigen::AngleAxisd(0.6, Vec3(0.3, 1, 0.2).normalized()).toRotationMatrix();
  const SightIndex index({shape_at(box_mesh, Vec3(0.2, 0.1, 0), 0, turned),
                          shape_at(Shape::sphere(0.3), Vec3(-1.2, 0.4, 0.2), 1, turned),
                          shape_at(Shape::box(0.3, 0.3, 0.3), Vec3(1.1, -0.8, 0), 2, turned)});
  // Straight through the mesh: it is the blocker, entered on its surface.
  const TracedLine through =
      trace_line(index, Vec3(0.2, 0.1, -2), Vec3(0.2, 0.1, 2), SightIgnore{});
  REQUIRE_FALSE(through.clear);
  CHECK(index.shapes()[through.blocker].owner.index == 0);
  CHECK(through.blocked_at.z() < 0);
  CHECK(through.blocked_at.z() > -0.6);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  int through_mesh = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 from(2 * unit(random), 2 * unit(random), 2 * unit(random));
    const Vec3 to(2 * unit(random), 2 * unit(random), 2 * unit(random));
    const TracedLine line = trace_line(index, from, to, SightIgnore{});
    REQUIRE(line.clear == index.line_clear(from, to, SightIgnore{}));
    if (line.clear) continue;
    through_mesh += index.shapes()[line.blocker].owner.index == 0;
    // Up to the entry point the segment is clear; a little past it, it is blocked.
    const Vec3 before = from + (line.blocked_at - from) * (1 - 1e-6);
    if ((before - from).norm() > 1e-6) REQUIRE(index.line_clear(from, before, SightIgnore{}));
    const Vec3 past = line.blocked_at + (to - line.blocked_at) * 1e-3;
    if ((to - line.blocked_at).norm() > 1e-3)
      REQUIRE_FALSE(index.line_clear(from, past, SightIgnore{}));
  }
  CHECK(through_mesh > 100);
}
