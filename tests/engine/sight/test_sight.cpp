// Sight lines against each primitive, the ignore list, and agreement with a sampling oracle.
#include <catch2/catch.hpp>
#include <random>

#include "engine/sight/sight.hpp"

using selfsim::PlacedShape;
using selfsim::Pose;
using selfsim::Shape;
using selfsim::ShapeOwner;
using selfsim::SightIgnore;
using selfsim::SightIndex;
using selfsim::Vec3;

namespace {

PlacedShape placed(Shape shape, const Vec3& at, ShapeOwner owner = {},
                   const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  PlacedShape result;
  result.shape = shape;
  result.pose = Pose::Identity();
  result.pose.linear() = rotation;
  result.pose.translation() = at;
  result.owner = owner;
  return result;
}

bool clear(const PlacedShape& shape, const Vec3& from, const Vec3& to) {
  return SightIndex({shape}).line_clear(from, to, SightIgnore{});
}

ShapeOwner object_owner(int index) { return {ShapeOwner::Kind::kObject, index, 0}; }
ShapeOwner agent_owner(int index, int part) { return {ShapeOwner::Kind::kAgent, index, part}; }

// A rotation that tips a shape's local z away from the world's, so frames matter.
Eigen::Matrix3d tilted() {
  return (Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(0.4, Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace

TEST_CASE("a line through a box is blocked and one beside it is clear", "[sight]") {
  const PlacedShape box = placed(Shape::box(1, 2, 3), Vec3(5, 0, 0));
  CHECK_FALSE(clear(box, Vec3(0, 0, 0), Vec3(10, 0, 0)));
  CHECK(clear(box, Vec3(0, 1.1, 0), Vec3(10, 1.1, 0)));
  CHECK(clear(box, Vec3(0, 0, 1.6), Vec3(10, 0, 1.6)));
  // The segment stops short of the box.
  CHECK(clear(box, Vec3(0, 0, 0), Vec3(4.4, 0, 0)));
}

TEST_CASE("a line grazing a box face does not block, one just inside does", "[sight]") {
  const PlacedShape box = placed(Shape::box(1, 2, 3), Vec3(5, 0, 0));
  CHECK(clear(box, Vec3(0, 1, 0), Vec3(10, 1, 0)));
  CHECK(clear(box, Vec3(0, 1 + 1e-6, 0), Vec3(10, 1 + 1e-6, 0)));
  CHECK_FALSE(clear(box, Vec3(0, 1 - 1e-6, 0), Vec3(10, 1 - 1e-6, 0)));
}

TEST_CASE("a line starting or ending inside a box is blocked, one ending on its face is not",
          "[sight]") {
  const PlacedShape box = placed(Shape::box(1, 1, 1), Vec3(0, 0, 0));
  CHECK_FALSE(clear(box, Vec3(0.1, 0.1, 0.1), Vec3(5, 5, 5)));
  CHECK_FALSE(clear(box, Vec3(5, 0, 0), Vec3(0.2, 0, 0)));
  CHECK(clear(box, Vec3(5, 0, 0), Vec3(0.5, 0, 0)));
}

TEST_CASE("a rotated box blocks by its own frame, not its bounding box", "[sight]") {
  const Eigen::Matrix3d quarter_turn_45 =
      Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()).toRotationMatrix();
  const PlacedShape box = placed(Shape::box(1, 1, 1), Vec3(0, 0, 0), {}, quarter_turn_45);
  // The line x + y = 1.2 crosses the bounding box's corner but misses the diamond
  // |x| + |y| <= 0.707; the line x + y = 0.6 hits it.
  CHECK(clear(box, Vec3(3.6, -2.4, 0), Vec3(-2.4, 3.6, 0)));
  CHECK_FALSE(clear(box, Vec3(3.3, -2.7, 0), Vec3(-2.7, 3.3, 0)));
  CHECK_FALSE(clear(box, Vec3(-5, 0, 0), Vec3(5, 0, 0)));
}

TEST_CASE("a line against a sphere: through, beside, grazing and from inside", "[sight]") {
  const PlacedShape ball = placed(Shape::sphere(0.5), Vec3(0, 0, 1));
  CHECK_FALSE(clear(ball, Vec3(-3, 0, 1), Vec3(3, 0, 1)));
  CHECK(clear(ball, Vec3(-3, 0.6, 1), Vec3(3, 0.6, 1)));
  CHECK(clear(ball, Vec3(-3, 0.5 + 1e-6, 1), Vec3(3, 0.5 + 1e-6, 1)));
  CHECK_FALSE(clear(ball, Vec3(-3, 0.5 - 1e-6, 1), Vec3(3, 0.5 - 1e-6, 1)));
  CHECK_FALSE(clear(ball, Vec3(0, 0, 1.2), Vec3(0, 0, 9)));
  CHECK(clear(ball, Vec3(-3, 0, 1), Vec3(-0.6, 0, 1)));  // stops short
}

TEST_CASE("a line against a cylinder: side, caps, grazing and from inside", "[sight]") {
  const PlacedShape can = placed(Shape::cylinder(0.5, 2), Vec3(0, 0, 0), {}, tilted());
  const Vec3 axis = tilted().col(2);
  const Vec3 across = tilted().col(0);
  const Vec3 other = tilted().col(1);
  // Across the side.
  CHECK_FALSE(clear(can, -3 * across, 3 * across));
  CHECK(clear(can, -3 * across + 0.6 * other, 3 * across + 0.6 * other));
  CHECK(clear(can, -3 * across + (0.5 + 1e-6) * other, 3 * across + (0.5 + 1e-6) * other));
  CHECK_FALSE(clear(can, -3 * across + (0.5 - 1e-6) * other, 3 * across + (0.5 - 1e-6) * other));
  // Along the axis, through both caps; beside the caps; past the end of the axis.
  CHECK_FALSE(clear(can, -3 * axis, 3 * axis));
  CHECK(clear(can, -3 * axis + 0.55 * across, 3 * axis + 0.55 * across));
  CHECK(clear(can, 1.1 * axis - 3 * across, 1.1 * axis + 3 * across));
  // A cylinder has square edges: a line just past the rim corner, inside a capsule's cap, clears.
  CHECK(
      clear(can, 1.05 * axis + 0.45 * across - 3 * other, 1.05 * axis + 0.45 * across + 3 * other));
  // From inside.
  CHECK_FALSE(clear(can, 0.2 * axis, 5 * across + 5 * other));
}

TEST_CASE("a line against a capsule: side, rounded caps, grazing and from inside", "[sight]") {
  const PlacedShape pill = placed(Shape::capsule(0.5, 2), Vec3(1, 2, 3), {}, tilted());
  const Vec3 centre(1, 2, 3);
  const Vec3 axis = tilted().col(2);
  const Vec3 across = tilted().col(0);
  const Vec3 other = tilted().col(1);
  CHECK_FALSE(clear(pill, centre - 3 * across, centre + 3 * across));
  CHECK(clear(pill, centre - 3 * across + 0.6 * other, centre + 3 * across + 0.6 * other));
  // Through the rounded cap, beyond the end of the axis.
  CHECK_FALSE(clear(pill, centre + 1.3 * axis - 3 * across, centre + 1.3 * axis + 3 * across));
  CHECK(clear(pill, centre + 1.55 * axis - 3 * across, centre + 1.55 * axis + 3 * across));
  // Grazing the cap's tip: tangent at distance 1.5 from the centre along the axis.
  CHECK(clear(pill, centre + (1.5 + 1e-6) * axis - 3 * across,
              centre + (1.5 + 1e-6) * axis + 3 * across));
  CHECK_FALSE(clear(pill, centre + (1.5 - 1e-6) * axis - 3 * across,
                    centre + (1.5 - 1e-6) * axis + 3 * across));
  // The rim corner region that a cylinder has and a capsule has not.
  CHECK(clear(pill, centre + 1.45 * axis + 0.45 * across - 3 * other,
              centre + 1.45 * axis + 0.45 * across + 3 * other));
  CHECK_FALSE(clear(pill, centre + 0.1 * axis, centre + 9 * across));  // from inside
}

TEST_CASE("ignored owners do not block: whole owner or only the named part", "[sight]") {
  SightIndex index({placed(Shape::box(1, 1, 1), Vec3(2, 0, 0), object_owner(3)),
                    placed(Shape::sphere(0.3), Vec3(4, 0, 0), agent_owner(1, 1)),
                    placed(Shape::sphere(0.3), Vec3(6, 0, 0), agent_owner(1, 0))});
  const Vec3 from(0, 0, 0);
  SightIgnore none;
  CHECK_FALSE(index.line_clear(from, Vec3(3, 0, 0), none));

  SightIgnore object;
  object.add(object_owner(3), true);
  CHECK(index.line_clear(from, Vec3(3, 0, 0), object));
  CHECK_FALSE(index.line_clear(from, Vec3(5, 0, 0), object));

  SightIgnore object_and_head;
  object_and_head.add(object_owner(3), true);
  object_and_head.add(agent_owner(1, 1), false);
  CHECK(index.line_clear(from, Vec3(5, 0, 0), object_and_head));
  CHECK_FALSE(index.line_clear(from, Vec3(7, 0, 0), object_and_head));  // the torso still blocks

  SightIgnore whole_agent;
  whole_agent.add(object_owner(3), true);
  whole_agent.add(agent_owner(1, 7), true);
  CHECK(index.line_clear(from, Vec3(7, 0, 0), whole_agent));
}

TEST_CASE("an empty index and a zero-length line are clear", "[sight]") {
  CHECK(SightIndex().line_clear(Vec3(0, 0, 0), Vec3(1, 1, 1), SightIgnore{}));
  const PlacedShape box = placed(Shape::box(1, 1, 1), Vec3(5, 0, 0));
  CHECK(clear(box, Vec3(0, 0, 0), Vec3(0, 0, 0)));
}

TEST_CASE("sight lines agree with dense point sampling on a random scene (seeded)", "[sight]") {
  std::mt19937 random(20261212);
  std::uniform_real_distribution<double> coordinate(-2, 2);
  std::uniform_real_distribution<double> size(0.05, 0.8);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<PlacedShape> shapes;
  for (int i = 0; i < 40; ++i) {
    Shape shape;
    switch (i % 4) {
      case 0:
        shape = Shape::box(size(random), size(random), size(random));
        break;
      case 1:
        shape = Shape::cylinder(size(random) / 2, size(random));
        break;
      case 2:
        shape = Shape::sphere(size(random) / 2);
        break;
      default:
        shape = Shape::capsule(size(random) / 3, size(random));
        break;
    }
    const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(angle(random), Vec3::UnitZ()) *
                                      Eigen::AngleAxisd(angle(random), Vec3::UnitY()))
                                         .toRotationMatrix();
    shapes.push_back(placed(shape, Vec3(coordinate(random), coordinate(random), coordinate(random)),
                            object_owner(i), rotation));
  }
  const SightIndex index(shapes);
  const int lines = 1500;
  const int samples = 2000;
  int blocked = 0;
  int disagreements = 0;
  for (int line = 0; line < lines; ++line) {
    const Vec3 from(coordinate(random), coordinate(random), coordinate(random));
    const Vec3 to(coordinate(random), coordinate(random), coordinate(random));
    SightIgnore ignore;
    ignore.add(object_owner(line % 40), true);
    bool oracle_clear = true;
    const Vec3 low = from.cwiseMin(to);
    const Vec3 high = from.cwiseMax(to);
    for (const PlacedShape& shape : shapes) {
      if (ignore.ignores(shape.owner)) continue;
      // No sample can fall inside a shape whose bounding box the segment's box misses.
      const selfsim::Aabb box = selfsim::bounding_box(shape);
      if ((box.min.array() > high.array()).any() || (box.max.array() < low.array()).any()) {
        continue;
      }
      for (int k = 1; k < samples && oracle_clear; ++k) {
        if (selfsim::contains(shape, from + (to - from) * (double(k) / samples))) {
          oracle_clear = false;
        }
      }
    }
    const bool index_clear = index.line_clear(from, to, ignore);
    if (!oracle_clear) ++blocked;
    // Sampling can only miss a sliver shorter than its spacing (the index says blocked then).
    if (index_clear != oracle_clear) {
      ++disagreements;
      CHECK_FALSE(index_clear);
    }
  }
  INFO("blocked " << blocked << " of " << lines << ", disagreements " << disagreements);
  CHECK(blocked > lines / 4);  // the scene is dense enough for the test to mean something
  CHECK(blocked < lines * 3 / 4);
  CHECK(disagreements <= lines / 200);
}

TEST_CASE("lines through a bundle give the same answers as single lines (seeded)", "[sight]") {
  std::mt19937 random(424242);
  std::uniform_real_distribution<double> coordinate(-2, 2);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_real_distribution<double> size(0.05, 0.6);
  std::vector<PlacedShape> shapes;
  for (int i = 0; i < 40; ++i) {
    const Shape shape = i % 4 == 0   ? Shape::box(size(random), size(random), size(random))
                        : i % 4 == 1 ? Shape::cylinder(size(random) / 2, size(random))
                        : i % 4 == 2 ? Shape::sphere(size(random) / 2)
                                     : Shape::capsule(size(random) / 3, size(random));
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(unit(random) * M_PI, Vec3(unit(random), unit(random), 1).normalized())
            .toRotationMatrix();
    shapes.push_back(placed(shape, Vec3(coordinate(random), coordinate(random), coordinate(random)),
                            object_owner(i), rotation));
  }
  const SightIndex index(shapes);
  selfsim::SightBundle bundle;
  int lines = 0;
  int gathered = 0;
  for (int group = 0; group < 300; ++group) {
    const Vec3 from(coordinate(random), coordinate(random), coordinate(random));
    const int target = group % 40;
    const Vec3 centre = shapes[target].pose.translation();
    const double radius = selfsim::bounding_radius(shapes[target].shape);
    SightIgnore ignore;
    ignore.add(object_owner(target), true);
    index.gather(from, centre, radius, ignore, bundle);
    gathered += bundle.size();
    for (int k = 0; k < 20; ++k) {
      Vec3 offset(unit(random), unit(random), unit(random));
      if (offset.norm() > 1) offset /= offset.norm();
      const Vec3 to = centre + radius * offset;
      CHECK(index.line_clear(bundle, to) == index.line_clear(from, to, ignore));
      ++lines;
    }
  }
  // The bundle must actually leave shapes out, or it saves nothing.
  CHECK(gathered < 300 * 39 / 2);
}

TEST_CASE("lines through bundles gathered from one eye's fan give single lines' answers (seeded)",
          "[sight]") {
  std::mt19937 random(97531);
  std::uniform_real_distribution<double> coordinate(-2, 2);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_real_distribution<double> size(0.05, 0.6);
  std::vector<PlacedShape> shapes;
  for (int i = 0; i < 40; ++i) {
    const Shape shape = i % 4 == 0   ? Shape::box(size(random), size(random), size(random))
                        : i % 4 == 1 ? Shape::cylinder(size(random) / 2, size(random))
                        : i % 4 == 2 ? Shape::sphere(size(random) / 2)
                                     : Shape::capsule(size(random) / 3, size(random));
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(unit(random) * M_PI, Vec3(unit(random), unit(random), 1).normalized())
            .toRotationMatrix();
    // Two shapes to an owner, as a body has parts: a target's bundle then leaves its own out.
    shapes.push_back(placed(shape, Vec3(coordinate(random), coordinate(random), coordinate(random)),
                            agent_owner(i / 2, i % 2), rotation));
  }
  const SightIndex index(shapes);
  selfsim::SightFan fan;
  selfsim::SightBundle outer;
  selfsim::SightBundle inner;
  selfsim::SightBundle plain;
  int lines = 0;
  int blocked = 0;
  int fan_size = 0;    // shapes in the bundles gathered from the fan
  int plain_size = 0;  // and in those gathered from every shape
  for (int eye = 0; eye < 60; ++eye) {
    // Some eyes sit inside a shape's bounding ball, where every direction is in its cone.
    const Vec3 from = eye % 10 == 0
                          ? shapes[eye % 40].pose.translation() + Vec3(0.01, 0, 0)
                          : Vec3(coordinate(random), coordinate(random), coordinate(random));
    index.look_from(from, fan);
    for (int owner = 0; owner < 20; ++owner) {
      const PlacedShape& first = shapes[2 * owner];
      const PlacedShape& second = shapes[2 * owner + 1];
      SightIgnore ignore;
      ignore.add(agent_owner(owner, 0), true);
      // One ball around both parts, then each part's own from it, as perception gathers.
      const Vec3 centre = (first.pose.translation() + second.pose.translation()) / 2;
      const double radius = std::max((first.pose.translation() - centre).norm() +
                                         selfsim::bounding_radius(first.shape),
                                     (second.pose.translation() - centre).norm() +
                                         selfsim::bounding_radius(second.shape)) *
                                (1 + 1e-9) +
                            1e-6;
      index.gather(fan, centre, radius, ignore, outer);
      for (const PlacedShape* part : {&first, &second}) {
        const Vec3 part_centre = part->pose.translation();
        const double part_radius = selfsim::bounding_radius(part->shape);
        index.gather_within(fan, outer, part_centre, part_radius, inner);
        index.gather(from, part_centre, part_radius, ignore, plain);
        fan_size += inner.size();
        plain_size += plain.size();
        for (int k = 0; k < 8; ++k) {
          Vec3 offset(unit(random), unit(random), unit(random));
          if (offset.norm() > 1) offset /= offset.norm();
          const Vec3 to = part_centre + part_radius * offset;
          const bool truth = index.line_clear(from, to, ignore);
          CHECK(index.line_clear(inner, to) == truth);
          ++lines;
          if (!truth) ++blocked;
        }
      }
    }
  }
  CHECK(blocked > lines / 5);  // dense enough for the answers to mean something
  // The cone leaves most shapes out, as the plain gather does, or it saves nothing.
  const int gathers = 60 * 40;
  CHECK(fan_size < gathers * 38 / 4);
  CHECK(fan_size < plain_size * 3 / 2);
}
