// The competitive game for action tests: the scene, a seeded planner provided as a service, the
// built-in registry, and a runner that plays one action the way the behaviour-tree runtime does
// (frame by frame).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "actions/builtins.hpp"
#include "engine/bt/tree.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "planners/motion.hpp"

namespace selfsim::test {

/// The competitive game loaded once, and a fresh planner and registry per Game.
struct Game {
  explicit Game(std::uint64_t seed = 7) {
    static const Scene loaded =
        load_scene(std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json");
    scene = loaded.model;
    world = loaded.initial;
    planner = std::make_unique<MotionPlanner>(scene, seed);
    services.provide(planner.get());
    register_builtin_actions(registry);
    robot = scene->find_agent("robot");
    human = scene->find_agent("human");
  }
  int object(const std::string& id) const { return scene->find_object(id); }
  int region(const std::string& name) const { return scene->find_region(name); }
  int hand(const std::string& name) const { return scene->agents[robot].robot->find_hand(name); }
  /// The acting side: the robot acting in `world`, the planner in its services.
  ActionContext context() { return ActionContext{scene, robot, &world, 1.0 / 30, 0, &services}; }
  /// The query side of the same state.
  ActionQuery query() const { return ActionQuery{scene, robot, &world, 1.0 / 30, &services}; }

  std::shared_ptr<const SceneModel> scene;
  WorldState world;
  std::unique_ptr<MotionPlanner> planner;
  ActionServices services;
  ActionRegistry registry;
  int robot = -1;
  int human = -1;
};

/// What playing one action gave: its status and reason, the frames it ran, the world before it
/// started (for re-checking its motion), and the node (whose instance keeps its trajectory).
struct Played {
  bt::Status status = bt::Status::kIdle;
  std::string reason;
  int frames = 0;
  WorldState before;
  std::unique_ptr<bt::ActionNode> node;
};

/// Plays `action` to its end like the simulator's frame: tick, then held objects follow hands,
/// then the clock moves on. Expectations are applied by the node when it succeeds.
inline Played play(Game& game, const std::string& action, ActionParams params,
                   int frame_limit = 3000) {
  Played played;
  played.before = game.world;
  played.node = std::make_unique<bt::ActionNode>(game.registry, action, std::move(params));
  bt::TickContext context{game.context(), nullptr, nullptr};
  while (played.frames < frame_limit) {
    played.status = played.node->tick(context);
    apply_holding(*game.scene, game.world);
    if (played.status != bt::Status::kRunning) break;
    ++game.world.frame;
    ++played.frames;
  }
  played.reason = played.node->failure_reason();
  return played;
}

/// The trajectory the action of `played` followed (motion actions only), or nullptr.
template <class T>
const Trajectory* followed(const Played& played) {
  const T* action = dynamic_cast<const T*>(&played.node->instance());
  return action ? &action->trajectory() : nullptr;
}

/// Where an object is in the robot's body frame (x forward, y left, z up from the floor).
inline Vec3 in_robot_frame(const Game& game, const Vec3& point) {
  return to_pose(game.world.agents[game.robot].base).inverse() * point;
}

}  // namespace selfsim::test
