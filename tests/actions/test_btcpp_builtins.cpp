// BehaviorTree.CPP built-ins in a user's XML: <Sleep msec> read as selfsim's wait (msec / 1000
// seconds), SequenceStar as SequenceWithMemory, and the built-ins selfsim does not read refused
// at their element, by name.
#include <catch2/catch.hpp>
#include <string>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"
#include "tests/support/builtin_registry.hpp"

using namespace selfsim;
using namespace selfsim::bt;

namespace {

const ActionRegistry& builtins() { return testing::builtin_registry(); }

TreeReadOptions options() {
  TreeReadOptions read;
  read.registry = &builtins();
  return read;
}

std::string v4(const std::string& body) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"t\">\n" + body +
         "\n</BehaviorTree>\n</root>";
}

// The first line of the error reading `body` as the tree of tree.xml, or "(no error)".
std::string error_of(const std::string& body) {
  try {
    load_tree_xml(v4(body), "tree.xml", options());
  } catch (const InputError& error) {
    const std::string text = error.what();
    return text.substr(0, text.find('\n'));
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a BehaviorTree.CPP Sleep is selfsim's wait for msec / 1000 seconds", "[bt][xml]") {
  const std::string file = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/trees/btcpp/sleep.xml";
  const Tree tree = load_tree_xml(read_text_file(file), file, options());
  const std::string json = save_tree_json(tree);
  // 1500 ms is 1.5 s, 20 ms 0.02 s (exact decimals, not 0.020000000000000001), 0 ms none.
  CHECK_THAT(json, Catch::Contains("\"type\": \"SequenceWithMemory\""));
  CHECK_THAT(json, Catch::Contains("\"action\": \"wait\",\n        \"params\": {\n"
                                   "          \"seconds\": \"1.5\""));
  CHECK_THAT(json, Catch::Contains("\"name\": \"short\""));
  CHECK_THAT(json, Catch::Contains("\"seconds\": \"0.02\""));
  CHECK_THAT(json, Catch::Contains("\"seconds\": \"0\""));
  // Written back, a Sleep is the wait it was read as (same behaviour; the file then needs
  // selfsim's `wait` registered, as it needs `look_at`).
  const std::string xml = save_tree_xml(tree, &builtins());
  CHECK_THAT(xml, Catch::Contains("<wait seconds=\"1.5\"/>"));
  CHECK_THAT(xml, Catch::Contains("<wait name=\"short\" seconds=\"0.02\"/>"));
  CHECK_THAT(xml, !Catch::Contains("Sleep"));
  CHECK(save_tree_json(load_tree_xml(xml, "back.xml", options())) == json);
}

TEST_CASE("a Sleep's msec is whole milliseconds from 0 to 4294967295", "[bt][xml]") {
  CHECK(error_of("<Sleep msec=\"1000000000\"/>") == "(no error)");  // wait's longest
  // Beyond selfsim's wait (a million seconds), though BehaviorTree.CPP's port would take it.
  CHECK(error_of("<Sleep msec=\"1000000001\"/>") ==
        "tree.xml:3:8: error: <Sleep msec=\"1000000001\"> as `wait`: action `wait`: parameter "
        "`seconds`: expected seconds (a number from 0 to 1000000), got `1000000.001`");
  CHECK(error_of("<Sleep msec=\"000000001500\"/>") == "(no error)");  // leading zeros
  CHECK(error_of("<Sleep/>") ==
        "tree.xml:3:1: error: <Sleep> needs msec (the milliseconds it sleeps)");
  CHECK(error_of("<Sleep msec=\"-5\"/>") ==
        "tree.xml:3:8: error: <Sleep> msec must be whole milliseconds from 0 to 4294967295 (it "
        "is never negative), got `-5`");
  for (const std::string msec : {"1.5", "", "4294967296"}) {  // fractional, empty, too large
    CHECK(error_of("<Sleep msec=\"" + msec + "\"/>") ==
          "tree.xml:3:8: error: <Sleep> msec must be whole milliseconds from 0 to 4294967295, "
          "got `" +
              msec + "`");
  }
  CHECK_THAT(error_of("<Sleep msec=\"{pause}\"/>"),
             Catch::StartsWith("tree.xml:3:8: error: <Sleep> msec must be whole milliseconds") &&
                 Catch::Contains("write <wait seconds=\"{pause}\"/>"));
  CHECK(error_of("<Sleep msec=\"5\" sec=\"1\"/>") ==
        "tree.xml:3:17: error: unknown attribute `sec` on <Sleep>; did you mean `msec`?");
  CHECK(error_of("<Sleep msec=\"5\"><AlwaysSuccess/></Sleep>") ==
        "tree.xml:3:17: error: <Sleep> has no children");
}

TEST_CASE("a BehaviorTree.CPP built-in selfsim does not read is refused by name", "[bt][xml]") {
  for (const char* node : {"TryCatch", "AsyncSequence", "RunOnce", "UnsetBlackboard", "LoopInt",
                           "Switch2", "ParallelAll", "WasEntryUpdated"}) {
    INFO(node);
    CHECK_THAT(error_of(std::string("<") + node + "/>"),
               Catch::StartsWith(std::string("tree.xml:3:1: error: <") + node +
                                 "> is a BehaviorTree.CPP built-in that selfsim does not read "
                                 "(selfsim reads Sequence, Fallback, "));
  }
  CHECK_THAT(error_of("<Sleeep msec=\"5\"/>"),
             Catch::StartsWith("tree.xml:3:1: error: unknown node <Sleeep>") &&
                 Catch::EndsWith("; did you mean `Sleep`?"));
}
