// Event scripts: every event form, questions, times, and every diagnostic with its place.
#include <catch2/catch.hpp>

#include "dsl/events.hpp"

using namespace selfsim;

namespace {

/// The diagnostic text a script gets, or "" if it parses.
std::string error_of(const std::string& text) {
  try {
    parse_event_script(text, "t.events");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("each event form is read with its names and places") {
  const EventScript script = parse_event_script(
      "sally enters kitchen\n"
      "anne exits kitchen\n"
      "marble is in basket\n"
      "anne moves marble to box\n"
      "tom picks up key\n"
      "tom puts key in drawer\n",
      "s.events");
  REQUIRE(script.events.size() == 6);
  CHECK(script.events[0].kind == Event::Kind::kEnters);
  CHECK(script.events[0].actor.name == "sally");
  CHECK(script.events[0].region.name == "kitchen");
  CHECK(script.events[0].region.place().column == 14);
  CHECK(script.events[1].kind == Event::Kind::kExits);
  CHECK(script.events[2].kind == Event::Kind::kIsIn);
  CHECK(script.events[2].actor.name == "marble");
  CHECK(script.events[2].region.name == "basket");
  CHECK(script.events[3].kind == Event::Kind::kMoves);
  CHECK(script.events[3].object.name == "marble");
  CHECK(script.events[3].region.name == "box");
  CHECK(script.events[4].kind == Event::Kind::kPicksUp);
  CHECK(script.events[4].object.name == "key");
  CHECK(script.events[5].kind == Event::Kind::kPutsIn);
  CHECK(script.events[5].region.name == "drawer");
  CHECK(script.events[5].place.line == 6);
  CHECK(script.events[5].place.file == "s.events");
  CHECK(script.items.size() == 6);
  // A name's place and line, for later messages: the line is held once for all its names.
  const Event& moves = script.events[3];
  const SourcePlace to_box = moves.region.place();
  CHECK((to_box.file == "s.events" && to_box.line == 4 && to_box.column == 22));
  CHECK(moves.region.source_line() == "anne moves marble to box");
  CHECK(moves.actor.line == moves.object.line);
  CHECK(moves.actor.line == moves.region.line);
  CHECK(script.events[1].to.place().line == 0);  // no `to PLACE`: unplaced
  CHECK(script.events[1].to.source_line() == "");
}

TEST_CASE("comments, blank lines and times are read, and untimed events have no time") {
  const EventScript script = parse_event_script(
      "# the setting\n"
      "\n"
      "at 0: sally enters kitchen   # she goes first\n"
      "at 4.5: anne enters kitchen\n"
      "marble is in basket\n",
      "s.events");
  REQUIRE(script.events.size() == 3);
  CHECK(*script.events[0].at_seconds == 0);
  CHECK(*script.events[1].at_seconds == 4.5);
  CHECK_FALSE(script.events[2].at_seconds.has_value());
  CHECK(script.events[1].text == "anne enters kitchen");
  CHECK(script.events[1].place.column == 9);
}

TEST_CASE("where questions of every depth are read with their paths") {
  const EventScript script = parse_event_script(
      "? where is marble\n"
      "? where does sally think marble is\n"
      "? where does anne think sally thinks marble is   # second order\n"
      "?where does tom think anne thinks sally thinks marble is\n",
      "q.events");
  REQUIRE(script.questions.size() == 4);
  CHECK(script.questions[0].kind == Question::Kind::kWhere);
  CHECK(script.questions[0].path.empty());
  CHECK(script.questions[0].object.name == "marble");
  CHECK(script.questions[0].text == "where is marble");
  REQUIRE(script.questions[2].path.size() == 2);
  CHECK(script.questions[2].path[0].name == "anne");
  CHECK(script.questions[2].path[1].name == "sally");
  CHECK(script.questions[2].text == "where does anne think sally thinks marble is");
  REQUIRE(script.questions[3].path.size() == 3);
  CHECK(script.questions[3].path[2].name == "sally");
  CHECK(script.items[1].is_question);
}

TEST_CASE("a clause question is parsed by the goal language") {
  const EventScript script = parse_event_script(
      "? sally believes marble in basket\n? not anne knows marble in box\n", "q.events");
  REQUIRE(script.questions.size() == 2);
  const Question& question = script.questions[0];
  CHECK(question.kind == Question::Kind::kClause);
  REQUIRE(question.clause);
  CHECK(question.clause->kind() == Clause::Kind::kAttitude);
  CHECK(question.clause->attitude() == AttitudeKind::kBelieves);
  CHECK(script.questions[1].clause->kind() == Clause::Kind::kNot);
}

TEST_CASE("a question from the command line is placed in its own text") {
  const Question question =
      parse_question("where does sally think marble is", SourcePlace{"--ask", 1, 1, ""});
  CHECK(question.path.size() == 1);
  CHECK(question.object.place().column == 24);
  try {
    parse_question("where dose sally think marble is", SourcePlace{"--ask", 1, 1, ""});
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(
        std::string(error.what()).find("--ask:1:7: error: expected `is`, `was`, `does` or `did`") ==
        0);
  }
}

TEST_CASE("an empty script is no error") {
  CHECK(parse_event_script("", "e.events").items.empty());
  CHECK(parse_event_script("# nothing\n\n", "e.events").items.empty());
}

TEST_CASE("a misspelt event gets a suggestion at the word's place") {
  const std::string error = error_of("sally enters kitchen\nanne entres kitchen\n");
  CHECK(error.find("t.events:2:6: error: unknown event `entres`") == 0);
  CHECK(error.find("; did you mean `enters`?") != std::string::npos);
  CHECK(error.find("\nanne entres kitchen\n     ^") != std::string::npos);
}

TEST_CASE("a missing name is reported where it should be") {
  CHECK(error_of("sally enters\n")
            .find("t.events:1:13: error: expected a region name after "
                  "`enters`, found the end of the line") == 0);
  CHECK(error_of("anne moves to box\n")
            .find("1:12: error: expected an object name after "
                  "`moves`, found `to`") != std::string::npos);
  CHECK(error_of("sally\n").find("1:6: error: expected an event after `sally`") !=
        std::string::npos);
  CHECK(error_of("enters kitchen\n")
            .find("1:1: error: expected an agent or object name at the "
                  "start of the event, found `enters`") != std::string::npos);
}

TEST_CASE("a missing keyword of a two-word event is reported") {
  CHECK(error_of("marble is basket\n").find("1:11: error: expected `in` after `is`") !=
        std::string::npos);
  CHECK(error_of("anne moves marble into box\n")
            .find("1:19: error: expected `to` after `moves marble`, found `into`") !=
        std::string::npos);
  CHECK(error_of("tom picks key\n").find("1:11: error: expected `up` after `picks`") !=
        std::string::npos);
  CHECK(error_of("tom puts key drawer\n").find("1:14: error: expected `in` after `puts key`") !=
        std::string::npos);
}

TEST_CASE("words after a complete event are an error") {
  CHECK(error_of("sally enters kitchen now\n")
            .find("1:22: error: unexpected `now` after the event") != std::string::npos);
  CHECK(error_of("sally enters kitchen; anne enters kitchen\n")
            .find("1:21: error: unexpected `;` after the event") != std::string::npos);
}

TEST_CASE("bad times are errors") {
  CHECK(error_of("at soon: sally enters kitchen\n")
            .find("1:4: error: expected a time in seconds (0 to 1000000) after `at`, found "
                  "`soon`") != std::string::npos);
  CHECK(error_of("at -1: sally enters kitchen\n").find("1:4: error: expected a time") !=
        std::string::npos);
  CHECK(error_of("at 3 sally enters kitchen\n")
            .find("1:6: error: expected `:` after `at 3`, found `sally`") != std::string::npos);
  CHECK(error_of("at 3:\n").find("1:6: error: expected an event after `at 3:`") !=
        std::string::npos);
  CHECK(error_of("at 5: sally enters kitchen\nat 2: anne enters kitchen\n")
            .find("2:4: error: time 2 is before the time of an earlier event (5 s)") !=
        std::string::npos);
  CHECK(error_of("at 2: ? where is marble\n").find("1:7: error: a question takes no time") !=
        std::string::npos);
}

TEST_CASE("bad where questions are errors") {
  CHECK(error_of("?\n").find("1:2: error: expected a question after `?`") != std::string::npos);
  CHECK(
      error_of("? where marble\n")
          .find(
              "1:9: error: expected `is`, `was`, `does` or `did` after `where`, found `marble`") !=
      std::string::npos);
  CHECK(error_of("? where is\n").find("1:11: error: expected an object or agent name after `is`") !=
        std::string::npos);
  CHECK(error_of("? where does sally marble is\n")
            .find("1:20: error: expected `think` after `does sally`, found `marble`") !=
        std::string::npos);
  CHECK(error_of("? where does anne think sally marble is\n")
            .find("1:31: error: expected `thinks` or `is` after `sally`, found `marble`") !=
        std::string::npos);
  CHECK(error_of("? where does anne think sally thinks\n")
            .find("1:37: error: expected an agent or object name after `thinks`") !=
        std::string::npos);
  CHECK(error_of("? where is marble now\n")
            .find("1:19: error: unexpected `now` after the question") != std::string::npos);
}

TEST_CASE("a bad clause question gets the goal language's diagnostic on the script's line") {
  const std::string error = error_of("sally enters kitchen\n? sally belives marble in basket\n");
  CHECK(error.find("t.events:2:") == 0);
  CHECK(error.find("? sally belives marble in basket") != std::string::npos);
}

TEST_CASE("characters that are no part of the language are errors") {
  CHECK(error_of("sally enters kitch$en\n").find("1:19: error: unexpected `$` after the event") !=
        std::string::npos);
  const std::string error = error_of("s\xc3\xa4lly enters kitchen\n");
  CHECK(error.find("1:2: error: expected an event after `s`") != std::string::npos);
  CHECK(error.find("found `\xc3\xa4`") != std::string::npos);
}

TEST_CASE("bytes that are not UTF-8 and missing files are errors") {
  CHECK(error_of("sally enters kitchen\nanne \xff enters\n")
            .find("t.events:2:6: error: the text is not UTF-8 (byte 0xFF)") == 0);
  try {
    load_event_script("/nonexistent/x.events");
    FAIL("no error");
  } catch (const InputError& error) {
    CHECK(std::string(error.what()) ==
          "/nonexistent/x.events: error: cannot read the event script: no such file");
  }
}

TEST_CASE("a where question longer than the clause depth limit is refused where it passes it") {
  std::string question = "? where does sally think";
  for (int i = 0; i < 300; ++i) question += " anne thinks";
  question += " marble is\n";
  CHECK_THAT(error_of(question),
             Catch::Contains("t.events:1:") &&
                 Catch::Contains("error: the question goes more than 200 minds deep"));
}

TEST_CASE("one reader for every text format: NUL, control characters, lone CR and a BOM") {
  // The NUL is refused where it stands, and the message is whole (not cut at the NUL).
  const std::string nul = error_of(std::string("sally enters kitchen\nanne \0enters hall\n", 39));
  CHECK(nul.find("t.events:2:6: error: unexpected character U+0000\n") == 0);
  CHECK(nul.find('\0') == std::string::npos);
  CHECK(error_of("sally enters\x01 kitchen\n")
            .find("t.events:1:13: error: unexpected character "
                  "U+0001") == 0);
  CHECK(error_of("sally enters kitchen\ranne enters hall\n")
            .find("t.events:1:21: error: a carriage return (U+000D) without a line feed") == 0);
  // A byte-order mark is skipped, as in goal files: columns count after it.
  const EventScript script = parse_event_script("\xEF\xBB\xBFsally enters kitchen\r\n", "t.events");
  REQUIRE(script.events.size() == 1);
  CHECK(script.events[0].actor.name == "sally");
  CHECK(script.events[0].actor.place().column == 1);
  CHECK(error_of("\xEF\xBB\xBFsally enters 5\n").find("t.events:1:14: error:") == 0);
}

TEST_CASE("times are decimal numbers: hex, inf and nan are refused at their place") {
  CHECK(error_of("at 0x10: sally enters kitchen\n")
            .find("t.events:1:4: error: expected a time in seconds (0 to 1000000) after `at`, "
                  "found `0x10` (hex numbers are not read: write numbers in decimal)") == 0);
  CHECK(error_of("at inf: sally enters kitchen\n").find("t.events:1:4: error:") == 0);
  CHECK(error_of("at 1e: sally enters kitchen\n").find("t.events:1:4: error:") == 0);
  CHECK(parse_event_script("at 2.5e1: sally enters kitchen\n", "t").events[0].at_seconds.value() ==
        25.0);
}

TEST_CASE("a script of more events than the cap is refused at the first line past it") {
  std::string text;
  for (int i = 0; i <= kMaxScriptItems; ++i) text += "sally enters kitchen\n";
  CHECK(error_of(text).find("t.events:100001:1: error: the script holds more than 100000 events "
                            "and questions") == 0);
}
