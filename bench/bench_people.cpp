// Frames per CPU second (one core) of the hypothetical robot's minds in the competitive game as
// people are added: 1, 2, 4 and 8 humans around the table, minds 1 to 3 deep. Each run also
// prints a digest of every mind's beliefs, meta and percepts on every frame, so that two builds
// (before and after a change to the minds) can be shown to give the same answers.
#include <time.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "engine/mind/mind.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/perception.hpp"
#include "tests/support/crowded_game.hpp"

using namespace selfsim;

namespace {

/// CPU time of this thread: the machine is shared, so frames per CPU second on one core is the
/// figure that does not depend on what else runs.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/// The game with `humans` humans (the first is the game's own, the others at the places of
/// tests/support/crowded_game.hpp, all tracking the robot) and minds `depth` deep; the robot
/// carries the cylinder in its right hand.
Scene with_people(const std::string& scene, int humans, int depth) {
  return testing::crowded_game({humans, depth, true, true, scene});
}

/// One frame of the hypothetical robot, as the simulator steps it: the robot walks back and
/// forth along the table (a walking pace, turning every two seconds), gazes turn to it, the
/// carried cylinder follows its hand, and the models re-imagine what each person sees.
void step(const SceneModel& scene, Mind& mind, int robot, int frame) {
  WorldState& world = mind.believed_for_writing();
  world.frame = frame;
  const double t = frame / scene.frame_rate;
  world.agents[robot].base.x += 1.4 / scene.frame_rate * (std::fmod(t, 4.0) < 2.0 ? 1 : -1);
  update_gazes(scene, world);
  apply_holding(scene, world);
  mind.update_models(scene);
}

// FNV-1a over the bits of what every mind believes, how it knows it and what it perceived.
struct Digest {
  std::uint64_t value = 1469598103934665603ULL;
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) value = (value ^ p[i]) * 1099511628211ULL;
  }
  void number(double x) { bytes(&x, sizeof x); }
  void integer(std::int64_t x) { bytes(&x, sizeof x); }
  void pose(const Pose& pose) { bytes(pose.matrix().data(), 16 * sizeof(double)); }
  void agent(const AgentState& state) {
    number(state.base.x);
    number(state.base.y);
    number(state.base.yaw);
    for (Eigen::Index j = 0; j < state.joints.size(); ++j) number(state.joints[j]);
    number(state.gaze_yaw);
    for (int held : state.held) integer(held);
    integer(state.present);
  }
  void mind(const Mind& mind) {
    integer(mind.owner());
    integer(mind.levels());
    const WorldState& believed = mind.believed();
    integer(believed.frame);
    for (std::size_t o = 0; o < believed.objects.size(); ++o) {
      const ObjectState& object = believed.objects[o];
      pose(object.pose);
      integer(object.holder);
      integer(object.hand);
      integer(object.present);
      integer(static_cast<int>(mind.object_meta(static_cast<int>(o)).how));
      integer(mind.object_meta(static_cast<int>(o)).last_seen_frame);
    }
    for (std::size_t a = 0; a < believed.agents.size(); ++a) {
      agent(believed.agents[a]);
      integer(static_cast<int>(mind.agent_meta(static_cast<int>(a)).how));
      integer(mind.agent_meta(static_cast<int>(a)).last_seen_frame);
    }
    const Percepts& percepts = mind.percepts();
    integer(percepts.observer);
    for (const SeenObject& seen : percepts.objects) {
      integer(seen.object);
      number(seen.visible_fraction);
      pose(seen.pose);
    }
    for (const SeenAgent& seen : percepts.agents) {
      integer(seen.agent);
      number(seen.visible_fraction);
      agent(seen.state);
    }
    for (const SeenHolding& seen : percepts.holdings) {
      integer(seen.agent);
      integer(seen.hand);
      integer(seen.object);
    }
    for (const Mind& model : mind.models()) this->mind(model);
  }
};

int count_minds(const Mind& mind) {
  int count = 1;
  for (const Mind& model : mind.models()) count += count_minds(model);
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : SELFSIM_SOURCE_DIR;
  // Each configuration runs for at least this much CPU time (and at least 20 frames).
  const double seconds = argc > 2 ? std::atof(argv[2]) : 0.5;
  // The digest covers this many frames from the start (one run, not timed).
  const int digest_frames = argc > 3 ? std::atoi(argv[3]) : 240;
  // Only this many humans (0: every count), for profiling one configuration.
  const int only_humans = argc > 4 ? std::atoi(argv[4]) : 0;
  // Only this depth (0: every depth).
  const int only_depth = argc > 5 ? std::atoi(argv[5]) : 0;
  const Scene game = load_scene(root + "/examples/competitive_game/scene.json");
  int robot = -1, human = -1;
  for (int a = 0; a < static_cast<int>(game.model->agents.size()); ++a) {
    (game.model->agents[a].kind == AgentModel::Kind::kRobot ? robot : human) = a;
  }
  if (robot < 0 || human < 0) {
    std::fprintf(stderr, "bench_people: the competitive game needs a robot and a human\n");
    return 1;
  }
  std::printf("the hypothetical robot's minds in the competitive game, frames per CPU second\n");
  std::printf("%-7s %-6s %6s %12s %8s  %s\n", "humans", "depth", "minds", "frames/s", "us/frame",
              "digest of every mind on every frame");
  for (int depth = 1; depth <= 3; ++depth) {
    if (only_depth > 0 && depth != only_depth) continue;
    for (int humans : {1, 2, 4, 8}) {
      if (only_humans > 0 && humans != only_humans) continue;
      const Scene scene =
          with_people(root + "/examples/competitive_game/scene.json", humans, depth);
      const SceneModel& model = *scene.model;

      Mind checked(model, robot, scene.initial, depth);
      Digest digest;
      for (int frame = 1; frame <= digest_frames; ++frame) {
        step(model, checked, robot, frame);
        digest.mind(checked);
      }

      Mind mind(model, robot, scene.initial, depth);
      int frames = 0;
      const double start = cpu_seconds();
      double elapsed = 0;
      while (frames < 20 || elapsed < seconds) {
        step(model, mind, robot, ++frames);
        if ((frames & 7) == 0 || frames < 20) elapsed = cpu_seconds() - start;
      }
      elapsed = cpu_seconds() - start;
      std::printf("%-7d %-6d %6d %12.0f %8.1f  %016llx\n", humans, depth, count_minds(mind),
                  frames / elapsed, 1e6 * elapsed / frames,
                  static_cast<unsigned long long>(digest.value));
      std::fflush(stdout);
    }
  }
  return 0;
}
