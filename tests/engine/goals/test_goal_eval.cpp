// Goal clauses on trees of minds: facts, attitudes along paths, name errors, and modalities.
#include <catch2/catch.hpp>

#include "dsl/parser.hpp"
#include "engine/goals/compile.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/goals/tracker.hpp"
#include "tests/engine/mind/mind_fixture.hpp"

using namespace selfsim;
using selfsim::testing::kPi;
using selfsim::testing::MindWorld;

namespace {
constexpr int kAnn = 0;
constexpr int kBob = 1;

/// Compiles `text` against the world's scene for an all-seeing root and evaluates it.
bool ask(const MindWorld& w, const Mind& root, const std::string& text) {
  const ClausePtr clause = parse_clause(text, SourcePlace{"q", 1, 1, ""});
  return holds(*compile_clause(*clause, w.scene, root.owner()), w.scene, root);
}

std::string compile_error(const MindWorld& w, const std::string& text, int root_agent) {
  try {
    compile_clause(*parse_clause(text, SourcePlace{"q", 1, 1, ""}), w.scene, root_agent);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

/// ann saw the ball in `spot`; then, while she looked away, it was moved out of `spot` (still
/// in `front`); bob, who looks at both ann and the ball, saw all of it.
struct FalseBelief {
  MindWorld w;
  Mind root;
  FalseBelief() {
    w.stand(kAnn, 0, 0, 0);
    w.stand(kBob, 3, 1, -2.2);
    w.put_ball(3, -1, 1.0);
    root = Mind(w.scene, Mind::kAllSeeing, w.world, 2, InitialBeliefs::kOnlySelf);
    w.step(root);
    w.stand(kAnn, 0, 0, kPi);
    w.put_ball(2, -2, 1.0);
    w.step(root);
  }
};

}  // namespace

TEST_CASE("facts are evaluated on the mind's believed world, regions nested") {
  FalseBelief f;
  CHECK(ask(f.w, f.root, "ball in front"));
  CHECK_FALSE(ask(f.w, f.root, "ball in spot"));
  CHECK_FALSE(ask(f.w, f.root, "ball in beyond"));
  CHECK(ask(f.w, f.root, "ann in front"));
  CHECK_FALSE(ask(f.w, f.root, "bob carries ball"));
  f.w.give_ball(kBob);
  f.w.step(f.root);
  CHECK(ask(f.w, f.root, "bob carries ball"));
  CHECK(ask(f.w, f.root, "ball near bob"));
}

TEST_CASE("believes asks the model; knows also asks the enclosing mind") {
  FalseBelief f;
  CHECK(ask(f.w, f.root, "ann believes ball in spot"));
  CHECK_FALSE(ask(f.w, f.root, "ann knows ball in spot"));  // it is not true
  CHECK(ask(f.w, f.root, "ann knows ball in front"));       // the region around it is
  CHECK(ask(f.w, f.root, "not ann believes ball in beyond"));
  CHECK(ask(f.w, f.root, "bob knows not ball in spot"));
  CHECK_FALSE(ask(f.w, f.root, "bob believes ball in spot"));
}

TEST_CASE("nested attitudes follow the path through the models") {
  FalseBelief f;
  // bob saw ann see the ball in `spot` and then saw her look away.
  CHECK(ask(f.w, f.root, "bob believes ann believes ball in spot"));
  CHECK(ask(f.w, f.root, "bob knows ann believes ball in spot"));
  CHECK_FALSE(ask(f.w, f.root, "bob believes ann believes not ball in spot"));
  // ann saw bob looking at the ball, and did not see it moved: so, she thinks, neither did he.
  CHECK(ask(f.w, f.root, "ann believes bob believes ball in spot"));
}

TEST_CASE("sees and not-sees ask the model's current percepts") {
  FalseBelief f;
  CHECK(ask(f.w, f.root, "bob sees ann"));
  CHECK(ask(f.w, f.root, "ann not-sees ball"));
  CHECK(ask(f.w, f.root, "ann not-sees bob"));  // she looks the other way
  f.w.give_ball(kBob);
  f.w.stand(kAnn, 0, 0, 0);
  f.w.step(f.root);
  CHECK(ask(f.w, f.root, "ann sees bob carries ball"));
  // Carried, the ball is with its holder and in no region, wherever bob stands.
  CHECK_FALSE(ask(f.w, f.root, "ann sees ball in front"));
  CHECK_FALSE(ask(f.w, f.root, "ann sees ball in beyond"));
}

TEST_CASE("every and some range over the agents of a kind") {
  FalseBelief f;
  CHECK(ask(f.w, f.root, "some human believes ball in spot"));
  CHECK_FALSE(ask(f.w, f.root, "every human believes ball in spot"));
  CHECK(ask(f.w, f.root, "every human believes ann in front"));
  CHECK(ask(f.w, f.root, "every agent believes ann in front or ball in beyond"));
  CHECK_FALSE(ask(f.w, f.root, "some robot believes ann in front"));  // there is none
}

TEST_CASE("an agent named inside its own mind stays in that mind") {
  FalseBelief f;
  CHECK(ask(f.w, f.root, "ann believes ann believes ball in spot"));
  CHECK(compile_error(f.w, "ann believes ann believes ann believes ball in front", -1).empty());
}

TEST_CASE("unknown and misplaced names are errors with their place and a suggestion") {
  MindWorld w;
  CHECK(compile_error(w, "ann believes bal in front", -1) ==
        "q:1:14: error: unknown name `bal`; did you mean `ball`?");
  CHECK(compile_error(w, "anne believes ball in front", -1)
            .find("q:1:1: error: unknown agent `anne`; did you mean `ann`?") == 0);
  CHECK(compile_error(w, "ann believes ball in bob", -1)
            .find("q:1:22: error: `bob` is an agent, but `in` needs a region or a container after "
                  "it") == 0);
  CHECK(compile_error(w, "front carries ball", -1)
            .find("q:1:1: error: `front` is a region, but only agents carry things") == 0);
  CHECK(compile_error(w, "ann sees front", -1).find("only objects and agents can be seen") !=
        std::string::npos);
  CHECK(compile_error(w, "ann sees bob believes ball in front", -1)
            .find("`sees` takes an object or a fact") != std::string::npos);
}

TEST_CASE("me needs a root robot, and paths deeper than the minds are errors") {
  MindWorld w;
  CHECK(
      compile_error(w, "me believes ball in front", -1).find("q:1:1: error: `me` names the root") ==
      0);
  CHECK(compile_error(w, "bob believes me believes ball in front", kAnn).empty());
  CHECK(compile_error(w, "ann believes bob believes ball in front", -1).empty());
  CHECK(compile_error(w, "ann believes bob believes ann believes ball in front", -1)
            .find("q:1:27: error: this goes 3 minds deep, but the scene's minds go 2 deep") == 0);
}

TEST_CASE("follow_path reaches models and stops at the depth") {
  MindWorld w;
  Mind root(w.scene, Mind::kAllSeeing, w.world, 2);
  CHECK(follow_path(root, {kAnn, kBob})->owner() == kBob);
  CHECK(follow_path(root, {kAnn, kAnn})->owner() == kAnn);
  CHECK(follow_path(root, {kAnn, kBob, kAnn}) == nullptr);
}

namespace {

Goal make_goal(Modality modality, const std::string& text) {
  Goal goal;
  goal.modality = modality;
  goal.clause = parse_clause(text, SourcePlace{"g", 1, 1, ""});
  return goal;
}

}  // namespace

TEST_CASE("the goal tracker decides each modality on the right frame") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 3, 1, kPi);
  w.put_ball(8, 0, 1.0);
  Mind root(w.scene, Mind::kAllSeeing, w.world, 2, InitialBeliefs::kOnlySelf);
  GoalTracker tracker(
      w.scene,
      {make_goal(Modality::kEventually, "ann sees ball"),
       make_goal(Modality::kNever, "bob sees ball"), make_goal(Modality::kAlways, "ann in front"),
       make_goal(Modality::kFinally, "ball in front")},
      Mind::kAllSeeing);
  w.step(root);
  tracker.observe(w.scene, root, w.world.frame);
  for (const GoalProgress& goal : tracker.goals()) CHECK(goal.status == GoalStatus::kPending);
  CHECK_FALSE(tracker.met_if_ended_now());

  w.put_ball(4, 0, 1.0);  // in front of ann, behind bob's back
  w.step(root);
  tracker.observe(w.scene, root, w.world.frame);
  CHECK(tracker.goals()[0].status == GoalStatus::kSatisfied);
  CHECK(tracker.goals()[0].frame == w.world.frame);
  CHECK(tracker.goals()[1].status == GoalStatus::kPending);
  CHECK(tracker.goals()[3].holds_now);
  CHECK(tracker.met_if_ended_now());
  CHECK_FALSE(tracker.any_failed());

  const std::int64_t seen_frame = w.world.frame + 1;
  w.stand(kBob, 3, 1, -kPi / 4);  // bob turns toward the ball
  w.step(root);
  tracker.observe(w.scene, root, w.world.frame);
  CHECK(tracker.goals()[1].status == GoalStatus::kFailed);
  CHECK(tracker.goals()[1].frame == seen_frame);
  CHECK(tracker.any_failed());

  GoalTracker copy = tracker;  // a value: the simulator snapshots it
  copy.finish(w.world.frame);
  CHECK(copy.goals()[2].status == GoalStatus::kSatisfied);
  CHECK(copy.goals()[3].status == GoalStatus::kSatisfied);
  CHECK(tracker.goals()[3].status == GoalStatus::kPending);
}

TEST_CASE("at the end an eventually never met fails and a finally not holding fails") {
  MindWorld w;
  w.stand(kAnn, 0, 0, kPi);
  w.stand(kBob, 3, 1, kPi);
  w.put_ball(8, 0, 1.0);
  Mind root(w.scene, Mind::kAllSeeing, w.world, 2, InitialBeliefs::kOnlySelf);
  GoalTracker tracker(w.scene,
                      {make_goal(Modality::kEventually, "ann sees ball"),
                       make_goal(Modality::kFinally, "ball in front"),
                       make_goal(Modality::kNever, "bob sees ball")},
                      Mind::kAllSeeing);
  w.step(root);
  tracker.observe(w.scene, root, w.world.frame);
  tracker.finish(w.world.frame);
  CHECK(tracker.goals()[0].status == GoalStatus::kFailed);
  CHECK(tracker.goals()[1].status == GoalStatus::kFailed);
  CHECK(tracker.goals()[2].status == GoalStatus::kSatisfied);
  CHECK(tracker.goals()[2].frame == w.world.frame);
}
