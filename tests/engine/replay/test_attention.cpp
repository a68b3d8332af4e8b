// The attention rule as theory of mind: a mind expects the people it models to turn to whoever
// it sees moving an object in their room, and never where that person could not have seen it.
// Frames are fed as snapshots, so where everyone looks is the test's choice, not the replay's.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "engine/model/bodies.hpp"
#include "engine/replay/places.hpp"
#include "engine/replay/replay.hpp"

using namespace selfsim;

namespace {

// Ann carries the ball from the box to the bin with her back to Bob, after she saw Bob see the
// ball in the box and then look away from it (before the move: not a sign he ignores movers).
struct Carry {
  Eigen::Vector2d bob{1.0, 2.6};  // where Bob stands (in the room, by default)
  bool close_door = false;        // the room's door is closed before the move
  bool look_back = false;         // as the move starts, Ann sees Bob still looking away
};

struct Outcome {
  std::string bob_thinks;  // where Ann thinks Bob thinks the ball is
  double bob_gaze = 0;     // where Ann believes Bob looks, at the end
  double bob_away = 0;     // where Bob looked when Ann last saw him before the move
};

AgentState& place(WorldState& world, int agent, const Eigen::Vector2d& at, double gaze) {
  AgentState& state = world.agents[agent];
  state.base = Pose2{at.x(), at.y(), gaze};
  state.gaze_yaw = gaze;
  return state;
}

Outcome carry(const Carry& story) {
  const Scene scene =
      load_scene(std::string(SELFSIM_SOURCE_DIR) + "/tests/data/people/attention.json");
  const SceneModel& model = *scene.model;
  const int ann = model.find_agent("ann"), bob = model.find_agent("bob");
  const int cat = model.find_agent("cat"), ball = model.find_object("ball");
  const Eigen::Vector2d box = centre_of(model.regions[model.find_region("box")]);
  WorldState world = scene.initial;
  world.agents[cat].present = false;  // not in this story
  for (AgentState& agent : world.agents) agent.held.resize(2, -1);
  Eigen::Vector2d at(0, 1.4);  // far enough to see the ball below her eyes
  place(world, ann, at, heading(at, box));
  place(world, bob, story.bob, heading(story.bob, box));
  Observer observer(scene.model, world);
  const auto frames = [&](int n) {
    for (int i = 0; i < n; ++i) observer.observe(world);
  };
  frames(3);  // Ann sees the ball in the box
  place(world, ann, at, heading(at, story.bob));
  frames(3);  // and Bob looking at it
  const double away = heading(box, story.bob);
  place(world, bob, story.bob, away);
  frames(3);  // and look away
  if (story.close_door) world.doors_closed[model.find_door("room_door")] = 1;
  // Ann picks the ball up and carries it to the bin, her back to Bob all the way.
  const Vec3 bin = drop_point(model, model.find_region("bin"), ball);
  const Eigen::Vector2d end = bin.head<2>() + Eigen::Vector2d(-0.4, -0.4);
  world.objects[ball].holder = ann;
  world.objects[ball].hand = 0;
  world.agents[ann].held[0] = ball;
  const int steps = 40;
  const Eigen::Vector2d start = at;
  for (int step = 1; step <= steps; ++step) {
    at = start + (end - start) * (double(step) / steps);
    place(world, ann, at, heading(story.bob, at));
    if (story.look_back && step <= 3) world.agents[ann].gaze_yaw = heading(at, story.bob);
    frames(1);
  }
  world.objects[ball].holder = world.objects[ball].hand = -1;
  world.agents[ann].held[0] = -1;
  world.objects[ball].pose = Pose::Identity();
  world.objects[ball].pose.translation() = bin;
  frames(1);
  for (int step = 1; step <= 10; ++step) {  // and walks back, as `moves` does
    at = end + (start - end) * (step / 20.0);
    place(world, ann, at, heading(story.bob, at));
    frames(1);
  }
  frames(5);
  Outcome outcome;
  outcome.bob_thinks = observer.ask("where does ann think bob thinks ball is");
  outcome.bob_gaze = observer.root().model_of(ann)->believed().agents[bob].gaze_yaw;
  outcome.bob_away = away;
  REQUIRE(observer.ask("where does ann think ball is") == "bin");
  REQUIRE(observer.ask("where does ann think bob is") == (story.bob.y() < -3.1  ? "outside"
                                                          : story.bob.x() > 3.1 ? "annex"
                                                                                : "room"));
  return outcome;
}

}  // namespace

TEST_CASE("a mind expects a person in the mover's room, unseen, to turn to the mover") {
  const Outcome outcome = carry({});
  // Ann never saw Bob during the move, yet her model of him turned to her. (What that model
  // then saw of this snapshot story is not asserted here: the door test below and the crowd
  // of eight in tests/planners/test_walks.cpp check that the turn teaches the move.)
  CHECK(std::abs(std::remainder(outcome.bob_gaze - outcome.bob_away, 2 * M_PI)) > 1.0);
}

TEST_CASE("the expected turn teaches nothing of a move in a room the person is not in") {
  Carry story;
  story.bob = {5.0, 0.0};  // in the annex, seeing into the room through the gap
  const Outcome outcome = carry(story);
  CHECK(outcome.bob_thinks == "box");
  CHECK(outcome.bob_gaze == outcome.bob_away);  // not turned
}

TEST_CASE(
    "a person expected to turn to the mover sees the move through an open door, not a closed one") {
  Carry story;
  story.bob = {-0.6, -5.0};  // outside, in front of the room's door (the room is inside outside)
  const Outcome open = carry(story);
  CHECK(open.bob_thinks == "bin");
  story.close_door = true;
  const Outcome closed = carry(story);
  // Turned to the mover as the rule says, but the door is in the way.
  CHECK(std::abs(std::remainder(closed.bob_gaze - closed.bob_away, 2 * M_PI)) > 1.0);
  CHECK(closed.bob_thinks == "box");
}

TEST_CASE("a person seen looking away during the move is not expected to have watched it") {
  Carry story;
  story.look_back = true;
  const Outcome outcome = carry(story);
  CHECK(outcome.bob_thinks == "box");
  CHECK(outcome.bob_gaze == outcome.bob_away);  // as last seen
}
