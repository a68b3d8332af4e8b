// Properties over every golden goal file: the canonical form is a fixpoint and keeps the tree.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/parser.hpp"
#include "dsl/printer.hpp"

namespace {

namespace fs = std::filesystem;

// The golden inputs, as paths relative to the repository (as the diagnostics print them).
std::vector<std::string> golden_inputs(bool errors) {
  std::vector<std::string> inputs;
  const fs::path directory = fs::path(SELFSIM_SOURCE_DIR) / "tests/golden/dsl";
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (entry.path().extension() != ".goals") continue;
    fs::path error_file = entry.path();
    error_file.replace_extension(".err");
    if (fs::exists(error_file) == errors) {
      inputs.push_back("tests/golden/dsl/" + entry.path().filename().string());
    }
  }
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

std::string read(const std::string& path) {
  std::ifstream in(fs::path(SELFSIM_SOURCE_DIR) / path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("printing a parsed golden file and parsing it again gives the same text") {
  const auto inputs = golden_inputs(false);
  REQUIRE(inputs.size() >= 25);
  for (const std::string& input : inputs) {
    INFO(input);
    const std::string once = canonical(selfsim::parse_goal_file(read(input), input));
    const std::string twice = canonical(selfsim::parse_goal_file(once, "canonical"));
    CHECK(twice == once);
  }
}

TEST_CASE("the canonical form of a golden file keeps every goal's modality and clause tree") {
  for (const std::string& input : golden_inputs(false)) {
    INFO(input);
    const selfsim::GoalFile original = selfsim::parse_goal_file(read(input), input);
    const selfsim::GoalFile again = selfsim::parse_goal_file(canonical(original), "canonical");
    REQUIRE(again.sets.size() == original.sets.size());
    for (std::size_t s = 0; s < original.sets.size(); ++s) {
      const auto& goals = original.sets[s].goals;
      const auto& goals_again = again.sets[s].goals;
      CHECK(again.sets[s].name == original.sets[s].name);
      REQUIRE(goals_again.size() == goals.size());
      for (std::size_t g = 0; g < goals.size(); ++g) {
        CHECK(goals_again[g].modality == goals[g].modality);
        CHECK(goals_again[g].explicit_modality);
        CHECK(goals_again[g].text() == goals[g].text());
        CHECK(to_json(*goals_again[g].clause) == to_json(*goals[g].clause));
      }
    }
  }
}

TEST_CASE("the stored JSON of a golden file is what to_json gives for it") {
  for (const std::string& input : golden_inputs(false)) {
    INFO(input);
    std::string json_path = input.substr(0, input.size() - 6) + ".json";
    const auto expected = nlohmann::json::parse(read(json_path));
    CHECK(to_json(selfsim::load_goal_file(std::string(SELFSIM_SOURCE_DIR) + "/" + input)) ==
          expected);
  }
}

TEST_CASE("every golden error input throws exactly its stored diagnostic") {
  const auto inputs = golden_inputs(true);
  REQUIRE(inputs.size() >= 15);
  for (const std::string& input : inputs) {
    INFO(input);
    const std::string expected = read(input.substr(0, input.size() - 6) + ".err");
    try {
      selfsim::parse_goal_file(read(input), input);
      FAIL("no error for " << input);
    } catch (const selfsim::InputError& error) {
      CHECK(std::string(error.what()) + "\n" == expected);
    }
  }
}
