// Memory, counted: the heap bytes live at the peak (every operator new of this program counted)
// for the goal parser and its JSON per input byte, and for a trace per frame, each against its
// baseline in the same run (the token list the parser no longer keeps, the JSON tree `parse
// --json` no longer builds, the trace kept in memory that `--trace` no longer keeps).
#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <new>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>

#include "actions/builtins.hpp"
#include "dsl/input_file.hpp"
#include "dsl/lexer.hpp"
#include "dsl/parser.hpp"
#include "dsl/printer.hpp"
#include "engine/bt/tree.hpp"
#include "engine/sim/simulator.hpp"
#include "engine/trace/trace.hpp"

namespace {

std::size_t live_bytes = 0;
std::size_t peak_bytes = 0;

void* counted(void* block) {
  if (!block) throw std::bad_alloc();
  live_bytes += malloc_usable_size(block);
  if (live_bytes > peak_bytes) peak_bytes = live_bytes;
  return block;
}

void uncounted(void* block) {
  if (!block) return;
  live_bytes -= malloc_usable_size(block);
  std::free(block);
}

// The peak of live heap bytes while `work` runs, above what was live when it began.
std::size_t peak_of(const std::function<void()>& work) {
  const std::size_t before = live_bytes;
  peak_bytes = live_bytes;
  work();
  return peak_bytes - before;
}

// A stream that counts what is written to it and keeps none of it (a file, for memory).
class CountingBuffer : public std::streambuf {
 public:
  std::size_t written = 0;

 protected:
  int_type overflow(int_type c) override {
    ++written;
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char*, std::streamsize n) override {
    written += static_cast<std::size_t>(n);
    return n;
  }
};

std::string repeated(const std::string& unit, std::size_t bytes) {
  std::string text;
  for (std::size_t i = 0; text.size() < bytes; ++i) {
    std::string copy = unit;
    for (std::size_t at = 0; (at = copy.find("goals ", at)) != std::string::npos; at += 6) {
      copy.insert(at + 6, "s" + std::to_string(i) + "_");  // goal set names are unique
    }
    text += copy;
  }
  return text;
}

}  // namespace

void* operator new(std::size_t size) { return counted(std::malloc(size ? size : 1)); }
void* operator new[](std::size_t size) { return counted(std::malloc(size ? size : 1)); }
void* operator new(std::size_t size, std::align_val_t align) {
  return counted(std::aligned_alloc(static_cast<std::size_t>(align),
                                    (size + static_cast<std::size_t>(align) - 1) /
                                        static_cast<std::size_t>(align) *
                                        static_cast<std::size_t>(align)));
}
void operator delete(void* block) noexcept { uncounted(block); }
void operator delete[](void* block) noexcept { uncounted(block); }
void operator delete(void* block, std::size_t) noexcept { uncounted(block); }
void operator delete[](void* block, std::size_t) noexcept { uncounted(block); }
void operator delete(void* block, std::align_val_t) noexcept { uncounted(block); }
void operator delete(void* block, std::size_t, std::align_val_t) noexcept { uncounted(block); }

using namespace selfsim;

int main() {
  const std::string game = std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/";
  std::printf("goal parser, heap bytes at the peak per input byte (1 MB of each shape):\n");
  std::printf("  %-26s %8s %8s %12s %12s %13s\n", "shape", "parse", "tokens*", "json tree*",
              "json stream", "parse --json");
  const std::pair<const char*, std::string> shapes[] = {
      {"the shipped game goals", read_input_file(game + "game.goals", "the goal file")},
      {"short facts", "goals g {\n" + repeated("cylinder in robot_goal\n", 4000) + "}\n"},
      {"shortest facts", "goals g {\n" + repeated("a in b;", 7000) + "}\n"},
      {"blank lines and comments", "goals g {\n" + repeated("\n# a comment\n", 4000) + "a in b}\n"},
      {"attitudes 15 deep", "goals g {\n" +
                                repeated(
                                    "human knows " +
                                        [] {
                                          std::string chain;
                                          for (int i = 0; i < 14; ++i) chain += "human knows ";
                                          return chain;
                                        }() +
                                        "a in b\n",
                                    6000) +
                                "}\n"},
  };
  for (const auto& [name, unit] : shapes) {
    const std::string text = repeated(unit, std::size_t{1} << 20);
    const double bytes = static_cast<double>(text.size());
    GoalFile file;
    const std::size_t parse = peak_of([&] { file = parse_goal_file(text, "bench.goals"); });
    const std::size_t tokens = peak_of([&] { (void)tokenize(text); });
    const std::size_t tree = peak_of([&] { (void)to_json(file).dump(2); });
    CountingBuffer sink;
    std::ostream out(&sink);
    std::vector<const GoalSet*> sets;
    for (const GoalSet& set : file.sets) sets.push_back(&set);
    const std::size_t stream = peak_of([&] { write_json(out, sets); });
    file = GoalFile();
    // What `selfsim parse --json` holds: the file read, its tree, and the JSON written out.
    const std::size_t command = peak_of([&] {
      std::string read = text;
      const GoalFile parsed = parse_goal_file(std::move(read), "bench.goals");
      std::vector<const GoalSet*> all;
      for (const GoalSet& set : parsed.sets) all.push_back(&set);
      write_json(out, all);
    });
    std::printf("  %-26s %8.1f %8.1f %12.1f %12.1f %13.1f\n", name, parse / bytes, tokens / bytes,
                tree / bytes, stream / bytes, command / bytes);
  }
  std::printf(
      "  (* baselines: the token list the parser kept before, the JSON tree parse --json\n"
      "   built before; parse counts the syntax tree it returns, 1 byte of it the text; json\n"
      "   stream is write_json alone, parse --json the whole command: text, tree and output)\n");

  // A trace of the competitive game while the robot waits: memory per frame, kept or streamed.
  const Scene scene = load_scene(game + "scene.json");
  ActionRegistry registry;
  register_builtin_actions(registry);
  std::printf("trace of the competitive game (the robot waiting), heap bytes at the peak:\n");
  std::size_t kept[2] = {0, 0}, streamed[2] = {0, 0};
  const int lengths[2] = {300, 1500};
  for (int k = 0; k < 2; ++k) {
    const int frames = lengths[k];
    const auto run = [&](SimulationListener& listener) {
      Simulator simulator = Simulator::from_scene(scene);
      simulator.add_listener(&listener);
      simulator.set_tree(bt::Tree("wait", bt::action(registry, "wait", {{"seconds", "1000"}})));
      (void)simulator.run_until_idle(frames);
      return simulator;
    };
    kept[k] = peak_of([&] {
      TraceRecorder recorder;
      (void)run(recorder);
    });
    std::size_t text_bytes = 0;
    streamed[k] = peak_of([&] {
      CountingBuffer sink;
      std::ostream out(&sink);
      TraceWriter writer(out);
      const Simulator simulator = run(writer);
      writer.finish(simulator, {});
      text_bytes = sink.written;
    });
    std::printf(
        "  %5d frames (%zu bytes of text a frame): kept in memory (baseline) %.2f MB, "
        "streamed %.2f MB\n",
        frames, text_bytes / frames, kept[k] / 1e6, streamed[k] / 1e6);
  }
  const double more = lengths[1] - lengths[0];
  std::printf("  growth per frame: kept %.0f bytes, streamed %.0f bytes\n",
              (double(kept[1]) - double(kept[0])) / more,
              (double(streamed[1]) - double(streamed[0])) / more);
  return 0;
}
