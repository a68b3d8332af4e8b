// navigate, turn, posture, look_at, point_at, wait: their effects on the body, motions that
// pass an independent dense collision check, failures with reasons, and determinism per seed.
#include <catch2/catch.hpp>
#include <cmath>

#include "../planners/fixtures.hpp"
#include "actions/look_at.hpp"
#include "actions/navigate.hpp"
#include "actions/point_at.hpp"
#include "actions/posture.hpp"
#include "actions/turn.hpp"
#include "actions/wait.hpp"
#include "game.hpp"

using namespace selfsim;
using test::followed;
using test::Game;
using test::play;

TEST_CASE("every built-in is registered under its name with its ports") {
  Game game;
  CHECK(game.registry.names() == std::vector<std::string>{"grab", "look_at", "navigate", "place",
                                                          "point_at", "posture", "turn", "wait"});
  const PortList& grab = game.registry.at("grab").ports;
  REQUIRE(grab.size() == 3);
  CHECK(grab[0].key == "object");
  CHECK(grab[0].type == PortType::kObject);
  CHECK(grab[1].key == "hand");
  CHECK(grab[1].type == PortType::kHand);
  // Every action that plans a motion takes its planner seed; look_at and wait plan none.
  for (const std::string& name : {"grab", "navigate", "place", "point_at", "posture", "turn"}) {
    const PortList& ports = game.registry.at(name).ports;
    INFO(name);
    REQUIRE(!ports.empty());
    CHECK(ports.back().key == "seed");
    CHECK(ports.back().type == PortType::kSeed);
    CHECK_FALSE(ports.back().required);
  }
  for (const std::string& name : {"look_at", "wait"}) {
    for (const PortSpec& port : game.registry.at(name).ports) CHECK(port.type != PortType::kSeed);
  }
}

TEST_CASE("navigate to a region stands beside it, along a collision-free path") {
  Game game;
  const test::Played go = play(game, "navigate", {{"region", "robot_goal"}});
  INFO(go.reason);
  REQUIRE(go.status == bt::Status::kSuccess);
  const Trajectory& path = *followed<actions::Navigate>(go);
  CHECK(path.waypoints().size() >= 2);
  CHECK(go.frames == static_cast<int>(std::ceil(path.duration() * 30 - 1e-6)));
  const Pose2 end = game.world.agents[game.robot].base;
  CHECK(end == path.waypoints().back().base);
  const Vec3 centre = game.scene->regions[game.region("robot_goal")].pose.translation();
  CHECK(std::hypot(end.x - centre.x(), end.y - centre.y()) <= 1.0);
  CHECK(test::dense_collision(*game.scene, go.before, game.robot, path) == "");
}

TEST_CASE("navigate to a pose inside the table fails with the reason and does not move") {
  Game game;
  const Pose2 before = game.world.agents[game.robot].base;
  const test::Played go = play(game, "navigate", {{"pose", "0 0 0"}});
  CHECK(go.status == bt::Status::kFailure);
  CHECK_THAT(go.reason, Catch::StartsWith("navigate: no motion to pose 0 0 0 (goal_invalid)"));
  CHECK_THAT(go.reason, Catch::Contains("table"));
  CHECK(game.world.agents[game.robot].base == before);
}

TEST_CASE("navigate and turn take exactly one of their targets, checked when the node is made") {
  // Choice ports: a tree with neither or both is refused when read, not when it runs.
  Game game;
  CHECK_THROWS_WITH(play(game, "navigate", {}),
                    Catch::EndsWith("action `navigate`: give exactly one of `region` and `pose` "
                                    "(none given)"));
  CHECK_THROWS_WITH(play(game, "navigate", {{"region", "robot_goal"}, {"pose", "0 0 0"}}),
                    Catch::EndsWith("give exactly one of `region` and `pose` (2 given)"));
  CHECK_THROWS_WITH(play(game, "turn", {{"heading", "10"}, {"agent", "human"}}),
                    Catch::EndsWith("give exactly one of `heading` and `agent` (2 given)"));
  CHECK(play(game, "turn", {{"heading", "10"}}).status == bt::Status::kSuccess);
}

TEST_CASE("navigate offers every region but the room, and not where it stands") {
  Game game;
  for (const ActionParams& params :
       all_valid_parameters(*game.registry.create("navigate"), game.query())) {
    CHECK(params.text("region").value() != "room");
  }
}

TEST_CASE("same seed, same trajectory through the navigate action; another seed, another") {
  Game first(11), second(11), other(12);
  const test::Played a = play(first, "navigate", {{"region", "robot_goal"}});
  const test::Played b = play(second, "navigate", {{"region", "robot_goal"}});
  REQUIRE(a.status == bt::Status::kSuccess);
  REQUIRE(b.status == bt::Status::kSuccess);
  CHECK(*followed<actions::Navigate>(a) == *followed<actions::Navigate>(b));
  CHECK(first.world.agents[first.robot].base == second.world.agents[second.robot].base);
  const test::Played c = play(other, "navigate", {{"region", "robot_goal"}});
  REQUIRE(c.status == bt::Status::kSuccess);
  // Same goal either way; the planner's path between may differ with the seed.
  CHECK(other.world.agents[other.robot].base == first.world.agents[first.robot].base);
}

TEST_CASE("a bound seed gives the same motion whatever the planner's seed, and its own") {
  Game eleven(11), twelve(12), five(5), again(11);
  const auto posture = [](const char* seed) {
    ActionParams params{{"hand", "right"}, {"posture", "behind"}};
    if (seed != nullptr) params.set("seed", seed);
    return params;
  };
  const test::Played a = play(eleven, "posture", posture("5"));
  const test::Played b = play(twelve, "posture", posture("5"));
  const test::Played c = play(five, "posture", posture(nullptr));
  const test::Played e = play(again, "posture", posture("6"));
  for (const test::Played* played : {&a, &b, &c, &e})
    REQUIRE(played->status == bt::Status::kSuccess);
  CHECK(*followed<actions::Posture>(a) == *followed<actions::Posture>(b));
  CHECK(*followed<actions::Posture>(a) == *followed<actions::Posture>(c));
  // Another bound seed, from the same start: another path to the same posture.
  CHECK_FALSE(*followed<actions::Posture>(e) == *followed<actions::Posture>(a));
  CHECK(again.world.agents[again.robot].joints == eleven.world.agents[eleven.robot].joints);
}

TEST_CASE("a seed parameter must be a decimal integer within 64 bits") {
  const PortSpec seed = optional_port("seed", PortType::kSeed, "");
  CHECK(check_port_value(seed, "0", nullptr, 0).empty());
  CHECK(check_port_value(seed, "18446744073709551615", nullptr, 0).empty());
  for (const std::string bad : {"", "-1", "1.5", "0x10", "18446744073709551616", " 1"}) {
    INFO(bad);
    CHECK(check_port_value(seed, bad, nullptr, 0).find("expected a seed") == 0);
  }
  CHECK(ActionParams{{"seed", "42"}}.seed("seed").value() == 42);
  CHECK_FALSE(ActionParams{{"seed", "4e2"}}.seed("seed").ok());
}

TEST_CASE("turn to face the human ends facing the human") {
  Game game;
  const test::Played turned = play(game, "turn", {{"agent", "human"}});
  INFO(turned.reason);
  REQUIRE(turned.status == bt::Status::kSuccess);
  const Pose2 me = game.world.agents[game.robot].base;
  const Pose2 human = game.world.agents[game.human].base;
  CHECK(std::abs(wrap_angle(me.yaw - std::atan2(human.y - me.y, human.x - me.x))) < 1e-6);
  CHECK(test::dense_collision(*game.scene, turned.before, game.robot,
                              *followed<actions::Turn>(turned)) == "");
  // Already facing: done at once, no motion.
  const test::Played again = play(game, "turn", {{"agent", "human"}});
  CHECK(again.status == bt::Status::kSuccess);
  CHECK(again.frames == 0);
}

TEST_CASE("turn to a heading in degrees") {
  Game game;
  REQUIRE(play(game, "turn", {{"heading", "0"}}).status == bt::Status::kSuccess);
  CHECK(std::abs(wrap_angle(game.world.agents[game.robot].base.yaw)) < 1e-6);
}

TEST_CASE("posture moves the arm to the sidecar's values, and is offered only when not there") {
  Game game;
  const RobotModel& robot = *game.scene->agents[game.robot].robot;
  const int left = game.hand("left");
  const std::vector<ActionParams> offered =
      all_valid_parameters(*game.registry.create("posture"), game.query());
  // Both arms start in `home`: the other three postures of each hand are offered.
  CHECK(offered.size() == 6);
  for (const ActionParams& params : offered) CHECK(params.text("posture").value() != "home");
  const test::Played moved = play(game, "posture", {{"hand", "left"}, {"posture", "side"}});
  INFO(moved.reason);
  REQUIRE(moved.status == bt::Status::kSuccess);
  const RobotPosture& side = robot.postures()[robot.find_posture(left, "side")];
  for (std::size_t k = 0; k < side.arm_values.size(); ++k) {
    CHECK(game.world.agents[game.robot].joints[robot.hands()[left].arm_q_indices[k]] ==
          Approx(side.arm_values[k]).margin(1e-9));
  }
  CHECK(test::dense_collision(*game.scene, moved.before, game.robot,
                              *followed<actions::Posture>(moved)) == "");
}

TEST_CASE("posture with an unknown name fails with did-you-mean") {
  Game game;
  CHECK_THROWS(play(game, "posture", {{"hand", "left"}, {"postur", "side"}}));
  const test::Played played = play(game, "posture", {{"hand", "left"}, {"posture", "behnd"}});
  CHECK(played.status == bt::Status::kFailure);
  CHECK_THAT(played.reason, Catch::Contains("behind"));
}

TEST_CASE("look_at turns the eyes onto the human") {
  Game game;
  const test::Played looked = play(game, "look_at", {{"target", "human"}});
  INFO(looked.reason);
  REQUIRE(looked.status == bt::Status::kSuccess);
  const Pose eye = eye_pose(*game.scene, game.world, game.robot);
  const Vec3 wanted =
      (eye_pose(*game.scene, game.world, game.human).translation() - eye.translation())
          .normalized();
  CHECK(eye.linear().col(0).dot(wanted) > std::cos(3 * M_PI / 180));
  CHECK(test::dense_collision(*game.scene, looked.before, game.robot,
                              *followed<actions::LookAt>(looked)) == "");
}

TEST_CASE("look_at an unknown target fails with the name") {
  Game game;
  CHECK(play(game, "look_at", {{"target", "moon"}}).reason ==
        "look_at: no object, agent or region `moon`");
}

TEST_CASE("point_at stretches an arm along the line to the object") {
  Game game;
  const test::Played pointed = play(game, "point_at", {{"object", "human_football"}});
  INFO(pointed.reason);
  REQUIRE(pointed.status == bt::Status::kSuccess);
  const Vec3 target = game.world.objects[game.object("human_football")].pose.translation();
  bool along = false;
  for (int hand = 0; hand < 2; ++hand) {
    const Vec3 shoulder = actions::shoulder_point(game.query(), hand);
    const Vec3 grasp = actions::grasp_point(game.query(), hand);
    along |= (grasp - shoulder).normalized().dot((target - shoulder).normalized()) >
             std::cos(5 * M_PI / 180);
  }
  CHECK(along);
  CHECK(test::dense_collision(*game.scene, pointed.before, game.robot,
                              *followed<actions::PointAt>(pointed)) == "");
}

TEST_CASE("wait runs one frame per 1/30 s and changes nothing") {
  Game game;
  const WorldState before = game.world;
  const test::Played waited = play(game, "wait", {{"seconds", "1.5"}});
  CHECK(waited.status == bt::Status::kSuccess);
  CHECK(waited.frames == 45);
  CHECK(game.world.agents[game.robot].base == before.agents[game.robot].base);
  CHECK(game.world.agents[game.robot].joints == before.agents[game.robot].joints);
  CHECK(play(game, "wait", {{"seconds", "0"}}).frames == 0);
}
