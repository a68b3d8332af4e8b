// Motion of the real mobile manipulator (robots/mobile_manipulator): its postures are valid and
// reachable from each other, checked densely; its base drives around a table.
#include <catch2/catch.hpp>
#include <random>

#include "fixtures.hpp"
#include "planners/motion.hpp"

using namespace selfsim;

namespace {

struct RobotRoom {
  std::shared_ptr<SceneModel> model;
  WorldState world;
};

// The mobile manipulator at the origin facing +x, a table ahead, a human beyond it.
RobotRoom robot_room() {
  RobotRoom r;
  r.model = std::make_shared<SceneModel>();
  const std::string dir = std::string(SELFSIM_SOURCE_DIR) + "/robots/mobile_manipulator/";
  AgentModel robot;
  robot.name = "robot";
  robot.kind = AgentModel::Kind::kRobot;
  robot.robot = RobotModel::load(dir + "robot.urdf", dir + "robot.sidecar.json");
  r.model->agents.push_back(robot);
  AgentModel human;
  human.name = "human";
  r.model->agents.push_back(human);
  auto body = [&](const std::string& name, Shape shape, Vec3 at) {
    StaticBody b;
    b.name = name;
    b.shape = shape;
    b.pose = Pose::Identity();
    b.pose.translation() = at;
    r.model->bodies.push_back(b);
  };
  body("table", Shape::box(0.8, 1.6, 0.75), Vec3(1.5, 0, 0.375));
  body("wall_west", Shape::box(0.2, 6, 2), Vec3(-2, 0, 1));
  body("wall_east", Shape::box(0.2, 6, 2), Vec3(5, 0, 1));
  body("wall_south", Shape::box(7, 0.2, 2), Vec3(1.5, -3, 1));
  body("wall_north", Shape::box(7, 0.2, 2), Vec3(1.5, 3, 1));
  AgentState me;
  me.joints = robot.robot->home();
  me.held.assign(robot.robot->hands().size(), -1);
  r.world.agents.push_back(me);
  AgentState h;
  h.base = Pose2{3.5, 0, M_PI};
  h.held = {-1, -1};
  r.world.agents.push_back(h);
  return r;
}

std::vector<double> posture(const RobotModel& robot, int hand, const std::string& name) {
  const int p = robot.find_posture(hand, name);
  REQUIRE(p >= 0);
  return robot.postures()[p].arm_values;
}

}  // namespace

TEST_CASE("every named posture of the mobile manipulator is free of collision", "[robot]") {
  RobotRoom r = robot_room();
  const RobotModel& robot = *r.model->agents[0].robot;
  CollisionOptions padded;
  padded.padding = MotionSettings{}.padding;
  CollisionWorld world(r.model, r.world, 0, padded);
  REQUIRE(world.first_contact(r.world.agents[0].base, robot.home()) == std::nullopt);
  for (const RobotPosture& p : robot.postures()) {
    Eigen::VectorXd q = robot.home();
    for (std::size_t i = 0; i < p.arm_values.size(); ++i)
      q[robot.hands()[p.hand].arm_q_indices[i]] = p.arm_values[i];
    const auto contact = world.first_contact(r.world.agents[0].base, q);
    INFO(robot.hands()[p.hand].name << " " << p.name << ": "
                                    << (contact ? contact->description : "free"));
    CHECK_FALSE(contact.has_value());
  }
}

TEST_CASE("the mobile manipulator's arms move between postures without collision", "[robot]") {
  RobotRoom r = robot_room();
  const RobotModel& robot = *r.model->agents[0].robot;
  MotionPlanner planner(r.model, 4);
  for (int hand = 0; hand < static_cast<int>(robot.hands().size()); ++hand) {
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"home", "behind"}, {"front", "side"}, {"behind", "front"}}) {
      WorldState world = r.world;
      const std::vector<double> start = posture(robot, hand, from);
      for (std::size_t i = 0; i < start.size(); ++i)
        world.agents[0].joints[robot.hands()[hand].arm_q_indices[i]] = start[i];
      const MotionResult m = planner.plan_arm(world, 0, hand, posture(robot, hand, to));
      INFO(robot.hands()[hand].name << " " << from << " -> " << to << ": " << m.reason);
      REQUIRE(m.solved());
      CHECK(m.trajectory.duration() > 0);
      CHECK(test::dense_collision(*r.model, world, 0, m.trajectory) == "");
    }
  }
}

TEST_CASE("the mobile manipulator drives around the table to the far side", "[robot]") {
  RobotRoom r = robot_room();
  MotionPlanner planner(r.model, 4);
  const MotionResult m = planner.plan_base(r.world, 0, Pose2{2.6, 0.5, M_PI});
  INFO(m.reason);
  REQUIRE(m.solved());
  CHECK(test::dense_collision(*r.model, r.world, 0, m.trajectory) == "");
}

TEST_CASE("the arm fast path agrees with the full check on the mobile manipulator", "[robot]") {
  RobotRoom r = robot_room();
  const RobotModel& robot = *r.model->agents[0].robot;
  // Near the table, so that some arm states touch it.
  r.world.agents[0].base = Pose2{0, 0.85, -M_PI / 2};
  CollisionWorld world(r.model, r.world, 0);
  std::mt19937 random(7);
  for (int hand = 0; hand < static_cast<int>(robot.hands().size()); ++hand) {
    world.fix_base_for_arm(r.world.agents[0].base, r.world.agents[0].joints, hand);
    int valid = 0, invalid = 0;
    for (int i = 0; i < 300; ++i) {
      Eigen::VectorXd q = r.world.agents[0].joints;
      for (int index : robot.hands()[hand].arm_q_indices) {
        const RobotJoint& joint = robot.joint_for_q(index);
        q[index] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(random);
      }
      const bool fast = world.is_valid_arm(q);
      const bool full = world.is_valid(r.world.agents[0].base, q);
      INFO("hand " << hand << " sample " << i);
      REQUIRE(fast == full);
      (full ? valid : invalid) += 1;
    }
    CHECK(valid > 0);
    CHECK(invalid > 0);
  }
}
