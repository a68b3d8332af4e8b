// How the readers scale: each input read at size N and 4N in the same run; linear readers take
// about 4x as long for 4x the input (a quadratic one 16x). JSON trees (one wide array, the shape
// nlohmann's callback parser was quadratic on), URDF chains of links without shapes, event
// scripts, goal files. Times are CPU time, the best of three, each read in a child process forked
// for it, so that both sizes start from the same heap: repeated in one process, a size whose
// memory the allocator keeps (below glibc's largest mmap threshold, 32 MB) reads warm from the
// second run on, while a larger one is mapped afresh and page-faulted every time (the event
// script at 4N is 60 MB of events), which made a linear reader look 8-13x. The minor page faults
// of each read are printed beside its time.
//   bench_readers [json|urdf|events|goals] [--in-process]   (default: all four, in children;
//   --in-process measures as the benchmark did before, for comparison)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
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

// One read's CPU time and minor page faults.
struct Cost {
  double seconds = 0;
  long faults = 0;
};

// `work` run in this process (`--in-process`, as the benchmark measured before), and inside
// each child of in_child.
Cost in_process(const std::function<void()>& work) {
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  const double start = cpu_seconds();
  work();
  Cost cost;
  cost.seconds = cpu_seconds() - start;
  getrusage(RUSAGE_SELF, &after);
  cost.faults = after.ru_minflt - before.ru_minflt;
  return cost;
}

// `work` run once in a child process forked for it: its heap is the parent's, which never read.
Cost in_child(const std::function<void()>& work) {
  int pipe_ends[2];
  if (pipe(pipe_ends) != 0) return {};
  const pid_t child = fork();
  if (child == 0) {
    close(pipe_ends[0]);
    const Cost cost = in_process(work);
    const ssize_t written = write(pipe_ends[1], &cost, sizeof cost);
    _exit(written == static_cast<ssize_t>(sizeof cost) ? 0 : 1);
  }
  close(pipe_ends[1]);
  Cost cost;
  const ssize_t got = read(pipe_ends[0], &cost, sizeof cost);
  close(pipe_ends[0]);
  waitpid(child, nullptr, 0);
  return got == static_cast<ssize_t>(sizeof cost) ? cost : Cost{};
}

bool g_in_process = false;  // set by `--in-process`

Cost best_cost(const std::function<void()>& work, int repeats = 3) {
  Cost best{1e300, 0};
  for (int i = 0; i < repeats; ++i) {
    const Cost cost = g_in_process ? in_process(work) : in_child(work);
    if (cost.seconds < best.seconds) best = cost;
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

void report(const char* what, int n, const Cost& small, const Cost& large) {
  std::printf(
      "%-30s N=%-6d %8.1f ms (%6ld faults)  4N: %8.1f ms (%6ld faults)  ratio %.2f (linear ~4, "
      "quadratic ~16)\n",
      what, n, small.seconds * 1000, small.faults, large.seconds * 1000, large.faults,
      large.seconds / small.seconds);
}

}  // namespace

int main(int argc, char** argv) {
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--in-process") == 0) {
      g_in_process = true;
    } else {
      only = argv[i];
    }
  }
  const auto wanted = [&](const char* reader) { return only.empty() || only == reader; };
  std::printf("each read %s, best of three\n",
              g_in_process ? "in this process (warm heap for sizes the allocator keeps)"
                           : "in a child process forked for it");
  if (wanted("json")) {
    // JSON parsing alone (the tree reader stops at its node cap; the parse is the whole text).
    const int n = 50000;
    const std::string small = wide_json(n), large = wide_json(4 * n);
    report("JSON: parse a wide tree", n, best_cost([&] { parse_json_text(small, "t.json"); }),
           best_cost([&] { parse_json_text(large, "t.json"); }));
  }
  if (wanted("urdf")) {
    const int n = 2500;
    const std::string small = chain_dir(n), large = chain_dir(4 * n);
    report(
        "URDF: a chain without shapes", n,
        best_cost([&] { RobotModel::load(small + "/chain.urdf", small + "/chain.sidecar.json"); }),
        best_cost([&] { RobotModel::load(large + "/chain.urdf", large + "/chain.sidecar.json"); }));
    std::filesystem::remove_all(small);
    std::filesystem::remove_all(large);
  }
  if (wanted("events")) {
    const int n = 20000;
    std::string small, large;
    for (int i = 0; i < n; ++i) small += "at " + std::to_string(i) + ": sally enters kitchen\n";
    for (int i = 0; i < 4 * n; ++i) large += "at " + std::to_string(i) + ": sally enters kitchen\n";
    report("events: a long script", n, best_cost([&] { parse_event_script(small, "e"); }),
           best_cost([&] { parse_event_script(large, "e"); }));
  }
  if (wanted("goals")) {
    const int n = 5000;
    const auto goals = [](int count) {
      std::string text = "goals g {\n";
      for (int i = 0; i < count; ++i) text += "  human sees robot carries cylinder\n";
      return text + "}\n";
    };
    const std::string small = goals(n), large = goals(4 * n);
    report("goals: a long goal set", n, best_cost([&] { parse_goal_file(small, "g"); }),
           best_cost([&] { parse_goal_file(large, "g"); }));
  }
  return 0;
}
