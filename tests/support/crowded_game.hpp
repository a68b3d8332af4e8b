// The competitive game with more people: copies of its own human, for the tests and benchmarks
// of sight and minds with several observers. Header-only: tests/ and bench/ both include it.
#pragma once

#include <memory>
#include <string>

#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"

namespace selfsim::testing {

/// Where the humans stand, in the order they are added: the game's own human first (across the
/// table from the robot), then behind the robot, at both ends of the table and at its corners.
struct CrowdPlace {
  double x, y, yaw_deg;
};
inline constexpr CrowdPlace kCrowdPlaces[8] = {{0, -1.3, 90},    {0, 2.3, -90},    {-2.4, 0, 0},
                                               {2.4, 0, 180},    {-1.6, -1.5, 60}, {1.6, -1.5, 120},
                                               {-1.6, 2.2, -60}, {1.6, 2.2, -120}};

struct Crowd {
  int humans = 4;       ///< the game's own human and humans-1 copies (`human2`, `human3`, ...)
  int depth = -1;       ///< the minds' depth; -1 keeps the scene's
  bool placed = true;   ///< stand them at kCrowdPlaces (at most 8); else all where the human is
  bool holding = true;  ///< the robot holds the cylinder in its right hand
  std::string scene;    ///< the game's scene.json; empty: the one in this source tree
};

/// The competitive game with `crowd.humans` humans, each tracking the robot with its gaze as the
/// game's own human does.
inline Scene crowded_game(const Crowd& crowd) {
  const Scene game = load_scene(crowd.scene.empty() ? std::string(SELFSIM_SOURCE_DIR) +
                                                          "/examples/competitive_game/scene.json"
                                                    : crowd.scene);
  auto model = std::make_shared<SceneModel>(*game.model);
  if (crowd.depth >= 0) model->mind_depth = crowd.depth;
  WorldState world = game.initial;
  const int robot = model->find_agent("robot");
  const int human = model->find_agent("human");
  for (int extra = 2; extra <= crowd.humans; ++extra) {
    AgentModel copy = model->agents[human];
    copy.name = "human" + std::to_string(extra);
    model->agents.push_back(copy);
    world.agents.push_back(world.agents[human]);
  }
  if (crowd.placed) {
    constexpr double kPi = 3.14159265358979323846;
    int placed = 0;
    for (int a = 0; a < static_cast<int>(model->agents.size()) && placed < 8; ++a) {
      if (a == robot) continue;
      const CrowdPlace& place = kCrowdPlaces[placed++];
      world.agents[a].base = Pose2{place.x, place.y, place.yaw_deg * kPi / 180};
      world.agents[a].gaze_yaw = world.agents[a].base.yaw;
    }
  }
  if (crowd.holding) {
    const int cylinder = model->find_object("cylinder");
    const int right = 1;
    world.objects[cylinder].holder = robot;
    world.objects[cylinder].hand = right;
    world.agents[robot].held[right] = cylinder;
  }
  if (crowd.placed || crowd.holding) {  // else the world stays the game's, people added
    update_gazes(*model, world);
    apply_holding(*model, world);
  }
  return Scene{model, world};
}

}  // namespace selfsim::testing
