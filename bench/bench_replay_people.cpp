// Replay time per story with 3, 8 and 16 people in one room (tests/data/people/crowd*.json):
// everyone walks in on planned ways, a marble is placed, one person leaves, another moves the
// marble, and every second-order question is asked. Reported as CPU time per story and per
// simulated frame, with the straight-line walks of the same story as the baseline measured in
// the same run (the ratio is what planning walks costs), and the walks' validity checks.
// Usage: bench_replay_people [SOURCE_DIR]
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "engine/replay/replay.hpp"
#include "planners/walks.hpp"

using namespace selfsim;

namespace {

double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

std::string story(int people) {
  std::string text;
  for (int p = 1; p <= people; ++p) text += "p" + std::to_string(p) + " enters hall\n";
  text +=
      "marble is in basket\np" + std::to_string(people) + " exits hall\np1 moves marble to box\n";
  for (int a = 1; a <= people; ++a) {
    for (int b = 1; b <= people; ++b) {
      if (a != b)
        text += "? where does p" + std::to_string(a) + " think p" + std::to_string(b) +
                " thinks marble is\n";
    }
  }
  return text;
}

struct Run {
  double seconds = 0;
  long long frames = 0;
  long long checks = 0;
};

Run run(const Scene& scene, const EventScript& script, bool planned) {
  PlannedWalks walks;
  Observer observer(scene.model, scene.initial, planned ? &walks : nullptr);
  const double start = cpu_seconds();
  observer.replay(script);
  return Run{cpu_seconds() - start, observer.frames_simulated(), walks.checks()};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : SELFSIM_SOURCE_DIR;
  std::printf("%-7s %12s %10s %12s %14s %9s %12s\n", "people", "planned ms", "frames", "us/frame",
              "straight ms", "ratio", "walk checks");
  for (const int people : {3, 8, 16}) {
    const Scene scene =
        load_scene(root + "/tests/data/people/crowd" + std::to_string(people) + ".json");
    const EventScript script = parse_event_script(story(people), "bench.events");
    Run planned, straight;
    planned.seconds = straight.seconds = 1e300;
    for (int repeat = 0; repeat < 3; ++repeat) {  // the best of three of each
      const Run p = run(scene, script, true);
      const Run s = run(scene, script, false);
      if (p.seconds < planned.seconds) planned = p;
      if (s.seconds < straight.seconds) straight = s;
    }
    std::printf("%-7d %12.1f %10lld %12.1f %14.1f %8.2fx %12lld\n", people, planned.seconds * 1e3,
                planned.frames, planned.seconds * 1e6 / std::max(1LL, planned.frames),
                straight.seconds * 1e3, planned.seconds / straight.seconds, planned.checks);
  }
  return 0;
}
