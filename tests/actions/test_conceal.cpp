// Concealing headings of `turn` and `navigate`: offered from where the watchers stand and where
// the hand holding a secret is, so they move when the watchers move; none without a secret.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "actions/conceal.hpp"
#include "game.hpp"
#include "planners/concealment.hpp"

using namespace selfsim;
using test::Game;
using test::play;

namespace {

constexpr double kPi = 3.14159265358979323846;

double degrees_between(double a, double b) { return std::abs(wrap_angle(a - b)) * 180 / kPi; }

// The headings (radians) of the `heading` parameters `turn` offers in the game's state.
std::vector<double> turn_headings(const Game& game) {
  std::vector<double> headings;
  const std::unique_ptr<Action> turn = game.registry.create("turn");
  for (const ActionParams& params : all_valid_parameters(*turn, game.query())) {
    if (params.has("heading")) headings.push_back(params.number("heading").value() * kPi / 180);
  }
  return headings;
}

// The bearing, on the floor, from the robot's base to its right hand, were the robot turned to
// `heading` where it stands (the arm as it is).
double hand_bearing_at(Game& game, double heading) {
  const WorldState before = game.world;
  game.world.agents[game.robot].base.yaw = heading;
  const Vec3 hand =
      hand_pose(*game.scene, game.world, game.robot, game.hand("right")).translation();
  const Pose2 base = game.world.agents[game.robot].base;
  game.world = before;
  return std::atan2(hand.y() - base.y, hand.x() - base.x);
}

double bearing(const Pose2& from, const Pose2& to) {
  return std::atan2(to.y - from.y, to.x - from.x);
}

// The game with the robot holding the cylinder in its right hand, the search's secret given.
struct Holding {
  Holding() {
    REQUIRE(play(game, "grab", {{"object", "cylinder"}, {"hand", "right"}}).status ==
            bt::Status::kSuccess);
    concealment.secrets.push_back({game.object("cylinder"), {game.human}});
    game.services.provide(&concealment);
  }
  Game game;
  Concealment concealment;
};

}  // namespace

TEST_CASE("turn offers the heading that puts the body between the watcher and the held secret") {
  Holding holding;
  Game& game = holding.game;
  const Pose2 robot = game.world.agents[game.robot].base;
  const std::vector<double> headings = turn_headings(game);
  REQUIRE(headings.size() == 1);
  // Turned so, the hand is straight beyond the body from the human: the bearing from the robot
  // to the hand is the bearing from the human to the robot.
  const double away = bearing(game.world.agents[game.human].base, robot);
  CHECK(degrees_between(hand_bearing_at(game, headings[0]), away) < 1.0);
}

TEST_CASE("the concealing headings move with the watcher") {
  Holding holding;
  Game& game = holding.game;
  const std::vector<double> before = turn_headings(game);
  REQUIRE(before.size() == 1);
  // The human moved to the robot's other side (behind it, beyond the table's edge).
  Pose2& human = game.world.agents[game.human].base;
  const Pose2 robot = game.world.agents[game.robot].base;
  human = Pose2{robot.x + 1.5, robot.y + 1.5, 0};
  const std::vector<double> after = turn_headings(game);
  REQUIRE(after.size() == 1);
  CHECK(degrees_between(before[0], after[0]) > 30.0);
  CHECK(degrees_between(hand_bearing_at(game, after[0]), bearing(human, robot)) < 1.0);
  // navigate offers its standing poses turned the same way: at each, the hand beyond the body.
  const std::unique_ptr<Action> navigate = game.registry.create("navigate");
  int concealing = 0;
  for (const ActionParams& params : all_valid_parameters(*navigate, game.query())) {
    if (!params.has("pose")) continue;
    const Pose2 stand = params.pose("pose").value();
    const std::vector<double> there = actions::concealing_headings(game.query(), stand.x, stand.y);
    REQUIRE(there.size() == 1);
    if (degrees_between(stand.yaw, there[0]) > 0.01) continue;  // a region's far pose
    ++concealing;
    game.world.agents[game.robot].base = stand;
    CHECK(degrees_between(hand_bearing_at(game, stand.yaw), bearing(human, stand)) < 1.0);
    game.world.agents[game.robot].base = robot;
  }
  CHECK(concealing > 0);
}

TEST_CASE("with watchers on two sides the hand is also turned to the widest gap between them") {
  Holding holding;
  Game& game = holding.game;
  // The two-humans variant: alice across the table, bob behind the robot's side.
  static const Scene two =
      load_scene(std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/game_two_humans.json");
  const WorldState held = game.world;
  game.scene = two.model;
  game.world = two.initial;
  game.world.agents[0] = held.agents[0];  // the robot as it holds the cylinder
  game.world.objects = held.objects;
  game.planner = std::make_unique<MotionPlanner>(game.scene, 7);
  game.services.provide(game.planner.get());
  const int alice = game.scene->find_agent("alice"), bob = game.scene->find_agent("bob");
  REQUIRE(game.robot == 0);
  holding.concealment.secrets = {{game.object("cylinder"), {alice, bob}}};
  const std::vector<double> headings = turn_headings(game);
  REQUIRE(headings.size() == 3);  // beyond the body from alice, from bob, and the widest gap
  const Pose2 robot = game.world.agents[game.robot].base;
  const auto margin = [&](double heading) {  // the hand's least angle to a watcher's bearing
    const double hand = hand_bearing_at(game, heading);
    return std::min(degrees_between(hand, bearing(robot, game.world.agents[alice].base)),
                    degrees_between(hand, bearing(robot, game.world.agents[bob].base)));
  };
  CHECK(degrees_between(hand_bearing_at(game, headings[0]),
                        bearing(game.world.agents[alice].base, robot)) < 1.0);
  CHECK(degrees_between(hand_bearing_at(game, headings[1]),
                        bearing(game.world.agents[bob].base, robot)) < 1.0);
  // The third is the best any heading does, found here by trying every degree.
  double best = 0;
  for (int d = -180; d < 180; ++d) best = std::max(best, margin(d * kPi / 180));
  CHECK(margin(headings[2]) > best - 1.0);
}

TEST_CASE("no concealing heading without a held secret or without the search's service") {
  Game game;
  CHECK(turn_headings(game).empty());  // no service
  Concealment concealment;
  concealment.secrets.push_back({game.object("cylinder"), {game.human}});
  game.services.provide(&concealment);
  CHECK(turn_headings(game).empty());  // the cylinder is not held
  REQUIRE(play(game, "grab", {{"object", "football"}, {"hand", "left"}}).status ==
          bt::Status::kSuccess);
  CHECK(turn_headings(game).empty());  // what is held is no secret
}

TEST_CASE(
    "navigate offers where the body stands between a watcher and the region the secret is to go "
    "in, and it moves with the watcher") {
  Holding holding;
  Game& game = holding.game;
  REQUIRE(play(game, "posture", {{"hand", "right"}, {"posture", "home"}}).status ==
          bt::Status::kSuccess);
  const int goal = game.region("robot_goal");
  const Vec3 centre = game.scene->regions[goal].pose.translation();
  Pose2& human = game.world.agents[game.human].base;
  // The offered poses on the line from the goal's centre towards the human.
  const auto between = [&] {
    std::vector<Pose2> poses;
    const std::unique_ptr<Action> navigate = game.registry.create("navigate");
    const double towards = std::atan2(human.y - centre.y(), human.x - centre.x());
    for (const ActionParams& params : all_valid_parameters(*navigate, game.query())) {
      if (!params.has("pose")) continue;
      const Pose2 at = params.pose("pose").value();
      if (degrees_between(std::atan2(at.y - centre.y(), at.x - centre.x()), towards) < 0.01)
        poses.push_back(at);
    }
    return poses;
  };
  human = Pose2{0, 2.4, -kPi / 2};  // behind the robot's side of the table
  CHECK(between().empty());         // the goals want the secret nowhere: no such pose
  holding.concealment.secrets[0].destinations = {goal};
  const std::vector<Pose2> poses = between();
  REQUIRE(poses.size() == 1);
  // Within navigate's rings, turned so that the hand is straight beyond the body from the human.
  const double ring = std::hypot(poses[0].x - centre.x(), poses[0].y - centre.y());
  CHECK(ring >= 0.5 - 1e-6);
  CHECK(ring <= 1.0 + 1e-6);
  const Pose2 robot = game.world.agents[game.robot].base;
  game.world.agents[game.robot].base = poses[0];
  CHECK(degrees_between(hand_bearing_at(game, poses[0].yaw), bearing(human, poses[0])) < 1.0);
  game.world.agents[game.robot].base = robot;
  // The human 0.7 m along the table: the pose goes round the goal with him.
  human = Pose2{-0.7, 2.4, -kPi / 2};
  const std::vector<Pose2> moved = between();
  REQUIRE(moved.size() == 1);
  CHECK(std::hypot(moved[0].x - poses[0].x, moved[0].y - poses[0].y) > 0.1);
}

TEST_CASE("every concealing standing pose navigate offers is one the base can stand at") {
  // The arm held low at `home` beside a table: turned to hide it, the arm may not fit where the
  // base does; such a pose goes out to a ring where the robot, arm and all, fits.
  Holding holding;
  Game& game = holding.game;
  REQUIRE(play(game, "posture", {{"hand", "right"}, {"posture", "home"}}).status ==
          bt::Status::kSuccess);
  game.world.agents[game.human].base = Pose2{0, 2.4, -kPi / 2};  // behind the robot's side
  const std::unique_ptr<Action> navigate = game.registry.create("navigate");
  int turned = 0;
  for (const ActionParams& params : all_valid_parameters(*navigate, game.query())) {
    if (!params.has("pose")) continue;
    const Pose2 at = params.pose("pose").value();
    const std::vector<double> there = actions::concealing_headings(game.query(), at.x, at.y);
    REQUIRE(there.size() == 1);
    if (degrees_between(at.yaw, there[0]) > 0.01) continue;  // a region's far pose
    ++turned;
    const MotionResult walk = game.planner->plan_base(game.world, game.robot, at, MotionRequest{});
    INFO(params.text("pose").value() << ": " << walk.reason);
    CHECK(walk.status != MotionStatus::kGoalInvalid);
  }
  CHECK(turned >= 4);
}
