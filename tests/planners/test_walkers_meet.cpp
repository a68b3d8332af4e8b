// Walkers who meet: events that run at the same time walk people at the same time, and no two
// bodies ever overlap, checked on every frame (docs/events.md, "Walkers who meet").
#include <catch2/catch.hpp>
#include <string>

#include "engine/replay/replay.hpp"
#include "planners/walks.hpp"

using namespace selfsim;

namespace {

// The least gap between two present people's bodies (bases apart less their torsos' radii) on
// every frame of `script`, run in `scene_file` with planned walks.
double least_gap(const std::string& scene_file, const std::string& script, std::string& where) {
  const Scene scene = load_scene(std::string(SELFSIM_SOURCE_DIR) + "/" + scene_file);
  PlannedWalks walks;
  Observer observer(scene.model, scene.initial, &walks);
  double least = 1e9;
  observer.set_frame_hook([&](const Observer& seen) {
    const SceneModel& model = seen.scene();
    const WorldState& world = seen.world();
    for (std::size_t a = 0; a < world.agents.size(); ++a) {
      for (std::size_t b = a + 1; b < world.agents.size(); ++b) {
        if (!world.agents[a].present || !world.agents[b].present) continue;
        const double apart = std::hypot(world.agents[a].base.x - world.agents[b].base.x,
                                        world.agents[a].base.y - world.agents[b].base.y);
        const double gap =
            apart - model.agents[a].body.torso_radius - model.agents[b].body.torso_radius;
        if (gap < least) {
          least = gap;
          where = model.agents[a].name + " and " + model.agents[b].name + " on frame " +
                  std::to_string(world.frame);
        }
      }
    }
  });
  observer.replay(parse_event_script(script, "meet.events"));
  return least;
}

}  // namespace

TEST_CASE("two people walking to one doorway at once never overlap, on any frame") {
  // Both start at once from the row outside the hall; their ways meet at its only doorway.
  std::string where;
  const double gap = least_gap("tests/data/people/crowd8.json",
                               "p1 enters hall\nat 0: p8 enters hall\n"
                               "? where is p1\n? where is p8\n",
                               where);
  INFO("closest: " << where);
  CHECK(gap >= 0.0);
}

TEST_CASE("two people crossing a room the opposite ways at once never overlap, on any frame") {
  // Sally goes from the kitchen's middle to Anne's side while Anne goes to Sally's: head on.
  std::string where;
  const double gap = least_gap("examples/false_belief/scene.json",
                               "sally enters kitchen\nanne enters kitchen\n"
                               "sally goes to box\nat 0: anne goes to basket\n",
                               where);
  INFO("closest: " << where);
  CHECK(gap >= 0.0);
}
