// Reaching: a target beyond what the arm can reach fails at once, and that test never refuses a
// target the arm does reach.
#include <catch2/catch.hpp>
#include <random>

#include "actions/reach.hpp"
#include "engine/model/robot_model.hpp"
#include "game.hpp"

using namespace selfsim;
using test::Game;

TEST_CASE("a target beyond the arm's reach fails at once, saying how far it is") {
  Game game;
  const ActionQuery query = game.query();
  const AgentState& me = game.world.agents[game.robot];
  // Two metres above the robot: no arm comes near.
  const Vec3 target(me.base.x, me.base.y, 3.0);
  for (const char* hand : {"left", "right"}) {
    INFO(hand);
    const Expected<std::vector<double>> arm = actions::solve_reach(query, game.hand(hand), target);
    REQUIRE_FALSE(arm.ok());
    CHECK_THAT(arm.error(), Catch::StartsWith(std::string("the ") + hand +
                                              " hand cannot reach "
                                              "there: it is "));
    CHECK_THAT(arm.error(),
               Catch::Contains(" m from the arm's first joint, which the hand can be "));
  }
}

TEST_CASE("the reach test never refuses a target the arm reaches") {
  Game game;
  const RobotModel& robot = *game.scene->agents[game.robot].robot;
  const AgentState& me = game.world.agents[game.robot];
  std::mt19937 random(11);
  std::vector<Pose> links;
  int solved = 0;
  for (int hand = 0; hand < static_cast<int>(robot.hands().size()); ++hand) {
    const RobotHand& h = robot.hands()[hand];
    for (int trial = 0; trial < 15; ++trial) {
      // The grasp point of random arm values within the limits is reachable by construction.
      Eigen::VectorXd q = me.joints;
      for (int index : h.arm_q_indices) {
        const RobotJoint& joint = robot.joint_for_q(index);
        const bool limited = joint.type != RobotJoint::Type::kContinuous;
        std::uniform_real_distribution<double> value(limited ? joint.lower : -M_PI,
                                                     limited ? joint.upper : M_PI);
        q[index] = value(random);
      }
      forward_kinematics(robot, me.base, q, links);
      const Vec3 target = (links[h.link] * h.grasp).translation();
      INFO("hand " << h.name << " trial " << trial);
      const Expected<std::vector<double>> arm = actions::solve_reach(game.query(), hand, target);
      // It may miss from its seeds or collide, but is never refused as out of reach.
      if (!arm.ok()) {
        CHECK_THAT(arm.error(), !Catch::Contains("from the arm's first joint"));
      } else {
        ++solved;
      }
    }
  }
  CHECK(solved > 0);
}
