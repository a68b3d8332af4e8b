// The URDF fuzzer's work without libFuzzer: each input of its seed corpus (the shipped robots,
// the test robots and the bad URDFs of tests/data, cut at the fuzzer's 8192 bytes) read and
// posed as fuzz_urdf does (fuzz/urdf_input.hpp), round after round for SECONDS of CPU time;
// reports inputs per second of this process's CPU (target: at least 500 in the fuzz build, which
// adds coverage and sanitizers) and, per input, how many read.
//   bench_urdf_inputs [SOURCE_DIR] [SECONDS] [MAX_LEN]   (MAX_LEN: fuzz.sh's -max_len, 8192)
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/urdf_input.hpp"

namespace {

double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

// The files fuzz.sh copies into the corpus of the urdf target.
std::vector<std::string> corpus(const std::string& source) {
  namespace fs = std::filesystem;
  std::vector<std::string> inputs;
  const auto add_all = [&](const fs::path& dir, bool nested) {
    if (!fs::is_directory(dir)) return;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const fs::path folder = nested ? entry.path() / "urdf" : fs::path();
      if (nested) {
        if (!fs::is_directory(folder)) continue;
        for (const auto& file : fs::directory_iterator(folder)) {
          if (file.path().extension() == ".urdf") inputs.push_back(file.path().string());
        }
      } else if (entry.path().extension() == ".urdf") {
        inputs.push_back(entry.path().string());
      }
    }
  };
  for (const auto& robot : fs::directory_iterator(source + "/robots")) add_all(robot.path(), false);
  add_all(source + "/tests/data/robots", true);
  add_all(source + "/tests/data/scenes/bad", false);
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string source = argc > 1 ? argv[1] : SELFSIM_SOURCE_DIR;
  const double seconds = argc > 2 ? std::stod(argv[2]) : 2.0;
  const std::size_t max_len = argc > 3 ? std::stoul(argv[3]) : 8192;
  std::vector<std::string> texts;
  int read = 0;
  for (const std::string& file : corpus(source)) {
    std::stringstream text;
    text << std::ifstream(file, std::ios::binary).rdbuf();
    texts.push_back(text.str().substr(0, max_len));
  }
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("selfsim_bench_urdf_" + std::to_string(::getpid()) + ".urdf"))
                               .string();
  const auto run = [&](const std::string& text) {
    return selfsim::read_and_pose_urdf(reinterpret_cast<const std::uint8_t*>(text.data()),
                                       text.size(), path);
  };
  for (const std::string& text : texts) read += run(text) ? 1 : 0;  // warm up, count
  long inputs = 0;
  const double start = cpu_seconds();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (const std::string& text : texts) run(text);
    inputs += static_cast<long>(texts.size());
    elapsed = cpu_seconds() - start;
  }
  std::filesystem::remove(path);
  std::printf("URDF fuzzer's inputs: %zu in the corpus (%d read, %zu refused)\n", texts.size(),
              read, texts.size() - static_cast<std::size_t>(read));
  std::printf("%.0f inputs/s of CPU (%ld inputs in %.2f s)\n",
              static_cast<double>(inputs) / elapsed, inputs, elapsed);
  return 0;
}
