// The FCL collision world: the world, the robot's own links, held objects, ignored owners.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "fixtures.hpp"
#include "planners/collision.hpp"

using namespace selfsim;

namespace {

Eigen::VectorXd arm(double shoulder, double elbow) {
  Eigen::VectorXd q(2);
  q << shoulder, elbow;
  return q;
}

// The base fast path against the full check with the arm at home, at the bases (1, y, yaw) for
// y from `from` to `to` by 5 mm: each must agree. How many of those bases are invalid.
int invalid_bases_agreeing(CollisionWorld& world, double yaw, double from, double to) {
  world.fix_joints(arm(0, 0));
  int invalid = 0;
  for (double y = from; y <= to; y += 0.005) {
    INFO("y " << y);
    const Pose2 base{1, y, yaw};
    const bool valid = world.is_valid(base, arm(0, 0));
    CHECK(world.is_valid_base(base) == valid);
    invalid += valid ? 0 : 1;
  }
  return invalid;
}

}  // namespace

TEST_CASE("a robot in open floor space touches nothing", "[collision]") {
  test::TestScene t = test::make_room();
  CollisionWorld world(t.model, t.world, 0);
  CHECK(world.is_valid(Pose2{0, 0, 0}, arm(0, 0)));
  // The nearest pair is the robot's own: the forearm's cap is 0.21 m from the torso's face.
  CHECK(world.min_distance(Pose2{0, 0, 0}, arm(0, 0)) == Approx(0.21));
}

TEST_CASE("a robot overlapping a wall is invalid and the contact names the wall", "[collision]") {
  test::TestScene t = test::make_room();
  CollisionWorld world(t.model, t.world, 0);
  const auto contact = world.first_contact(Pose2{5.8, 0, 0}, arm(0, 0));
  REQUIRE(contact.has_value());
  CHECK(contact->description.find("wall_east") != std::string::npos);
  CHECK(world.min_distance(Pose2{5.8, 0, 0}, arm(0, 0)) <= 0);
}

TEST_CASE("an arm folded into the torso collides with the robot itself", "[collision]") {
  test::TestScene t = test::make_room();
  CollisionWorld world(t.model, t.world, 0);
  const auto contact = world.first_contact(Pose2{0, 0, 0}, arm(0.8, 2.6));
  REQUIRE(contact.has_value());
  CHECK(contact->description.find("link `torso`") != std::string::npos);
}

TEST_CASE("adjacent links may overlap without being a collision", "[collision]") {
  test::TestScene t = test::make_room();
  // The upper arm's capsule does reach into the torso at home ...
  std::vector<PlacedShape> shapes;
  append_agent_shapes(*t.model, t.world, 0, shapes);
  const PlacedShape& torso = shapes[1];
  const PlacedShape& upper_arm = shapes[2];
  REQUIRE(shapes_overlap(torso, upper_arm));
  // ... and yet home is a valid state.
  CollisionWorld world(t.model, t.world, 0);
  CHECK(world.is_valid(Pose2{0, 0, 0}, arm(0, 0)));
}

TEST_CASE("the other agents' bodies are obstacles", "[collision]") {
  test::TestScene t = test::make_room();
  CollisionWorld world(t.model, t.world, 0);
  const auto contact = world.first_contact(Pose2{4.5, 2.4, 0}, arm(0, 0));
  REQUIRE(contact.has_value());
  CHECK(contact->description.find("agent `human`") != std::string::npos);
}

TEST_CASE("a held object collides with the world but not with its own hand", "[collision]") {
  test::TestScene t = test::make_room();
  const int stick = t.add_object("stick", Shape::box(0.6, 0.04, 0.04), Vec3(0, 0, 0));
  t.add_body("pole", Shape::cylinder(0.04, 1.0), Vec3(1.0, -0.17, 1.0));
  t.hold(stick);
  // The stick overlaps the hand sphere and the forearm at its grasp ...
  std::vector<PlacedShape> shapes;
  append_agent_shapes(*t.model, t.world, 0, shapes);
  PlacedShape stick_shape{t.model->objects[stick].shape, t.world.objects[stick].pose, {}};
  REQUIRE(shapes_overlap(stick_shape, shapes[4]));
  // ... which is allowed, while the pole it reaches into is not.
  CollisionWorld world(t.model, t.world, 0);
  const auto contact = world.first_contact(Pose2{0, 0, 0}, arm(0, 0));
  REQUIRE(contact.has_value());
  CHECK(contact->description == "object `stick` touches static body `pole`");
  // Without the stick, the bare arm stops short of the pole.
  CHECK(world.is_valid(Pose2{0, 0, 0}, arm(-0.5, 0)));
  CollisionOptions bare;
  bare.check_held_objects = false;
  CHECK(CollisionWorld(t.model, t.world, 0, bare).is_valid(Pose2{0, 0, 0}, arm(0, 0)));
}

TEST_CASE("a hand on a frame without shapes holds against the link that carries it",
          "[collision]") {
  // As URDFs from ROS write an arm's end: the hand is `tool0`, a frame without shapes fixed to
  // `flange`, itself without shapes, fixed to the hand sphere. A stick held 0.1 m beyond tool0
  // overlaps the sphere, which carries it, and the forearm joined to the sphere: allowed, as for
  // a hand link with shapes of its own.
  test::TestScene t = test::make_room();
  const std::shared_ptr<RobotModel> tool_robot = test::make_arm_robot();
  RobotModel& robot = *tool_robot;
  const auto frame = [&](const std::string& name, int parent) {
    RobotLink link;
    link.name = name;
    link.parent_joint = static_cast<int>(robot.joints_.size());
    robot.links_.push_back(link);
    RobotJoint joint;
    joint.name = name + "_fixed";
    joint.type = RobotJoint::Type::kFixed;
    joint.parent_link = parent;
    joint.child_link = static_cast<int>(robot.links_.size()) - 1;
    joint.origin = Pose::Identity();
    robot.joints_.push_back(joint);
    return joint.child_link;
  };
  const int flange = frame("flange", 4);
  robot.hands_[0].link = frame("tool0", flange);
  t.model->agents[0].robot = tool_robot;
  const int stick = t.add_object("stick", Shape::box(0.3, 0.04, 0.04), Vec3(0, 0, 0));
  t.hold(stick);
  std::vector<PlacedShape> shapes;
  append_agent_shapes(*t.model, t.world, 0, shapes);
  PlacedShape stick_shape{t.model->objects[stick].shape, t.world.objects[stick].pose, {}};
  REQUIRE(shapes_overlap(stick_shape, shapes[4]));  // the hand sphere
  REQUIRE(shapes_overlap(stick_shape, shapes[3]));  // the forearm
  CollisionWorld world(t.model, t.world, 0);
  const auto contact = world.first_contact(Pose2{0, 0, 0}, arm(0, 0));
  CHECK_FALSE(contact.has_value());
  // It still may not touch the torso, two shaped links away.
  CHECK_FALSE(world.is_valid(Pose2{0, 0, 0}, arm(0.8, 2.6)));
}

TEST_CASE("an ignored owner is left out of the world", "[collision]") {
  test::TestScene t = test::make_room();
  const int cup = t.add_object("cup", Shape::cylinder(0.04, 0.1), Vec3(0.72, -0.17, 1.0));
  CHECK_FALSE(CollisionWorld(t.model, t.world, 0).is_valid(Pose2{0, 0, 0}, arm(0, 0)));
  CollisionOptions options;
  options.ignored.push_back(ShapeOwner{ShapeOwner::Kind::kObject, cup, 0});
  CHECK(CollisionWorld(t.model, t.world, 0, options).is_valid(Pose2{0, 0, 0}, arm(0, 0)));
}

TEST_CASE("padding makes near misses collisions", "[collision]") {
  test::TestScene t = test::make_room();
  // The hand reaches 0.75 m ahead of the base's centre; the east wall's face is at x = 5.9.
  CollisionWorld exact(t.model, t.world, 0);
  CHECK(exact.is_valid(Pose2{5.9 - 0.75 - 0.003, 0, 0}, arm(0, 0)));
  CollisionOptions padded;
  padded.padding = 0.005;
  CHECK_FALSE(CollisionWorld(t.model, t.world, 0, padded)
                  .is_valid(Pose2{5.9 - 0.75 - 0.003, 0, 0}, arm(0, 0)));
}

TEST_CASE("the base and arm fast paths agree with the full check", "[collision]") {
  test::TestScene t = test::make_room();
  t.add_body("pole", Shape::cylinder(0.04, 1.0), Vec3(0.6, -0.6, 1.0));
  CollisionWorld world(t.model, t.world, 0);
  world.fix_joints(arm(0, 0));
  world.fix_base_for_arm(Pose2{0, 0, 0}, arm(0, 0), 0);
  for (double shoulder = -2.5; shoulder <= 2.5; shoulder += 0.1) {
    INFO("shoulder " << shoulder);
    CHECK(world.is_valid_arm(arm(shoulder, 0.3)) ==
          world.is_valid(Pose2{0, 0, 0}, arm(shoulder, 0.3)));
  }
  world.fix_joints(arm(0, 0));
  for (double x = -2; x <= 6; x += 0.25) {
    INFO("x " << x);
    CHECK(world.is_valid_base(Pose2{x, -2.5, 0.3}) ==
          world.is_valid(Pose2{x, -2.5, 0.3}, arm(0, 0)));
  }
}

TEST_CASE("the base fast path agrees with the full check at random poses among turned bodies",
          "[collision]") {
  // Turned bodies have FCL boxes larger than their own (around their bounding spheres): the fast
  // path's scan of the world must find what FCL's broadphase found.
  test::TestScene t = test::make_room();
  const int crate = t.add_body("crate", Shape::box(0.6, 0.3, 0.8), Vec3(1.0, 0.5, 0.4));
  test::turn_body(t.model->bodies[crate], 0.7, 0.3);
  t.add_body("pole", Shape::cylinder(0.05, 1.2), Vec3(2.5, -1.0, 0.6));
  t.add_body("ball", Shape::sphere(0.2), Vec3(3.5, 1.0, 0.9));
  CollisionOptions padded;
  padded.padding = 0.02;
  CollisionWorld world(t.model, t.world, 0, padded);
  world.fix_joints(arm(0.4, -0.6));
  std::mt19937 random(5);
  std::uniform_real_distribution<double> x(-1.5, 5.5), y(-2.5, 2.5), yaw(-M_PI, M_PI);
  int invalid = 0;
  for (int i = 0; i < 3000; ++i) {
    const Pose2 base{x(random), y(random), yaw(random)};
    INFO("base " << base.x << " " << base.y << " " << base.yaw);
    const bool valid = world.is_valid(base, arm(0.4, -0.6));
    CHECK(world.is_valid_base(base) == valid);
    invalid += valid ? 0 : 1;
  }
  CHECK(invalid > 100);
}

TEST_CASE("the base fast path sees what a padded corner touches", "[collision]") {
  // Padding grows each half extent of the base's box, so its corners reach farther than its
  // bounding ball grown by the padding: at 45 degrees the corner is what touches the south wall
  // (its face at y = -2.9) first.
  test::TestScene t = test::make_room();
  CollisionOptions padded;
  padded.padding = 0.3;
  CollisionWorld world(t.model, t.world, 0, padded);
  CHECK(invalid_bases_agreeing(world, M_PI / 4, -2.3, -2.0) > 0);
}

TEST_CASE("the base fast path's bound reaches a padded box's corners, across and up",
          "[collision]") {
  // The fast path asks the broadphase once, with a box round the robot's reach; a box grown by
  // the padding reaches up to (sqrt(3) - 1) x padding farther than its ball grown by it. Here
  // such a corner is the robot's farthest point, and it alone reaches what it touches.
  CollisionOptions padded;
  padded.padding = 0.3;
  SECTION("across: a flat base 2 m square, turned 45 degrees towards the south wall") {
    // Its padded corner reaches sqrt(2) x 1.3 = 1.84 m from the base's axis, the padded ball
    // 1.42 + 0.3 = 1.72 m; the wall's face is at y = -2.9.
    auto robot = test::make_arm_robot();
    robot->links_[0].shapes[0].shape = Shape::box(2, 2, 0.1);
    test::TestScene t = test::make_room();
    t.model->agents[0].robot = robot;
    CollisionWorld world(t.model, t.world, 0, padded);
    CHECK(invalid_bases_agreeing(world, M_PI / 4, -1.3, -0.95) > 0);
  }
  SECTION("up: a 0.3 m cube standing on its corner at 1.3 m, under ceilings of any height") {
    // Its padded corner reaches sqrt(3) x 0.45 = 0.78 m above its centre, the padded ball
    // 0.26 + 0.3 = 0.56 m.
    auto robot = test::make_arm_robot();
    Pose on_corner = Pose::Identity();
    on_corner.linear() =
        Eigen::Quaterniond::FromTwoVectors(Vec3(1, 1, 1), Vec3::UnitZ()).toRotationMatrix();
    on_corner.translation() = Vec3(0, 0, 1.3);
    robot->links_[1].shapes[0] = LinkShape{Shape::box(0.3, 0.3, 0.3), on_corner};
    int invalid = 0;
    for (double underside = 1.8; underside <= 2.2; underside += 0.01) {
      INFO("ceiling's underside at " << underside);
      test::TestScene t = test::make_room();
      t.model->agents[0].robot = robot;
      t.add_body("ceiling", Shape::box(8, 6, 0.2), Vec3(2, 0, underside + 0.1));
      CollisionWorld world(t.model, t.world, 0, padded);
      world.fix_joints(arm(0, 0));
      const Pose2 base{1, 0, 0};
      const bool valid = world.is_valid(base, arm(0, 0));
      CHECK(world.is_valid_base(base) == valid);
      invalid += valid ? 0 : 1;
    }
    CHECK(invalid > 0);
  }
}
