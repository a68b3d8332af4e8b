// Event scripts for people who walk like people: doors, leaving for a named place, going to any
// region, and questions about the past, with their diagnostics.
#include <catch2/catch.hpp>

#include "dsl/events.hpp"

using namespace selfsim;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_event_script(text, "t.events");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("doors, exits to a place and goes to are read with their names") {
  const EventScript script = parse_event_script(
      "anne opens kitchen_door\nanne closes kitchen_door\nbob exits attic to outside\n"
      "bob exits attic\ntom goes to garden\n",
      "s.events");
  REQUIRE(script.events.size() == 5);
  CHECK(script.events[0].kind == Event::Kind::kOpens);
  CHECK(script.events[0].door.name == "kitchen_door");
  CHECK(script.events[0].door.place().column == 12);
  CHECK(script.events[1].kind == Event::Kind::kCloses);
  CHECK(script.events[2].kind == Event::Kind::kExits);
  CHECK(script.events[2].region.name == "attic");
  CHECK(script.events[2].to.name == "outside");
  CHECK(script.events[2].to.place().column == 20);
  CHECK(script.events[3].to.name.empty());
  CHECK(script.events[4].kind == Event::Kind::kGoesTo);
  CHECK(script.events[4].region.name == "garden");
  CHECK(script.events[2].text == "bob exits attic to outside");
}

TEST_CASE("questions about the past are read with their moments") {
  const EventScript script = parse_event_script(
      "? where was marble at the beginning\n"
      "? where was marble at the start\n"
      "? where was marble when anne  moves marble to box   # a comment\n"
      "? where was marble at line 4\n"
      "? where was marble at 4.5 s\n"
      "? where did anne think sally thought marble was at 2\n"
      "? where does anne think marble is\n",
      "q.events");
  REQUIRE(script.questions.size() == 7);
  CHECK(script.questions[0].when == Question::When::kBeginning);
  CHECK(script.questions[1].when == Question::When::kBeginning);
  CHECK(script.questions[2].when == Question::When::kEvent);
  CHECK(script.questions[2].when_event == "anne moves marble to box");
  CHECK(script.questions[2].when_place.column == 20);
  CHECK(script.questions[3].when == Question::When::kLine);
  CHECK(script.questions[3].when_line == 4);
  CHECK(script.questions[4].when == Question::When::kTime);
  CHECK(script.questions[4].when_seconds == 4.5);
  const Question& deep = script.questions[5];
  CHECK(deep.when == Question::When::kTime);
  REQUIRE(deep.path.size() == 2);
  CHECK(deep.path[0].name == "anne");
  CHECK(deep.path[1].name == "sally");
  CHECK(deep.object.name == "marble");
  CHECK(script.questions[6].when == Question::When::kNow);
}

TEST_CASE("bad doors and past questions are placed errors") {
  CHECK(error_of("anne opens\n").find("t.events:1:11: error: expected a door name after `opens`") ==
        0);
  CHECK(error_of("bob exits attic to\n")
            .find("t.events:1:19: error: expected a region name after `to`") == 0);
  CHECK(error_of("tom goes garden\n").find("t.events:1:10: error: expected `to` after `goes`") ==
        0);
  CHECK(error_of("? where was marble\n")
            .find("t.events:1:19: error: expected `at` or `when` after `marble`") == 0);
  CHECK(error_of("? where was marble when\n")
            .find("t.events:1:24: error: expected an event after `when`") == 0);
  CHECK(error_of("? where was marble when anne flies\n")
            .find("t.events:1:30: error: unknown event `flies`") == 0);
  CHECK(error_of("? where was marble at line two\n")
            .find("t.events:1:28: error: expected a line number after `at line`") == 0);
  CHECK(error_of("? where was marble at the end\n")
            .find("t.events:1:27: error: expected `beginning` after `at the`") == 0);
  CHECK(error_of("? where did anne think marble is at 3\n")
            .find("t.events:1:31: error: expected `thought` or `was` after `marble`") == 0);
  CHECK(error_of("? where was marble at 3 now\n")
            .find("t.events:1:25: error: unexpected `now` after the question") == 0);
}
