// grab: when it applies, what it enumerates, its expectation, and its refusals with reasons.
#include <catch2/catch.hpp>

#include "actions/grab.hpp"
#include "game.hpp"

using namespace selfsim;
using test::Game;
using test::play;

namespace {

bool contains(const std::vector<ActionParams>& list, const ActionParams& params) {
  for (const ActionParams& p : list) {
    if (p == params) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("grab enumerates each graspable object in reach for each free hand") {
  Game game;
  const std::unique_ptr<Action> grab = game.registry.create("grab");
  const ActionQuery query = game.query();
  REQUIRE(grab->applicable(query).applicable);
  const std::vector<ActionParams> valid = all_valid_parameters(*grab, query);
  // Every listed pair is truly within the hand's reach, and the human's objects across the table
  // (more than a metre from either hand) are never listed.
  for (const ActionParams& params : valid) {
    const int object = game.object(params.text("object").value());
    const int hand = game.hand(params.text("hand").value());
    const double distance = (game.world.objects[object].pose.translation() -
                             hand_pose(*game.scene, game.world, game.robot, hand).translation())
                                .norm();
    CHECK(distance <= game.scene->agents[game.robot].robot->hands()[hand].reach);
    CHECK(params.text("object").value().rfind("human_", 0) == std::string::npos);
  }
  CHECK(contains(valid, ActionParams{{"object", "cylinder"}, {"hand", "right"}}));
  CHECK(contains(valid, ActionParams{{"object", "football"}, {"hand", "right"}}));
  CHECK(contains(valid, ActionParams{{"object", "football"}, {"hand", "left"}}));
}

TEST_CASE("after a grab only the other hand is offered, and the held object no more") {
  Game game;
  REQUIRE(play(game, "grab", {{"object", "cylinder"}, {"hand", "right"}}).status ==
          bt::Status::kSuccess);
  const std::vector<ActionParams> valid =
      all_valid_parameters(*game.registry.create("grab"), game.query());
  REQUIRE_FALSE(valid.empty());
  for (const ActionParams& params : valid) {
    CHECK(params.text("hand").value() == "left");
    CHECK(params.text("object").value() != "cylinder");
  }
}

TEST_CASE("grab states that the object ends up in that hand") {
  Game game;
  const std::vector<Expectation> expected = game.registry.create("grab")->expectations(
      game.query(), {{"object", "cylinder"}, {"hand", "left"}});
  REQUIRE(expected.size() == 1);
  CHECK(expected[0].kind == Expectation::Kind::kHeld);
  CHECK(expected[0].object == game.object("cylinder"));
  CHECK(expected[0].agent == game.robot);
  CHECK(expected[0].hand == game.hand("left"));
}

TEST_CASE("grab is refused with both hands full") {
  Game game;
  apply_expectation(Expectation::held(game.object("cylinder"), game.robot, 0), game.world);
  apply_expectation(Expectation::held(game.object("football"), game.robot, 1), game.world);
  apply_holding(*game.scene, game.world);
  const std::unique_ptr<Action> grab = game.registry.create("grab");
  const Applicability applicability = grab->applicable(game.query());
  CHECK_FALSE(applicability.applicable);
  CHECK(applicability.reason == "every hand is full");
  CHECK(all_valid_parameters(*grab, game.query()).empty());
  const test::Played played = play(game, "grab", {{"object", "human_cylinder"}, {"hand", "left"}});
  CHECK(played.status == bt::Status::kFailure);
  CHECK(played.reason == "grab: cannot apply: every hand is full");
}

TEST_CASE("grab into a full hand names what the hand holds") {
  Game game;
  apply_expectation(Expectation::held(game.object("cylinder"), game.robot, game.hand("right")),
                    game.world);
  const test::Played played = play(game, "grab", {{"object", "football"}, {"hand", "right"}});
  CHECK(played.status == bt::Status::kFailure);
  CHECK(played.reason == "grab: the right hand is full (it holds cylinder)");
}

TEST_CASE("grab is refused with nothing in reach, and says how far the object is") {
  Game game;
  game.world.agents[game.robot].base = Pose2{0, 2.5, 0};  // two metres from the table
  const std::unique_ptr<Action> grab = game.registry.create("grab");
  const Applicability applicability = grab->applicable(game.query());
  CHECK_FALSE(applicability.applicable);
  CHECK(applicability.reason == "no graspable object within reach of a free hand");
  CHECK(all_valid_parameters(*grab, game.query()).empty());
  const std::string problem = actions::grab_problem(game.query(), game.object("cylinder"), 0);
  CHECK_THAT(problem, Catch::StartsWith("cylinder is out of reach of the left hand ("));
  const Pose2 before = game.world.agents[game.robot].base;
  CHECK(play(game, "grab", {{"object", "cylinder"}, {"hand", "left"}}).status ==
        bt::Status::kFailure);
  CHECK(game.world.agents[game.robot].base == before);
}

TEST_CASE("an object held by another agent cannot be grabbed") {
  Game game;
  apply_expectation(Expectation::held(game.object("cylinder"), game.human, 0), game.world);
  CHECK(actions::grab_problem(game.query(), game.object("cylinder"), 0) ==
        "cylinder is held by human");
}
