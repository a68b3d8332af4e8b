// Minds: belief maintenance, expectations, re-imagined percepts, copies and depth.
#include <catch2/catch.hpp>

#include "tests/engine/mind/mind_fixture.hpp"

using namespace selfsim;
using selfsim::testing::kPi;
using selfsim::testing::MindWorld;

namespace {
constexpr int kAnn = 0;
constexpr int kBob = 1;
constexpr int kCat = 2;
}  // namespace

TEST_CASE("a belief survives its object going out of sight") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 0, 3, kPi / 2);
  w.put_ball(2, 0, 1.0);
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  CHECK_FALSE(ann.believed().objects[0].present);
  w.step(ann);
  REQUIRE(ann.object_meta(0).how == Knowledge::kSeen);
  const std::int64_t seen_on = ann.object_meta(0).last_seen_frame;

  w.stand(kAnn, 0, 0, kPi);  // ann turns her back on the ball
  w.put_ball(8, 0, 1.0);     // and it is taken behind the wall
  for (int i = 0; i < 5; ++i) w.step(ann);
  CHECK(ann.believed().objects[0].present);
  CHECK(w.believed_ball(ann).isApprox(Vec3(2, 0, 1.0)));
  CHECK(ann.object_meta(0).how == Knowledge::kMaintained);
  CHECK(ann.object_meta(0).last_seen_frame == seen_on);
}

TEST_CASE("a belief is dropped when the place it names is seen empty") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 0, 3, kPi / 2);
  w.put_ball(2, 0, 1.0);
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  w.step(ann);
  w.stand(kAnn, 0, 0, kPi);
  w.put_ball(8, 0, 1.0);
  w.step(ann);
  REQUIRE(ann.believed().objects[0].present);
  w.stand(kAnn, 0, 0, 0);  // she looks back: the place is in view, and empty
  w.step(ann);
  CHECK_FALSE(ann.believed().objects[0].present);
  CHECK(ann.object_meta(0).how == Knowledge::kUnknown);
}

TEST_CASE("a belief moves with the object when the move is seen") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 0, 3, kPi / 2);
  w.put_ball(2, 0, 1.0);
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  w.step(ann);
  w.put_ball(3, 1, 1.0);
  w.step(ann);
  CHECK(w.believed_ball(ann).isApprox(Vec3(3, 1, 1.0)));
  CHECK(ann.object_meta(0).how == Knowledge::kSeen);
}

TEST_CASE("an agent not seen is believed where it was last seen, until its place is seen empty") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 3, 0, kPi);
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  w.step(ann);
  REQUIRE(ann.agent_meta(kBob).how == Knowledge::kSeen);
  w.stand(kAnn, 0, 0, kPi);
  w.stand(kBob, 8, 0, kPi);  // bob walks behind the wall while ann looks away
  w.step(ann);
  CHECK(ann.believed().agents[kBob].present);
  CHECK(ann.believed().agents[kBob].base.x == Approx(3));
  CHECK(ann.agent_meta(kBob).how == Knowledge::kMaintained);
  w.stand(kAnn, 0, 0, 0);
  w.step(ann);
  CHECK_FALSE(ann.believed().agents[kBob].present);
}

TEST_CASE("a carried object hidden by its carrier's body is believed in the carrier's hand") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 3, 0, kPi);  // bob faces ann, the ball in his hand in front of him
  w.give_ball(kBob);
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  w.step(ann);
  REQUIRE(ann.percepts().sees_object(0));
  REQUIRE(ann.believed().objects[0].holder == kBob);

  w.stand(kBob, 3, 0, 0);  // he turns away: his torso hides his hand from ann
  w.step(ann);
  REQUIRE_FALSE(ann.percepts().sees_object(0));
  REQUIRE(ann.percepts().sees_agent(kBob));
  for (int i = 0; i < 10; ++i) {
    w.stand(kBob, 3, 0.1 * (i + 1), 0);  // and walks sideways, still facing away
    w.step(ann);
  }
  CHECK(ann.object_meta(0).how == Knowledge::kExpected);
  CHECK(ann.believed().objects[0].holder == kBob);
  const Vec3 hand = hand_pose(w.scene, w.world, kBob, 0).translation();
  CHECK(w.believed_ball(ann).isApprox(hand, 1e-9));
  CHECK(ann.believed().agents[kBob].held[0] == 0);
}

TEST_CASE("an agent knows what its own hand holds though it cannot see it") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 3, 0, kPi);
  w.give_ball(kAnn);
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  w.stand(kAnn, 0, 0, kPi / 2);
  w.step(ann);
  CHECK(ann.believed().objects[0].present);
  CHECK(ann.believed().objects[0].holder == kAnn);
}

TEST_CASE("a model's percepts are imagined from its parent's beliefs, not from the truth") {
  MindWorld w;
  // bob stands beyond the wall and sees the ball there; the wall hides both from ann.
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 8, 0, 0);
  w.put_ball(9.5, 0, 1.0);
  Mind root(w.scene, Mind::kAllSeeing, w.world, 2, InitialBeliefs::kOnlySelf);
  w.step(root);
  const Mind& truth_bob = *root.model_of(kBob);
  CHECK(truth_bob.believed().objects[0].present);  // bob's own eyes see the ball
  const Mind& ann = *root.model_of(kAnn);
  CHECK_FALSE(ann.believed().objects[0].present);  // the wall hides it from ann
  // ann believes bob is where she last saw him (nowhere: never seen), so her model of bob
  // imagines nothing, and knows nothing of the ball.
  CHECK_FALSE(ann.model_of(kBob)->believed().objects[0].present);
}

TEST_CASE("a model sees what its agent would see in the parent's believed world") {
  MindWorld w({"ann", "bob"});
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 3, 1, -kPi / 2);  // bob, in ann's view, looks toward -y where the ball is
  w.put_ball(3, -1, 1.0);
  Mind ann(w.scene, kAnn, w.world, 1, InitialBeliefs::kOnlySelf);
  w.step(ann);
  const Mind& bob = *ann.model_of(kBob);
  CHECK(bob.percepts().sees_object(0));
  CHECK(bob.believed().objects[0].present);
  // bob turns to look at the wall: ann's model of him no longer sees the ball, but keeps it.
  w.stand(kBob, 3, 1, 0);
  w.step(ann);
  CHECK_FALSE(ann.model_of(kBob)->percepts().sees_object(0));
  CHECK(ann.model_of(kBob)->object_meta(0).how == Knowledge::kMaintained);
}

TEST_CASE("the cut-off mind's models follow its believed world, written directly") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 3, 0, kPi);
  w.put_ball(8, 0, 1.0);  // behind the wall: nobody sees it
  Mind ann(w.scene, kAnn, w.world, 1, InitialBeliefs::kEverything);
  ann.update_models(w.scene);
  // ann imagines putting the ball right in front of bob: his model sees it there.
  WorldState& believed = ann.believed_for_writing();
  believed.objects[0].pose.translation() = Vec3(1.5, 0, 1.0);
  ann.update_models(w.scene);
  const Mind& bob = *ann.model_of(kBob);
  CHECK(bob.percepts().sees_object(0));
  CHECK(bob.believed().objects[0].pose.translation().isApprox(Vec3(1.5, 0, 1.0)));
  CHECK(w.world.objects[0].pose.translation().isApprox(Vec3(8, 0, 1.0)));  // truth untouched
}

TEST_CASE("copying a mind copies the whole tree, independently") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, 3, 1, -kPi / 2);
  w.put_ball(3, -1, 1.0);
  Mind original(w.scene, Mind::kAllSeeing, w.world, 2, InitialBeliefs::kOnlySelf);
  w.step(original);
  Mind copy = original;
  w.put_ball(2, -1.5, 1.0);
  w.step(copy);
  CHECK(copy.model_of(kAnn)->believed().objects[0].pose.translation().isApprox(Vec3(2, -1.5, 1.0)));
  CHECK(
      original.model_of(kAnn)->believed().objects[0].pose.translation().isApprox(Vec3(3, -1, 1.0)));
  CHECK(original.model_of(kAnn)->model_of(kBob)->believed().objects[0].pose.translation().isApprox(
      Vec3(3, -1, 1.0)));
  CHECK(original.believed().frame + 1 == copy.believed().frame);
}

TEST_CASE("the tree of models has one model per other agent on every level down to the depth") {
  MindWorld w({"ann", "bob", "cat"}, 3);
  Mind root(w.scene, Mind::kAllSeeing, w.world, 3);
  REQUIRE(root.models().size() == 3);
  const Mind& ann = *root.model_of(kAnn);
  REQUIRE(ann.models().size() == 2);
  CHECK(ann.model_of(kAnn) == nullptr);
  const Mind& ann_bob = *ann.model_of(kBob);
  CHECK(ann_bob.owner() == kBob);
  const Mind& ann_bob_cat = *ann_bob.model_of(kCat);
  CHECK(ann_bob_cat.owner() == kCat);
  CHECK(ann_bob.levels() == 1);
  CHECK(ann_bob_cat.levels() == 0);
  CHECK(ann_bob_cat.models().empty());
}

TEST_CASE("at depth 3 the deepest model learns what every level sees") {
  MindWorld w({"ann", "bob", "cat"}, 3);
  // A triangle of people facing its centre, the ball in the middle.
  w.stand(kAnn, 0, 0, kPi / 6);
  w.stand(kBob, 3, 0, 5 * kPi / 6);
  w.stand(kCat, 1.5, 2.6, -kPi / 2);
  w.put_ball(1.5, 0.87, 1.0);
  Mind root(w.scene, Mind::kAllSeeing, w.world, 3, InitialBeliefs::kOnlySelf);
  w.step(root);
  const Mind* deepest = root.model_of(kAnn)->model_of(kBob)->model_of(kCat);
  REQUIRE(deepest != nullptr);
  CHECK(deepest->believed().objects[0].present);
  CHECK(deepest->believed().objects[0].pose.translation().isApprox(Vec3(1.5, 0.87, 1.0)));
  // Everyone turns away and the ball goes behind the wall unseen: every level keeps the old
  // belief (ann, not seeing the others turn, imagines them still seeing it in its old place).
  w.stand(kAnn, 0, 0, kPi);
  w.stand(kBob, 3, 0, 0);
  w.stand(kCat, 1.5, 2.6, kPi / 2);
  w.put_ball(8, 0, 1.0);
  w.step(root);
  const Mind* again = root.model_of(kAnn)->model_of(kBob)->model_of(kCat);
  CHECK(again->believed().objects[0].present);
  CHECK(again->believed().objects[0].pose.translation().isApprox(Vec3(1.5, 0.87, 1.0)));
  CHECK(root.model_of(kAnn)->object_meta(0).how == Knowledge::kMaintained);
}

TEST_CASE("an agent knows where its own body is from its body, though it sees nothing") {
  MindWorld w;
  w.stand(kAnn, 4.7, 0, 0);  // her nose at the wall
  w.stand(kBob, -3, 0, 0);   // behind her
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  w.stand(kAnn, 4.7, 2, 0);  // she steps along the wall
  w.step(ann);
  CHECK(ann.percepts().agents.empty());
  CHECK(ann.percepts().objects.empty());
  CHECK(ann.believed().agents[kAnn].base.y == Approx(2));
  CHECK(ann.agent_meta(kAnn).how == Knowledge::kSeen);
  CHECK(ann.percepts().self.embodied);
}

TEST_CASE("what an agent puts down unseen is believed where its body felt it come to rest") {
  MindWorld w;
  w.stand(kAnn, 0, 0, kPi);  // she looks away from the spot
  w.stand(kBob, -3, 3, 0);
  w.give_ball(kAnn);
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  w.step(ann);
  REQUIRE(ann.believed().objects[0].holder == kAnn);
  w.world.agents[kAnn].held[0] = -1;
  w.put_ball(2, -1, 1.0);  // behind her back
  w.step(ann);
  REQUIRE_FALSE(ann.percepts().sees_object(0));
  REQUIRE(ann.percepts().self.released_at(0) != nullptr);
  CHECK(ann.believed().objects[0].holder == -1);
  CHECK(w.believed_ball(ann).isApprox(Vec3(2, -1, 1.0)));
  CHECK(ann.object_meta(0).how == Knowledge::kMaintained);
}

TEST_CASE("an object taken from an agent's hand unseen is not believed where the taker has it") {
  MindWorld w;
  w.stand(kAnn, 0, 0, kPi);
  w.stand(kBob, 0.5, 0, 0);  // behind her, facing away
  w.give_ball(kAnn);
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  w.step(ann);
  const Vec3 in_her_hand = w.believed_ball(ann);
  w.world.agents[kAnn].held[0] = -1;
  w.give_ball(kBob);  // nothing came to rest: no release is felt
  w.step(ann);
  REQUIRE_FALSE(ann.percepts().sees_object(0));
  CHECK(ann.percepts().self.released.empty());
  CHECK(ann.believed().objects[0].holder == -1);
  CHECK(w.believed_ball(ann).isApprox(in_her_hand));
  CHECK_FALSE(w.believed_ball(ann).isApprox(w.world.objects[0].pose.translation(), 1e-3));
}

TEST_CASE("an object moved by another agent unseen keeps its believed place") {
  MindWorld w;
  w.stand(kAnn, 0, 0, 0);
  w.stand(kBob, -3, 0, 0);
  w.put_ball(2, 0, 1.0);
  Mind ann(w.scene, kAnn, w.world, 0, InitialBeliefs::kOnlySelf);
  w.step(ann);
  REQUIRE(ann.object_meta(0).how == Knowledge::kSeen);
  w.stand(kAnn, 0, 0, kPi);
  w.put_ball(-1, -2, 1.0);  // bob moves it while she looks the other way
  w.step(ann);
  CHECK(ann.percepts().self.released.empty());  // it was not in her hands
  CHECK(w.believed_ball(ann).isApprox(Vec3(2, 0, 1.0)));
}
