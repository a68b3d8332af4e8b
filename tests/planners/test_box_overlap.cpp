// The oriented-box rejection before exact collision tests: it may call a pair apart only when FCL's
// exact test finds the shapes apart, and it must reject most of the pairs whose axis-aligned boxes
// overlap without the shapes touching (what it is for).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "engine/model/bodies.hpp"
#include "planners/box_overlap.hpp"
#include "planners/collision.hpp"

using namespace selfsim;

namespace {

Pose placed(const Vec3& at, double yaw, double pitch, double roll) {
  Pose pose = Pose::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                   Eigen::AngleAxisd(roll, Vec3::UnitX()))
                      .toRotationMatrix();
  pose.translation() = at;
  return pose;
}

// Axis-aligned boxes of two placed shapes overlap (from the oriented boxes' corners).
bool aabbs_overlap(const Pose& a, const Vec3& ha, const Pose& b, const Vec3& hb) {
  const Vec3 ra = a.linear().cwiseAbs() * ha;
  const Vec3 rb = b.linear().cwiseAbs() * hb;
  const Vec3 d = (a.translation() - b.translation()).cwiseAbs();
  return (d.array() <= (ra + rb).array()).all();
}

}  // namespace

TEST_CASE("bounding half extents hold each padded primitive", "[box_overlap]") {
  CHECK(bounding_half_extents(Shape::box(0.2, 0.4, 0.6), 0.01).isApprox(Vec3(0.11, 0.21, 0.31)));
  CHECK(bounding_half_extents(Shape::cylinder(0.1, 0.5), 0.0).isApprox(Vec3(0.1, 0.1, 0.25)));
  CHECK(bounding_half_extents(Shape::sphere(0.3), 0.02).isApprox(Vec3(0.32, 0.32, 0.32)));
  CHECK(bounding_half_extents(Shape::capsule(0.1, 0.4), 0.0).isApprox(Vec3(0.1, 0.1, 0.3)));
}

TEST_CASE("boxes are apart along a face normal, and not when they overlap", "[box_overlap]") {
  const Vec3 half(0.5, 0.5, 0.5);
  CHECK(boxes_apart(placed({0, 0, 0}, 0, 0, 0), half, placed({1.01, 0, 0}, 0, 0, 0), half));
  CHECK_FALSE(boxes_apart(placed({0, 0, 0}, 0, 0, 0), half, placed({0.99, 0, 0}, 0, 0, 0), half));
  // Turned by 45 degrees, b's edge reaches 0.5 * sqrt(2) from its centre.
  const double reach = 0.5 + 0.5 * std::sqrt(2.0);
  CHECK(boxes_apart(placed({0, 0, 0}, 0, 0, 0), half, placed({reach + 0.01, 0, 0}, M_PI / 4, 0, 0),
                    half));
  CHECK_FALSE(boxes_apart(placed({0, 0, 0}, 0, 0, 0), half,
                          placed({reach - 0.01, 0, 0}, M_PI / 4, 0, 0), half));
}

TEST_CASE("the rejection never calls touching shapes apart and rejects most near misses",
          "[box_overlap]") {
  const Shape shapes[] = {Shape::box(0.25, 0.4, 0.95), Shape::cylinder(0.045, 0.3),
                          Shape::sphere(0.12), Shape::capsule(0.04, 0.28),
                          Shape::box(0.07, 0.03, 0.08)};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-0.6, 0.6), angle(-M_PI, M_PI);
  int touching = 0, near_misses = 0, rejected = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Shape& sa = shapes[trial % 5];
    const Shape& sb = shapes[(trial / 5) % 5];
    const double padding = (trial % 3) * 0.005;
    const Pose a = placed({offset(random), offset(random), offset(random)}, angle(random),
                          angle(random), angle(random));
    const Pose b = placed({offset(random), offset(random), offset(random)}, angle(random),
                          angle(random), angle(random));
    const Vec3 ha = bounding_half_extents(sa, padding), hb = bounding_half_extents(sb, padding);
    Shape grown_a = sa, grown_b = sb;  // the padded shapes FCL tests
    for (Shape* s : {&grown_a, &grown_b}) {
      s->size += Vec3::Constant(2 * padding);
      s->radius += padding;
      if (s->kind == ShapeKind::kCylinder) s->length += 2 * padding;
    }
    const bool overlap = shapes_overlap(PlacedShape{grown_a, a, {}}, PlacedShape{grown_b, b, {}});
    const bool apart = boxes_apart(a, ha, b, hb);
    if (overlap) {
      ++touching;
      INFO("trial " << trial);
      REQUIRE_FALSE(apart);
    } else if (aabbs_overlap(a, ha, b, hb)) {
      ++near_misses;
      rejected += apart;
    }
  }
  CHECK(touching > 1000);     // the trials do test the rule
  CHECK(near_misses > 1000);  // and the pairs it is for
  CHECK(rejected > near_misses / 2);
}
