// How the readers scale: each input read at size N and 4N in the same run; linear readers take
// about 4x as long for 4x the input (a quadratic one 16x). JSON trees (one wide array, the shape
// nlohmann's callback parser was quadratic on), URDF chains of links without shapes, event
// scripts, goal files. Times are CPU time of this process, the best of three.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "dsl/events.hpp"
#include "dsl/parser.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/model/json_input.hpp"
#include "engine/model/robot_model.hpp"

using namespace selfsim;

namespace {

// This process's CPU time (s): on a machine busy with other work, wall time mostly measures the
// wait for a core.
double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

double best_seconds(const std::function<void()>& work, int repeats = 3) {
  double best = 1e300;
  for (int i = 0; i < repeats; ++i) {
    const double start = cpu_seconds();
    work();
    best = std::min(best, cpu_seconds() - start);
  }
  return best;
}

std::string wide_json(int count) {
  std::string text = "{\"id\": \"t\", \"root\": {\"type\": \"Sequence\", \"children\": [";
  for (int i = 0; i < count; ++i) {
    text += (i == 0 ? "" : ",") + std::string("{\"type\": \"Action\", \"action\": \"wait\"}");
  }
  return text + "]}}";
}

std::string chain_dir(int links) {
  const std::string dir =
      (std::filesystem::temp_directory_path() /
       ("selfsim_bench_chain_" + std::to_string(::getpid()) + "_" + std::to_string(links)))
          .string();
  std::filesystem::create_directories(dir);
  std::string text = "<robot name=\"chain\">\n";
  for (int i = 0; i < links; ++i) text += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  for (int i = 1; i < links; ++i) {
    text += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" +
            std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) +
            "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
            "velocity=\"1\"/></joint>\n";
  }
  std::ofstream(dir + "/chain.urdf") << text << "</robot>\n";
  std::ofstream(dir + "/chain.sidecar.json")
      << "{\"hands\": [{\"name\": \"h\", \"link\": \"l" << links - 1
      << "\", \"arm_joints\": [\"j1\"]}], \"eyes\": {\"link\": \"l0\"}}";
  return dir;
}

void report(const char* what, int n, double small_s, double large_s) {
  std::printf("%-34s N=%-7d %9.1f ms   4N: %9.1f ms   ratio %.2f (linear ~4, quadratic ~16)\n",
              what, n, small_s * 1000, large_s * 1000, large_s / small_s);
}

}  // namespace

int main() {
  {
    // JSON parsing alone (the tree reader stops at its node cap; the parse is the whole text).
    const int n = 50000;
    const std::string small = wide_json(n), large = wide_json(4 * n);
    report("JSON: parse a wide tree", n, best_seconds([&] { parse_json_text(small, "t.json"); }),
           best_seconds([&] { parse_json_text(large, "t.json"); }));
  }
  {
    const int n = 2500;
    const std::string small = chain_dir(n), large = chain_dir(4 * n);
    report("URDF: a chain without shapes", n, best_seconds([&] {
             RobotModel::load(small + "/chain.urdf", small + "/chain.sidecar.json");
           }),
           best_seconds(
               [&] { RobotModel::load(large + "/chain.urdf", large + "/chain.sidecar.json"); }));
    std::filesystem::remove_all(small);
    std::filesystem::remove_all(large);
  }
  {
    const int n = 20000;
    std::string small, large;
    for (int i = 0; i < n; ++i) small += "at " + std::to_string(i) + ": sally enters kitchen\n";
    for (int i = 0; i < 4 * n; ++i) large += "at " + std::to_string(i) + ": sally enters kitchen\n";
    report("events: a long script", n, best_seconds([&] { parse_event_script(small, "e"); }),
           best_seconds([&] { parse_event_script(large, "e"); }));
  }
  {
    const int n = 5000;
    const auto goals = [](int count) {
      std::string text = "goals g {\n";
      for (int i = 0; i < count; ++i) text += "  human sees robot carries cylinder\n";
      return text + "}\n";
    };
    const std::string small = goals(n), large = goals(4 * n);
    report("goals: a long goal set", n, best_seconds([&] { parse_goal_file(small, "g"); }),
           best_seconds([&] { parse_goal_file(large, "g"); }));
  }
  return 0;
}
