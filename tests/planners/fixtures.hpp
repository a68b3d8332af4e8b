// Hand-built test scenes for the motion planners, and an independent dense collision check.
#pragma once

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/bodies.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/model/scene.hpp"
#include "planners/collision.hpp"
#include "planners/trajectory.hpp"

namespace selfsim::test {

/// A small robot built by hand: a base box, a tall torso, and one planar two-joint arm on its
/// right side at 1 m height (shoulder yaw q0 at (0, -0.17), elbow yaw q1; upper arm 0.4 m,
/// forearm 0.3 m, capsules of radius 0.04) ending in a spherical hand; the grasp frame is 0.1 m
/// beyond the hand. The upper arm's capsule overlaps the torso (adjacent links).
inline std::shared_ptr<RobotModel> make_arm_robot() {
  auto robot = std::make_shared<RobotModel>();
  robot->name_ = "tester";
  auto link = [&](const std::string& name, int parent_joint, Shape shape, Pose origin) {
    RobotLink l;
    l.name = name;
    l.parent_joint = parent_joint;
    l.shapes.push_back(LinkShape{shape, origin});
    robot->links_.push_back(l);
  };
  Pose base_origin = Pose::Identity();
  base_origin.translation() = Vec3(0, 0, 0.2);
  link("base", -1, Shape::box(0.5, 0.5, 0.4), base_origin);
  Pose torso_origin = Pose::Identity();
  torso_origin.translation() = Vec3(0, 0, 0.8);
  link("torso", 0, Shape::box(0.3, 0.3, 0.8), torso_origin);
  // Capsules lie along local x: rotate their z axis onto x.
  auto along_x = [](double centre) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()).toRotationMatrix();
    p.translation() = Vec3(centre, 0, 0);
    return p;
  };
  link("upper_arm", 1, Shape::capsule(0.04, 0.4), along_x(0.2));
  link("forearm", 2, Shape::capsule(0.04, 0.3), along_x(0.15));
  link("hand", 3, Shape::sphere(0.05), Pose::Identity());

  auto joint = [&](const std::string& name, RobotJoint::Type type, int parent, int child, Vec3 at,
                   int q, double velocity) {
    RobotJoint j;
    j.name = name;
    j.type = type;
    j.parent_link = parent;
    j.child_link = child;
    j.origin = Pose::Identity();
    j.origin.translation() = at;
    j.axis = Vec3::UnitZ();
    j.lower = -2.6;
    j.upper = 2.6;
    j.max_velocity = velocity;
    j.q_index = q;
    robot->joints_.push_back(j);
  };
  joint("torso_fixed", RobotJoint::Type::kFixed, 0, 1, Vec3(0, 0, 0), -1, 1);
  joint("shoulder", RobotJoint::Type::kRevolute, 1, 2, Vec3(0, -0.17, 1.0), 0, 1.0);
  joint("elbow", RobotJoint::Type::kRevolute, 2, 3, Vec3(0.4, 0, 0), 1, 2.0);
  joint("wrist", RobotJoint::Type::kFixed, 3, 4, Vec3(0.3, 0, 0), -1, 1);
  robot->q_to_joint_ = {1, 2};
  RobotHand hand;
  hand.name = "right";
  hand.link = 4;
  hand.grasp = Pose::Identity();
  hand.grasp.translation() = Vec3(0.1, 0, 0);
  hand.arm_q_indices = {0, 1};
  robot->hands_.push_back(hand);
  robot->dof_ = 2;
  robot->home_ = Eigen::VectorXd::Zero(2);
  return robot;
}

/// The competitive game's scene (examples/competitive_game/scene.json), loaded once.
inline const Scene& game_scene() {
  static const Scene loaded =
      load_scene(std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json");
  return loaded;
}

/// Turns a static body by `yaw` about the vertical, after tilting it by `tilt` about its x axis.
inline void turn_body(StaticBody& body, double yaw, double tilt) {
  body.pose.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix() *
                       Eigen::AngleAxisd(tilt, Vec3::UnitX()).toRotationMatrix();
}

/// A room 8 m x 6 m with walls, a robot at the origin facing +x, and a human in a corner.
struct TestScene {
  std::shared_ptr<SceneModel> model;
  WorldState world;

  int add_body(const std::string& name, Shape shape, Vec3 at) {
    StaticBody b;
    b.name = name;
    b.shape = shape;
    b.pose = Pose::Identity();
    b.pose.translation() = at;
    model->bodies.push_back(b);
    return static_cast<int>(model->bodies.size()) - 1;
  }
  int add_object(const std::string& id, Shape shape, Vec3 at) {
    ObjectModel o;
    o.id = id;
    o.kind = id;
    o.shape = shape;
    model->objects.push_back(o);
    ObjectState s;
    s.pose = Pose::Identity();
    s.pose.translation() = at;
    world.objects.push_back(s);
    return static_cast<int>(model->objects.size()) - 1;
  }
  /// Puts object `object` in the robot's hand (both the object's and the agent's records).
  void hold(int object) {
    world.objects[object].holder = 0;
    world.objects[object].hand = 0;
    world.agents[0].held[0] = object;
    apply_holding(*model, world);
  }
};

inline TestScene make_room() {
  TestScene t;
  t.model = std::make_shared<SceneModel>();
  t.model->name = "test room";
  t.add_body("wall_south", Shape::box(8, 0.2, 2), Vec3(2, -3, 1));
  t.add_body("wall_north", Shape::box(8, 0.2, 2), Vec3(2, 3, 1));
  t.add_body("wall_west", Shape::box(0.2, 6, 2), Vec3(-2, 0, 1));
  t.add_body("wall_east", Shape::box(0.2, 6, 2), Vec3(6, 0, 1));
  AgentModel robot;
  robot.name = "robot";
  robot.kind = AgentModel::Kind::kRobot;
  robot.robot = make_arm_robot();
  robot.hands = 1;
  t.model->agents.push_back(robot);
  AgentModel human;
  human.name = "human";
  human.kind = AgentModel::Kind::kHuman;
  t.model->agents.push_back(human);
  AgentState r;
  r.joints = Eigen::VectorXd::Zero(2);
  r.held = {-1};
  t.world.agents.push_back(r);
  AgentState h;
  h.base = Pose2{5, 2.4, M_PI};
  h.held = {-1, -1};
  t.world.agents.push_back(h);
  return t;
}

/// The first overlap found by sampling the trajectory every `step_m` metres of base travel and
/// `step_rad` of any joint or heading, each sample checked pair by pair with fresh FCL objects
/// built from engine::world_shapes (no broadphase, no padding, not the planner's checker).
/// Empty when the whole motion is free.
inline std::string dense_collision(const SceneModel& scene, WorldState world, int agent,
                                   const Trajectory& trajectory, double step_m = 0.01,
                                   double step_rad = M_PI / 180) {
  const RobotModel& robot = *scene.agents[agent].robot;
  std::vector<std::pair<int, int>> allowed = robot.allowed_collisions();
  for (const RobotJoint& j : robot.joints()) allowed.emplace_back(j.parent_link, j.child_link);
  auto is_allowed = [&](int a, int b) {
    for (const auto& [x, y] : allowed)
      if ((x == a && y == b) || (x == b && y == a)) return true;
    return false;
  };
  const auto& points = trajectory.waypoints();
  std::vector<double> times;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const TrajectoryPoint& a = points[i];
    const TrajectoryPoint& b = points[i + 1];
    double largest = std::hypot(b.base.x - a.base.x, b.base.y - a.base.y) / step_m;
    largest = std::max(largest, std::abs(wrap_angle(b.base.yaw - a.base.yaw)) / step_rad);
    largest = std::max(largest, (b.joints - a.joints).cwiseAbs().maxCoeff() / step_rad);
    const int steps = std::max(1, static_cast<int>(std::ceil(largest)));
    for (int k = 0; k < steps; ++k) times.push_back(a.time + (b.time - a.time) * k / steps);
  }
  times.push_back(trajectory.duration());
  for (double t : times) {
    const TrajectoryPoint p = trajectory.sample(t);
    world.agents[agent].base = p.base;
    world.agents[agent].joints = p.joints;
    apply_holding(scene, world);
    const std::vector<PlacedShape> shapes = world_shapes(scene, world);
    auto mine = [&](const PlacedShape& s) {
      if (s.owner.kind == ShapeOwner::Kind::kAgent) return s.owner.index == agent;
      return s.owner.kind == ShapeOwner::Kind::kObject &&
             world.objects[s.owner.index].holder == agent;
    };
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      if (!mine(shapes[i])) continue;
      for (std::size_t k = 0; k < shapes.size(); ++k) {
        if (k == i || (mine(shapes[k]) && k < i)) continue;
        const PlacedShape& a = shapes[i];
        const PlacedShape& b = shapes[k];
        auto my_link = [&](const PlacedShape& s) {
          return s.owner.kind == ShapeOwner::Kind::kAgent && s.owner.index == agent;
        };
        auto my_held = [&](const PlacedShape& s) {
          return s.owner.kind == ShapeOwner::Kind::kObject && mine(s);
        };
        if (my_link(a) && my_link(b) &&
            (a.owner.part == b.owner.part || is_allowed(a.owner.part, b.owner.part)))
          continue;
        if ((my_held(a) && my_link(b)) || (my_link(a) && my_held(b))) {
          // A held object may touch its own hand link and the links next to it.
          const PlacedShape& held = my_held(a) ? a : b;
          const int link = my_held(a) ? b.owner.part : a.owner.part;
          const int hand_link = robot.hands()[world.objects[held.owner.index].hand].link;
          if (link == hand_link || is_allowed(link, hand_link)) continue;
        }
        if (shapes_overlap(a, b))
          return "t=" + std::to_string(t) + " owner kind " +
                 std::to_string(static_cast<int>(a.owner.kind)) + "/" +
                 std::to_string(a.owner.part) + " with kind " +
                 std::to_string(static_cast<int>(b.owner.kind)) + " index " +
                 std::to_string(b.owner.index) + " part " + std::to_string(b.owner.part);
      }
    }
  }
  return "";
}

/// Whether two trajectories are the same to the last bit: times, bases and joints.
inline bool same_bytes(const Trajectory& a, const Trajectory& b) {
  if (a.waypoints().size() != b.waypoints().size()) return false;
  for (std::size_t i = 0; i < a.waypoints().size(); ++i) {
    const TrajectoryPoint& p = a.waypoints()[i];
    const TrajectoryPoint& q = b.waypoints()[i];
    if (std::memcmp(&p.time, &q.time, sizeof p.time) != 0 ||
        std::memcmp(&p.base, &q.base, sizeof p.base) != 0 || p.joints.size() != q.joints.size() ||
        std::memcmp(p.joints.data(), q.joints.data(), sizeof(double) * p.joints.size()) != 0)
      return false;
  }
  return true;
}

}  // namespace selfsim::test
