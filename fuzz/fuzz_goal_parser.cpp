// libFuzzer target: any bytes given to the goal parser give a tree or an InputError, and any
// tree prints to a canonical text that parses back to itself (the fixpoint property).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dsl/parser.hpp"
#include "dsl/printer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const selfsim::GoalFile file = selfsim::parse_goal_file(text, "fuzz.goals");
    const std::string once = selfsim::canonical(file);
    (void)selfsim::to_json(file).dump();
    const std::string twice = selfsim::canonical(selfsim::parse_goal_file(once, "canonical"));
    if (twice != once) {
      std::fprintf(stderr, "canonical form is not a fixpoint:\n%s\n---\n%s\n", once.c_str(),
                   twice.c_str());
      std::abort();
    }
  } catch (const selfsim::InputError&) {
    // Bad input is expected; only crashes, hangs and broken fixpoints are findings.
  }
  try {
    selfsim::parse_clause(text, {"fuzz.events", 3, 5, ""});
  } catch (const selfsim::InputError&) {
  }
  return 0;
}
