// The observer mode in the false-belief world: walking, carrying, times, snapshots, questions.
#include <catch2/catch.hpp>

#include "dsl/events.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/replay/replay.hpp"

using namespace selfsim;

namespace {

const std::string kWorld = std::string(SELFSIM_SOURCE_DIR) + "/examples/false_belief/";

Observer make_observer(const std::string& scene_file = "scene.json") {
  const Scene scene = load_scene(kWorld + scene_file);
  return Observer(scene.model, scene.initial);
}

std::string ask_error(const Observer& observer, const std::string& question) {
  try {
    observer.ask(question);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("in the Sally-Anne test the walls make sally's belief false") {
  Observer observer = make_observer();
  observer.run_events(
      "sally enters kitchen\nanne enters kitchen\nmarble is in basket\nsally exits kitchen\n"
      "anne moves marble to box\n");
  CHECK(observer.ask("where is marble") == "box");
  CHECK(observer.ask("where does sally think marble is") == "basket");
  CHECK(observer.ask("where does anne think sally thinks marble is") == "basket");
  CHECK(observer.ask("sally believes marble in basket") == "yes");
  CHECK(observer.ask("sally knows marble in basket") == "no");
  CHECK(observer.ask("sally believes marble in kitchen") == "yes");  // the room around it
  CHECK(observer.ask("where is sally") == "outside");
  CHECK(observer.ask("where does anne think anne thinks marble is") == "box");
}

TEST_CASE("nobody believes anything of what they never saw") {
  Observer observer = make_observer();
  CHECK(observer.ask("where is marble") == "cupboard");
  CHECK(observer.ask("where does sally think marble is") == "unknown");
  CHECK(observer.ask("where does sally think anne thinks marble is") == "unknown");
  CHECK(observer.ask("sally believes marble in cupboard") == "no");
}

TEST_CASE("an agent walks into a room at walking speed, one frame at a time") {
  Observer observer = make_observer();
  const SceneModel& scene = observer.scene();
  const int sally = scene.find_agent("sally");
  const Pose2 start = observer.world().agents[sally].base;
  observer.run_events("sally enters kitchen\n");
  const Pose2 end = observer.world().agents[sally].base;
  CHECK(observer.ask("where is sally") == "kitchen");
  // Through the door, then to her place: at least the straight distance, at 1.4 m/s.
  const double straight = std::hypot(end.x - start.x, end.y - start.y);
  CHECK(observer.time_seconds() >= straight / Observer::kWalkingSpeed - 0.05);
  CHECK(observer.time_seconds() <= 2 * straight / Observer::kWalkingSpeed);
}

TEST_CASE("events with times run alongside each other") {
  Observer sequential = make_observer();
  sequential.run_events("sally enters kitchen\nanne enters kitchen\n");
  Observer together = make_observer();
  together.replay(
      parse_event_script("at 0: sally enters kitchen\nat 0: anne enters kitchen\n", "t.events"));
  CHECK(together.time_seconds() < 0.7 * sequential.time_seconds());
  CHECK(together.ask("where is anne") == "kitchen");
  CHECK(together.ask("where does sally think anne is") == "kitchen");

  Observer late = make_observer();
  late.replay(parse_event_script("at 100: marble is in basket\n", "t.events"));
  CHECK(late.time_seconds() == Approx(100).margin(0.05));
}

TEST_CASE("a late event time is skipped to once the earlier events end, not simulated") {
  // Sally's walk takes a few seconds; the million seconds after it must cost nothing.
  Observer observer = make_observer();
  observer.replay(
      parse_event_script("sally enters kitchen\nat 1000000: anne enters kitchen\n", "t.events"));
  CHECK(observer.time_seconds() > 1000000);
  CHECK(observer.frames_simulated() < 30 * 60);
  CHECK(observer.ask("where is anne") == "kitchen");
}

TEST_CASE("a carried object is in its carrier's hand while it moves") {
  Observer observer = make_observer();
  observer.run_events("anne enters kitchen\nmarble is in basket\nanne picks up marble\n");
  const SceneModel& scene = observer.scene();
  const int anne = scene.find_agent("anne");
  const int marble = scene.find_object("marble");
  const ObjectState& held = observer.world().objects[marble];
  REQUIRE(held.holder == anne);
  CHECK(held.pose.translation().isApprox(
      hand_pose(scene, observer.world(), anne, held.hand).translation(), 1e-9));
  CHECK(observer.ask("anne carries marble") == "yes");
  CHECK(observer.ask("anne believes anne carries marble") == "yes");
  observer.run_events("anne puts marble in box\n");
  CHECK(observer.ask("where is marble") == "box");
  CHECK(observer.ask("anne carries marble") == "no");
}

TEST_CASE("world snapshots fed by a controller are perceived like events") {
  Observer observer = make_observer();
  observer.run_events("sally enters kitchen\nmarble is in basket\n");
  const SceneModel& scene = observer.scene();
  WorldState world = observer.world();
  const int marble = scene.find_object("marble");
  world.objects[marble].pose.translation() =
      scene.regions[scene.find_region("box")].pose.translation();
  observer.observe(world);
  CHECK(observer.ask("where does sally think marble is") == "box");
  world.objects[marble].pose.translation() =
      scene.regions[scene.find_region("crate")].pose.translation();  // in the garden
  observer.observe(world);
  CHECK(observer.ask("where is marble") == "crate");
  CHECK(observer.ask("where does sally think marble is") == "unknown");  // she saw it vanish
}

TEST_CASE("a question deeper than the minds is an error, at the right depth it is answered") {
  Observer shallow = make_observer();
  CHECK(ask_error(shallow, "where does tom think anne thinks sally thinks marble is")
            .find("this question goes 3 minds deep, but the scene's minds go 2 deep") !=
        std::string::npos);
  CHECK(ask_error(shallow, "tom believes anne believes sally believes marble in box")
            .find("this goes 3 minds deep") != std::string::npos);
  Observer deep = make_observer("scene_depth3.json");
  CHECK(deep.ask("where does tom think anne thinks sally thinks marble is") == "unknown");
}

TEST_CASE("names in questions and events are checked against the scene") {
  Observer observer = make_observer();
  CHECK(ask_error(observer, "where is marbel")
            .find("unknown object or agent `marbel`; did you mean `marble`?") != std::string::npos);
  CHECK(ask_error(observer, "where does kitchen think marble is")
            .find("`kitchen` is a region, not an agent") != std::string::npos);
  CHECK_THROWS_AS(observer.run_events("sally enters kichen\n"), InputError);
  CHECK_THROWS_WITH(observer.run_events("tom puts key in drawer\n"),
                    Catch::Contains("`tom` does not hold `key`"));
  CHECK_THROWS_WITH(observer.run_events("mia exits garden\n"),
                    Catch::Contains("`mia` is not in `garden` (but in `outside`)"));
}

TEST_CASE("a robot named as the scene's root answers from its own eyes") {
  const Scene scene =
      load_scene(std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json");
  REQUIRE(scene.model->root_agent >= 0);
  const Observer observer(scene.model, scene.initial);
  CHECK(observer.root().owner() == scene.model->root_agent);
  CHECK(observer.ask("where is cylinder") == "robot_repository");  // its own, in front of it
  CHECK(observer.ask("where is human_cylinder") == "unknown");     // behind the occluder
  CHECK(observer.ask("human sees robot") == "no");  // the occluder hides it at its repository
  CHECK(observer.ask("robot sees human") == "yes");
  CHECK(observer.ask("where does human think cylinder is") == "unknown");
  CHECK(observer.ask("me knows cylinder in robot_repository") == "yes");
}

TEST_CASE("an agent knows where she put an object down, though she did not see it land") {
  // The drop point is below sally's field of view: only her own action tells her where the
  // marble went (before, her belief stayed at her hand's last pose, "kitchen").
  Observer observer = make_observer();
  observer.run_events("marble is in box\nsally moves marble to basket\n");
  CHECK(observer.ask("where is marble") == "basket");
  CHECK(observer.ask("where does sally think marble is") == "basket");
  CHECK(observer.ask("sally believes marble in basket") == "yes");
}

TEST_CASE("a frame budget stops events that need more frames, with an input error") {
  Observer observer = make_observer();
  observer.limit_frames(10);
  std::string message;
  try {
    observer.run_events("sally enters kitchen\n");  // a walk of many more than 10 frames
  } catch (const InputError& error) {
    message = error.what();
  }
  CHECK(message.find("need more than the 10 simulated frames allowed") != std::string::npos);
  CHECK(observer.frames_simulated() == 10);
  observer.limit_frames(-1);  // no limit: the same walk runs to its end
  observer.run_events("sally enters kitchen\n");
  CHECK(observer.ask("sally believes marble in cupboard") == "no");
}
