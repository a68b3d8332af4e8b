// Name resolution of goals against a scene's names, and the "did you mean" suggestions.
#include "dsl/names.hpp"

#include <catch2/catch.hpp>

#include "dsl/parser.hpp"

namespace {

selfsim::NameTable game_names() {
  selfsim::NameTable names;
  names.agents = {{"robot", selfsim::AgentKind::kRobot}, {"human", selfsim::AgentKind::kHuman}};
  names.objects = {"robot_cylinder", "robot_football"};
  names.object_kinds = {"cylinder", "football"};
  names.regions = {"robot_goal", "human_goal", "robot_repository"};
  return names;
}

// The message resolve_names throws for a one-goal file, or "" when every name resolves.
std::string resolution_error(const std::string& statement) {
  const auto file = selfsim::parse_goal_file("goals g {\n  " + statement + "\n}\n", "g.goals");
  try {
    selfsim::resolve_names(file, game_names());
  } catch (const selfsim::InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("the competitive game's goals resolve against its scene's names") {
  const auto file = selfsim::load_goal_file(std::string(SELFSIM_SOURCE_DIR) +
                                            "/examples/competitive_game/game.goals");
  CHECK_NOTHROW(selfsim::resolve_names(file, game_names()));
}

TEST_CASE("object ids and object kinds both resolve as objects") {
  CHECK(resolution_error("robot carries robot_cylinder").empty());
  CHECK(resolution_error("robot carries cylinder").empty());
  CHECK(resolution_error("human sees football").empty());
  CHECK(resolution_error("cylinder in robot_goal and robot in robot_goal").empty());
  CHECK(resolution_error("me near robot_repository").empty());
}

TEST_CASE("an unknown name is reported at its place with the closest known name") {
  CHECK(resolution_error("cylinder in robot_gaol") ==
        "g.goals:2:15: error: unknown region or container `robot_gaol`; did you mean "
        "`robot_goal`?\n"
        "  cylinder in robot_gaol\n"
        "              ^");
  CHECK_THAT(resolution_error("humann knows cylinder in robot_goal"),
             Catch::StartsWith("g.goals:2:3: error: unknown agent `humann`; did you mean "
                               "`human`?"));
  CHECK_THAT(resolution_error("human sees robot carries cylindr"),
             Catch::StartsWith("g.goals:2:28: error: unknown object `cylindr`; did you mean "
                               "`cylinder`?"));
}

TEST_CASE("a name of the wrong sort is reported as such, without a suggestion") {
  CHECK_THAT(resolution_error("robot_goal carries cylinder"),
             Catch::StartsWith("g.goals:2:3: error: `robot_goal` is a region, but an agent"));
  CHECK_THAT(resolution_error("cylinder knows robot carries football"),
             Catch::Contains("`cylinder` is an object, but an agent is needed here"));
}

TEST_CASE("names far from every known one get no suggestion") {
  CHECK(resolution_error("zebra in robot_goal") ==
        "g.goals:2:3: error: unknown object or agent `zebra`\n"
        "  zebra in robot_goal\n"
        "  ^");
}

TEST_CASE("collect_names lists every name use in text order with its role, never me") {
  const auto file = selfsim::parse_goal_file(
      "goals g { human knows me carries cylinder and robot sees football; a near b }", "f");
  const auto uses = selfsim::collect_names(file);
  REQUIRE(uses.size() == 6);
  CHECK(uses[0].name == "human");
  CHECK(uses[0].role == selfsim::NameRole::kAgent);
  CHECK(uses[1].name == "cylinder");
  CHECK(uses[1].role == selfsim::NameRole::kObject);
  CHECK(uses[2].name == "robot");
  CHECK(uses[3].name == "football");
  CHECK(uses[3].role == selfsim::NameRole::kThing);
  CHECK(uses[4].role == selfsim::NameRole::kAny);
  CHECK(uses[5].place.column == 75);
}

TEST_CASE("a question clause resolves on its own") {
  const auto clause = selfsim::parse_clause("human believes cylindr in robot_goal", {});
  CHECK_THROWS_WITH(selfsim::resolve_names(*clause, game_names()),
                    Catch::Contains("did you mean `cylinder`?"));
}

TEST_CASE("every did-you-mean ends the message as ; did you mean `NAME`? or adds nothing") {
  CHECK(selfsim::did_you_mean("shelv", {"table", "shelf"}) == "; did you mean `shelf`?");
  CHECK(selfsim::did_you_mean("kitchen", {"shelf", "table"}).empty());
  CHECK(selfsim::did_you_mean("IN", {"in"}) == "; did you mean `in`?");
  CHECK(selfsim::quoted("robot_goal") == "`robot_goal`");
}

TEST_CASE("a name look-up gives the index of the first equal name, or the placed-later problem") {
  const std::vector<std::string> regions = {"kitchen", "hall", "kitchen"};
  const selfsim::NameLookup hall = selfsim::look_up_name("hall", regions, "region");
  CHECK(hall.found());
  CHECK(hall.index == 1);
  CHECK(hall.problem.empty());
  CHECK(selfsim::look_up_name("kitchen", regions, "region").index == 0);
  const selfsim::NameLookup typo = selfsim::look_up_name("kitchn", regions, "region");
  CHECK_FALSE(typo.found());
  CHECK(typo.problem == "unknown region `kitchn`; did you mean `kitchen`?");
  CHECK(selfsim::look_up_name("attic", regions, "region").problem == "unknown region `attic`");
  CHECK(selfsim::look_up_name("halll", regions, "region", "no room `halll` here").problem ==
        "no room `halll` here; did you mean `hall`?");
}

TEST_CASE("a goal set is looked up by name with a suggestion for a near miss") {
  const auto file = selfsim::parse_goal_file(
      "goals hide {\n  robot_cylinder in robot_goal\n}\n"
      "goals seen {\n  robot_cylinder in robot_goal\n}\n",
      "g.goals");
  CHECK(selfsim::look_up_goal_set(file, "seen").index == 1);
  CHECK(selfsim::look_up_goal_set(file, "hid").problem ==
        "no goal set `hid` in the file; did you mean `hide`?");
}
