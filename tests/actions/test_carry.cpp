// The whole carry in the competitive game, action by action: grab, posture, navigate, place;
// each motion re-checked densely and independently; the final state.
#include <catch2/catch.hpp>

#include "../planners/fixtures.hpp"
#include "actions/grab.hpp"
#include "actions/motion_action.hpp"
#include "actions/navigate.hpp"
#include "actions/place.hpp"
#include "actions/posture.hpp"
#include "game.hpp"

using namespace selfsim;
using test::followed;
using test::Game;
using test::play;

TEST_CASE("the robot carries the cylinder behind its back from its repository into its goal") {
  Game game;
  const int cylinder = game.object("cylinder");
  const int right = game.hand("right");

  test::Played grab = play(game, "grab", {{"object", "cylinder"}, {"hand", "right"}});
  INFO(grab.reason);
  REQUIRE(grab.status == bt::Status::kSuccess);
  CHECK(grab.frames > 0);
  CHECK(game.world.objects[cylinder].holder == game.robot);
  CHECK(game.world.objects[cylinder].hand == right);
  CHECK(game.world.agents[game.robot].held[right] == cylinder);
  // The hand may touch the object it takes (and only that): check the motion without it.
  WorldState without = grab.before;
  without.objects[cylinder].present = false;
  CHECK(test::dense_collision(*game.scene, without, game.robot, *followed<actions::Grab>(grab)) ==
        "");

  test::Played behind = play(game, "posture", {{"hand", "right"}, {"posture", "behind"}});
  INFO(behind.reason);
  REQUIRE(behind.status == bt::Status::kSuccess);
  CHECK(test::dense_collision(*game.scene, behind.before, game.robot,
                              *followed<actions::Posture>(behind)) == "");
  const Vec3 held = test::in_robot_frame(game, game.world.objects[cylinder].pose.translation());
  INFO("cylinder in the robot's frame: " << held.transpose());
  CHECK(held.x() < -0.125);  // behind the torso's back face

  test::Played go = play(game, "navigate", {{"region", "robot_goal"}});
  INFO(go.reason);
  REQUIRE(go.status == bt::Status::kSuccess);
  CHECK(test::dense_collision(*game.scene, go.before, game.robot,
                              *followed<actions::Navigate>(go)) == "");

  CHECK(std::abs(game.world.agents[game.robot].base.y - 0.9) <
        0.2);  // beside the table, not round it
  test::Played front = play(game, "posture", {{"hand", "right"}, {"posture", "front"}});
  INFO(front.reason);
  REQUIRE(front.status == bt::Status::kSuccess);

  test::Played put = play(game, "place", {{"object", "cylinder"}, {"region", "robot_goal"}});
  INFO(put.reason);
  REQUIRE(put.status == bt::Status::kSuccess);
  CHECK(test::dense_collision(*game.scene, put.before, game.robot,
                              *followed<actions::Place>(put)) == "");
  CHECK(game.world.objects[cylinder].holder == -1);
  CHECK(game.world.agents[game.robot].held[right] == -1);
  CHECK(game.scene->region_at(game.world.objects[cylinder].pose.translation()) ==
        game.region("robot_goal"));
  CHECK(test::dense_collision(*game.scene, front.before, game.robot,
                              *followed<actions::Posture>(front)) == "");
  WARN("frames: grab " << grab.frames << " behind " << behind.frames << " navigate " << go.frames
                       << " front " << front.frames << " place " << put.frames);
}

TEST_CASE("after a place, the hand that let go moves off the object it still touches") {
  Game game;
  const int cylinder = game.object("cylinder");
  REQUIRE(play(game, "grab", {{"object", "cylinder"}, {"hand", "right"}}).status ==
          bt::Status::kSuccess);
  CHECK(actions::released_in_touch(game.query(), game.planner->settings().padding)
            .objects.empty());  // held: not at rest
  REQUIRE(play(game, "navigate", {{"region", "robot_goal"}}).status == bt::Status::kSuccess);
  test::Played put = play(game, "place", {{"object", "cylinder"}, {"region", "robot_goal"}});
  REQUIRE(put.status == bt::Status::kSuccess);
  // The hand rests on the cylinder it put down: that alone is left out of the next motion.
  const actions::ReleasedTouch touched =
      actions::released_in_touch(game.query(), game.planner->settings().padding);
  CHECK(touched.hand == game.hand("right"));
  REQUIRE(touched.objects.size() == 1);
  CHECK(touched.objects.front() == (ShapeOwner{ShapeOwner::Kind::kObject, cylinder, 0}));
  test::Played home = play(game, "posture", {{"hand", "right"}, {"posture", "home"}});
  INFO(home.reason);  // on the old code: start_invalid, right_hand_link touches the cylinder
  REQUIRE(home.status == bt::Status::kSuccess);
  const Trajectory& moved = *followed<actions::Posture>(home);
  WorldState without = home.before;
  without.objects[cylinder].present = false;
  CHECK(test::dense_collision(*game.scene, without, game.robot, moved) == "");
  // The arm touches the cylinder only at first: once off it, it never comes back to it.
  bool left = false;
  WorldState state = home.before;
  for (int k = 0; k <= 400; ++k) {
    const TrajectoryPoint p = moved.sample(moved.duration() * k / 400);
    state.agents[game.robot].base = p.base;
    state.agents[game.robot].joints = p.joints;
    bool touching = false;
    const PlacedShape put_down = object_shape(*game.scene, state, cylinder);
    for (const PlacedShape& shape : world_shapes(*game.scene, state)) {
      if (shape.owner.kind == ShapeOwner::Kind::kAgent && shape.owner.index == game.robot &&
          shapes_overlap(shape, put_down))
        touching = true;
    }
    INFO("sample " << k);
    CHECK_FALSE((left && touching));
    left = left || !touching;
  }
  CHECK(left);
  CHECK(actions::released_in_touch(game.query(), game.planner->settings().padding)
            .objects.empty());  // clear of it at home
  CHECK(game.scene->region_at(game.world.objects[cylinder].pose.translation()) ==
        game.region("robot_goal"));  // left where it was put
  // And the robot walks away from there.
  CHECK(play(game, "navigate", {{"region", "robot_repository"}}).status == bt::Status::kSuccess);
}

TEST_CASE("a base motion's start counts what the hand touches with the base's padding") {
  // The cylinder at rest just below the right hand (the game's start, arms at home): near
  // enough to touch with the base motions' padding, not with the arms'. A turn lifts the hand
  // first.
  Game game;
  const int cylinder = game.object("cylinder");
  const MotionSettings& settings = game.planner->settings();
  const Vec3 grasp = actions::grasp_point(game.query(), game.hand("right"));
  const double arm = settings.padding, base = settings.base_padding;
  bool found = false;
  for (double below = 0.02; below < 0.2 && !found; below += 0.002) {
    game.world.objects[cylinder].pose.translation() = grasp - Vec3(0, 0, below);
    found = actions::released_in_touch(game.query(), arm).objects.empty() &&
            !actions::released_in_touch(game.query(), base).objects.empty();
  }
  REQUIRE(found);
  test::Played turn = play(game, "turn", {{"heading", "-60"}});
  INFO(turn.reason);  // with the arms' padding: start_invalid, the hand touching the cylinder
  CHECK(turn.status == bt::Status::kSuccess);
  CHECK(actions::released_in_touch(game.query(), base).objects.empty());
}
