// Frames per CPU second (one core) of the minds' update: the competitive game (the hypothetical
// robot's minds at depth 2 and 3) and four humans in the false-belief world, against one plain
// perception.
#include <time.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "engine/mind/mind.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/perception.hpp"
#include "engine/sight/sight.hpp"

using namespace selfsim;

namespace {

/// CPU time of this thread: the machine is shared, so frames per CPU second on one core is the
/// figure that does not depend on what else runs.
struct CpuClock {
  using time_point = double;
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  }
};
using Clock = CpuClock;

double seconds_since(Clock::time_point start) { return Clock::now() - start; }

/// The scene with its minds `depth` deep.
Scene with_depth(const Scene& scene, int depth) {
  auto model = std::make_shared<SceneModel>(*scene.model);
  model->mind_depth = depth;
  return Scene{model, scene.initial};
}

/// Moves `agent` back and forth along x by a walking pace (one frame's step).
void walk(WorldState& world, int agent, int frame, double fps) {
  const double t = frame / fps;
  AgentState& state = world.agents[agent];
  state.base.x = world.agents[agent].base.x + 1.4 / fps * (std::fmod(t, 4.0) < 2.0 ? 1 : -1);
  world.frame = frame;
}

/// Frames per second of the hypothetical robot's frame: its believed world changes (the robot
/// walks, its held object follows), and only its models are updated (update_models).
double robot_frames_per_second(const Scene& scene, int robot, int frames) {
  Mind mind(*scene.model, robot, scene.initial, scene.model->mind_depth);
  const auto start = Clock::now();
  for (int frame = 1; frame <= frames; ++frame) {
    WorldState& believed = mind.believed_for_writing();
    walk(believed, robot, frame, scene.model->frame_rate);
    apply_holding(*scene.model, believed);
    mind.update_models(*scene.model);
  }
  return frames / seconds_since(start);
}

/// Frames per second of the observer's frame: the truth changes, its shapes are indexed, and
/// the all-seeing root and every model below it are updated.
double observer_frames_per_second(const Scene& scene, int walker, int frames) {
  WorldState world = scene.initial;
  Mind root(*scene.model, Mind::kAllSeeing, world, scene.model->mind_depth,
            InitialBeliefs::kOnlySelf);
  const auto start = Clock::now();
  for (int frame = 1; frame <= frames; ++frame) {
    walk(world, walker, frame, scene.model->frame_rate);
    apply_holding(*scene.model, world);
    const SightIndex index(world_shapes(*scene.model, world));
    root.update(*scene.model, world, index);
  }
  return frames / seconds_since(start);
}

/// The baseline: one agent's plain perception of the scene's world (index built each time).
double perceptions_per_second(const Scene& scene, int observer, int repeats) {
  std::size_t seen = 0;
  const auto start = Clock::now();
  for (int i = 0; i < repeats; ++i) {
    const SightIndex index(world_shapes(*scene.model, scene.initial));
    seen += perceive(*scene.model, scene.initial, index, observer).agents.size();
  }
  const double rate = repeats / seconds_since(start);
  if (seen == static_cast<std::size_t>(-1)) std::printf("unreachable\n");
  return rate;
}

int count_minds(const Mind& mind) {
  int count = 1;
  for (const Mind& model : mind.models()) count += count_minds(model);
  return count;
}

void report(const char* name, const Scene& scene, int root, double fps, double baseline) {
  const Mind tree(*scene.model, root, scene.initial, scene.model->mind_depth);
  std::printf("%-44s depth %d  %3d minds  %9.0f frames/s  (%.2f perceptions' time a frame)\n", name,
              scene.model->mind_depth, count_minds(tree), fps, baseline / fps);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : SELFSIM_SOURCE_DIR;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 20000;
  const Scene game = load_scene(root + "/examples/competitive_game/scene.json");
  const Scene rooms = load_scene(root + "/examples/false_belief/scene.json");

  int robot = -1, human = -1;
  for (int a = 0; a < static_cast<int>(game.model->agents.size()); ++a) {
    (game.model->agents[a].kind == AgentModel::Kind::kRobot ? robot : human) = a;
  }
  if (robot < 0 || human < 0) {
    std::fprintf(stderr, "bench_minds: the competitive game needs a robot and a human\n");
    return 1;
  }
  const double game_baseline = perceptions_per_second(game, human, frames);
  std::printf("baseline: one perception (index built) of the competitive game: %.0f /s\n",
              game_baseline);
  for (int depth : {2, 3}) {
    const Scene scene = with_depth(game, depth);
    report("competitive game, hypothetical robot", scene, robot,
           robot_frames_per_second(scene, robot, frames), game_baseline);
    report("competitive game, observer (truth perceived)", scene, Mind::kAllSeeing,
           observer_frames_per_second(scene, robot, frames), game_baseline);
  }

  // Four humans in the kitchen, one of them walking about.
  Scene kitchen = rooms;
  const int kitchen_region = kitchen.model->find_region("kitchen");
  const Vec3 centre = kitchen.model->regions[kitchen_region].pose.translation();
  const double pi = 3.14159265358979323846;
  for (int a = 0; a < static_cast<int>(kitchen.initial.agents.size()); ++a) {
    const double angle = -pi / 2 + 2 * pi * a / 4;
    AgentState& state = kitchen.initial.agents[a];
    state.base =
        Pose2{centre.x() + 2.4 * std::cos(angle), centre.y() + 2.4 * std::sin(angle), angle + pi};
    state.gaze_yaw = angle + pi;
  }
  const double rooms_baseline = perceptions_per_second(kitchen, 0, frames);
  std::printf("baseline: one perception (index built) of the four humans: %.0f /s\n",
              rooms_baseline);
  for (int depth : {2, 3}) {
    const Scene scene = with_depth(kitchen, depth);
    report("four humans, observer (truth perceived)", scene, Mind::kAllSeeing,
           observer_frames_per_second(scene, 1, frames / 4), rooms_baseline);
  }
  return 0;
}
