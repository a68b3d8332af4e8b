// A hand-built world for the mind tests: humans on an open floor, a wall at x = 5, one ball.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "engine/mind/mind.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/sight.hpp"

namespace selfsim::testing {

constexpr double kPi = 3.14159265358979323846;

/// Humans named `names` (fixed gaze), a wall along y at x = 5 (x > 5.1 is hidden from x < 4.9),
/// a ball (sphere, radius 6 cm) and regions `front` (x -5..4.5), `beyond` (x 5.5..10) and `spot`
/// (a metre square around (3, -1), inside `front`).
struct MindWorld {
  SceneModel scene;
  WorldState world;

  explicit MindWorld(const std::vector<std::string>& names = {"ann", "bob"}, int depth = 2) {
    scene.name = "mind-test";
    scene.mind_depth = depth;
    StaticBody wall;
    wall.name = "wall";
    wall.shape = Shape::box(0.2, 20, 3);
    wall.pose.translation() = Vec3(5, 0, 1.5);
    scene.bodies.push_back(wall);
    Region front;
    front.name = "front";
    front.kind = "area";
    front.shape = Shape::box(9.5, 20, 3);
    front.pose.translation() = Vec3(-0.25, 0, 1.5);
    Region beyond = front;
    beyond.name = "beyond";
    beyond.shape = Shape::box(4.5, 20, 3);
    beyond.pose.translation() = Vec3(7.75, 0, 1.5);
    Region spot = front;
    spot.name = "spot";
    spot.shape = Shape::box(1, 1, 3);
    spot.pose.translation() = Vec3(3, -1, 1.5);
    spot.parent = 0;
    scene.regions = {front, beyond, spot};
    ObjectModel ball;
    ball.id = "ball";
    ball.kind = "ball";
    ball.shape = Shape::sphere(0.06);
    scene.objects.push_back(ball);
    world.objects.resize(1);
    for (const std::string& name : names) {
      AgentModel human;
      human.name = name;
      human.kind = AgentModel::Kind::kHuman;
      scene.agents.push_back(human);
      AgentState state;
      state.held = {-1, -1};
      world.agents.push_back(state);
    }
  }

  /// Stands agent `agent` at (x, y) looking along `yaw`.
  void stand(int agent, double x, double y, double yaw) {
    world.agents[agent].base = Pose2{x, y, yaw};
    world.agents[agent].gaze_yaw = yaw;
  }
  void put_ball(double x, double y, double z) {
    world.objects[0].holder = -1;
    world.objects[0].hand = -1;
    world.objects[0].pose = Pose::Identity();
    world.objects[0].pose.translation() = Vec3(x, y, z);
  }
  void give_ball(int agent) {
    world.objects[0].holder = agent;
    world.objects[0].hand = 0;
    world.agents[agent].held[0] = 0;
    apply_holding(scene, world);
  }

  /// The next frame: holding applied, every mind of `mind`'s tree updated from the truth.
  void step(Mind& mind) {
    ++world.frame;
    apply_holding(scene, world);
    const SightIndex index(world_shapes(scene, world));
    mind.update(scene, world, index);
  }

  Vec3 believed_ball(const Mind& mind) const {
    return mind.believed().objects[0].pose.translation();
  }
};

}  // namespace selfsim::testing
