// The competitive game with several people: minds that share what agrees (sight of equal
// worlds) answer exactly as minds that share nothing, frame after frame, compared as JSON.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "engine/mind/mind.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/trace/json_parts.hpp"
#include "tests/support/crowded_game.hpp"

using namespace selfsim;

namespace {

// The game with `humans` humans around the table (copies of its own human, each tracking the
// robot) and minds `depth` deep; the robot holds the cylinder in its right hand.
Scene crowded_game(int humans, int depth) { return testing::crowded_game({humans, depth}); }

// The robot walks along the table and back, turning every two seconds; returns every mind of
// the tree as JSON on every tenth frame.
std::string imagine(const Scene& scene, Sharing sharing, int frames) {
  const SceneModel& model = *scene.model;
  const int robot = model.find_agent("robot");
  Mind mind(model, robot, scene.initial, model.mind_depth);
  std::string out;
  for (int frame = 1; frame <= frames; ++frame) {
    WorldState& world = mind.believed_for_writing();
    world.frame = frame;
    const double t = frame / model.frame_rate;
    world.agents[robot].base.x += 1.4 / model.frame_rate * (std::fmod(t, 4.0) < 2.0 ? 1 : -1);
    world.agents[robot].base.yaw += 0.01;
    update_gazes(model, world);
    apply_holding(model, world);
    mind.update_models(model, sharing);
    if (frame % 10 == 0) out += mind_json(model, mind).dump() + "\n";
  }
  return out;
}

// The observer mode: the truth changes and the all-seeing root's models perceive it.
std::string observe(const Scene& scene, Sharing sharing, int frames) {
  const SceneModel& model = *scene.model;
  const int robot = model.find_agent("robot");
  WorldState world = scene.initial;
  Mind root(model, Mind::kAllSeeing, world, model.mind_depth, InitialBeliefs::kOnlySelf);
  std::string out;
  for (int frame = 1; frame <= frames; ++frame) {
    world.frame = frame;
    world.agents[robot].base.x += 1.4 / model.frame_rate * (frame % 120 < 60 ? 1 : -1);
    update_gazes(model, world);
    apply_holding(model, world);
    const SightIndex index(world_shapes(model, world));
    root.update(model, world, index, sharing);
    if (frame % 10 == 0) out += mind_json(model, root).dump() + "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("sharing sight between minds that agree changes no belief, meta or percept",
          "[mind][sharing]") {
  for (const auto& [humans, depth] : {std::pair{2, 2}, std::pair{4, 2}, std::pair{3, 3}}) {
    INFO(humans << " humans, depth " << depth);
    const Scene scene = crowded_game(humans, depth);
    const std::string shared = imagine(scene, Sharing::kShared, 150);
    REQUIRE(!shared.empty());
    REQUIRE(shared == imagine(scene, Sharing::kNone, 150));
  }
}

TEST_CASE("in the observer mode, shared sight gives the same minds as unshared sight",
          "[mind][sharing]") {
  const Scene scene = crowded_game(4, 2);
  const std::string shared = observe(scene, Sharing::kShared, 150);
  REQUIRE(shared == observe(scene, Sharing::kNone, 150));
  // The walk is seen: some model's percepts differ between the first and the last frame.
  REQUIRE(shared.substr(0, shared.find('\n')) !=
          shared.substr(shared.rfind('\n', shared.size() - 2)));
}

TEST_CASE(
    "minds over frames where people walk and stop and an object is put down are the same "
    "with perception shared or not",
    "[mind][sharing]") {
  // What is kept from one frame to the next (shapes that stayed where they were) and taken from
  // a world beside another must change no answer while things move, stop and move again: the
  // robot walks, stands, turns; one human walks off and back while the others stand; the
  // cylinder is put down on the table and left there.
  const Scene scene = crowded_game(4, 2);
  const SceneModel& model = *scene.model;
  const int robot = model.find_agent("robot");
  const int walker = model.find_agent("human3");
  const int cylinder = model.find_object("cylinder");
  const auto run = [&](Sharing sharing) {
    Mind mind(model, robot, scene.initial, model.mind_depth);
    std::string out;
    for (int frame = 1; frame <= 300; ++frame) {
      WorldState& world = mind.believed_for_writing();
      world.frame = frame;
      if (frame < 60 || (frame >= 120 && frame < 180)) {
        world.agents[robot].base.x += 1.4 / model.frame_rate * (frame < 60 ? 1 : -1);
      } else if (frame >= 240 && frame < 250) {
        world.agents[robot].base.yaw += 0.05;
      }
      if (frame >= 80 && frame < 140) {
        world.agents[walker].base.y += (frame < 110 ? 1 : -1) * 1.2 / model.frame_rate;
      }
      if (frame == 150) {  // put down where it is, on the table top
        world.objects[cylinder].holder = -1;
        world.objects[cylinder].hand = -1;
        world.agents[robot].held.assign(world.agents[robot].held.size(), -1);
        world.objects[cylinder].pose.translation().z() = 0.75 + 0.07;
      }
      update_gazes(model, world);
      apply_holding(model, world);
      mind.update_models(model, sharing);
      out += mind_json(model, mind).dump() + "\n";
    }
    return out;
  };
  const std::string shared = run(Sharing::kShared);
  REQUIRE(shared == run(Sharing::kNone));
}
