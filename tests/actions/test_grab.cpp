// grab: when it applies, what it enumerates, its expectation, and its refusals with reasons.
#include <catch2/catch.hpp>

#include "actions/grab.hpp"
#include "actions/reach.hpp"
#include "game.hpp"
#include "planners/collision.hpp"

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

TEST_CASE("every arm the reach solver accepts is a goal the arm planner accepts") {
  // The solver and the planner check one collision world: the same padding against the world
  // and against the robot's own links. (The solver once grew the robot's shapes against the
  // world only, so from (-1.2, 0.85) it took an arm whose forearm came within the padding of the
  // torso, and grab failed with `goal_invalid` rather than trying its next seed.)
  Game game;
  const MotionSettings settings = game.planner->settings();
  int accepted = 0;
  for (int ix = -2; ix <= 2; ++ix) {
    for (int iy = -4; iy <= 2; ++iy) {
      const Pose2 base{-1.2 + 0.05 * ix, 0.9 + 0.025 * iy, -M_PI / 2};
      game.world.agents[game.robot].base = base;
      for (const char* id : {"cylinder", "football"}) {
        for (int hand = 0; hand < 2; ++hand) {
          const int object = game.object(id);
          actions::ReachOptions options;
          options.padding = settings.padding;
          options.ignored = {ShapeOwner{ShapeOwner::Kind::kObject, object, 0}};
          const Vec3 target = game.world.objects[object].pose.translation() +
                              Vec3(0, 0, actions::grasp_lift(game.scene->objects[object].shape));
          const Expected<std::vector<double>> arm =
              actions::solve_reach(game.query(), hand, target, options);
          if (!arm.ok()) continue;
          ++accepted;
          Eigen::VectorXd q = game.world.agents[game.robot].joints;
          const RobotHand& h = game.scene->agents[game.robot].robot->hands()[hand];
          for (std::size_t k = 0; k < h.arm_q_indices.size(); ++k)
            q[h.arm_q_indices[k]] = arm.value()[k];
          CollisionOptions planner_check;
          planner_check.padding = settings.padding;
          planner_check.self_padding = settings.padding;
          planner_check.ignored = options.ignored;
          const std::optional<Contact> contact =
              CollisionWorld(game.scene, game.world, game.robot, planner_check)
                  .first_contact(base, q);
          INFO("base (" << base.x << ", " << base.y << "), " << id << ", hand " << hand);
          CHECK_FALSE(contact.has_value());
        }
      }
    }
  }
  CHECK(accepted > 20);
  // From there the grab that failed now succeeds.
  game.world.agents[game.robot].base = Pose2{-1.2, 0.85, -M_PI / 2};
  CHECK(play(game, "grab", {{"object", "cylinder"}, {"hand", "right"}}).status ==
        bt::Status::kSuccess);
}
