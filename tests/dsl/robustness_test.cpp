// The parser on mangled input: it never crashes or hangs, and whatever it accepts prints stably.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "dsl/parser.hpp"
#include "dsl/printer.hpp"

namespace {

// Parses `text`; on success checks the fixpoint. Any exception but InputError fails the test.
void parse_and_check(const std::string& text) {
  try {
    const std::string once = canonical(selfsim::parse_goal_file(text, "fuzz"));
    REQUIRE(canonical(selfsim::parse_goal_file(once, "again")) == once);
  } catch (const selfsim::InputError&) {
  }
}

std::vector<std::string> golden_texts() {
  std::vector<std::string> texts;
  const auto directory = std::filesystem::path(SELFSIM_SOURCE_DIR) / "tests/golden/dsl";
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.path().extension() != ".goals") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    texts.push_back(text.str());
  }
  std::sort(texts.begin(), texts.end());
  return texts;
}

}  // namespace

TEST_CASE("mutated golden inputs give a result or an input error, never anything else") {
  std::mt19937 random(20240611);  // fixed seed: the same mutations on every run
  const std::string pieces[] = {"(",      ")",          "{",        "}",        ";",
                                "\n",     " and ",      " or ",     " not ",    " knows ",
                                " sees ", " not-sees ", " in ",     " every ",  "goals ",
                                "#",      "\xff",       "\xc3\xa9", "finally ", " me "};
  const auto texts = golden_texts();
  REQUIRE_FALSE(texts.empty());
  for (int round = 0; round < 3000; ++round) {
    std::string text = texts[random() % texts.size()];
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = text.empty() ? 0 : random() % (text.size() + 1);
      switch (random() % 3) {
        case 0:
          text.insert(at, pieces[random() % std::size(pieces)]);
          break;
        case 1:
          text.erase(at, 1 + random() % 6);
          break;
        default:
          text.insert(at, 1, static_cast<char>(random() % 256));
          break;
      }
    }
    INFO(text);
    parse_and_check(text);
  }
}

TEST_CASE("random bytes give an input error, never a crash") {
  std::mt19937 random(7);
  for (int round = 0; round < 2000; ++round) {
    std::string text(random() % 64, '\0');
    for (char& c : text) c = static_cast<char>(random() % 256);
    parse_and_check(text);
    parse_and_check("goals g { " + text + " }");
  }
}

TEST_CASE("megabytes on one line are rejected in linear time, whatever they hold") {
  const std::size_t size = 4 << 20;
  CHECK_THROWS_WITH(selfsim::parse_goal_file(std::string(size, '\xff'), "big"),
                    Catch::StartsWith("big:1:1: error: the text is not UTF-8"));
  CHECK_THROWS_WITH(selfsim::parse_goal_file("goals g { " + std::string(size, '(') + " }", "big"),
                    Catch::Contains("nested too deeply"));
  CHECK_THROWS_WITH(selfsim::parse_goal_file(std::string(size, '\n') + "}", "big"),
                    Catch::Contains("no goal set is open"));
  CHECK_THROWS_WITH(selfsim::parse_goal_file("goals g { " + std::string(size, 'a') + " }", "big"),
                    Catch::Contains("expected a verb"));
}
