// Text in trees (ids, names, clauses, parameters) through both formats: what XML would change
// is written as character references, and what XML cannot hold is refused on reading.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;

namespace {
const ActionRegistry& registry() { return selfsim::testing::toy_actions(); }

TreeReadOptions options() { return selfsim::testing::toy_read_options(); }

const std::string kTrees = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/trees/";

std::string error_of(const std::string& text) {
  try {
    if (!text.empty() && text[0] == '<') {
      load_tree_xml(text, "tree.xml", options());
    } else {
      load_tree_json(text, "tree.json", options());
    }
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

// The tree saved to XML and read back, as JSON.
std::string through_xml(const Tree& tree) {
  return save_tree_json(load_tree_xml(save_tree_xml(tree, &registry()), "saved.xml", options()));
}

std::string xml_tree(const std::string& id, const std::string& body) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"" + id + "\">\n" + body +
         "\n</BehaviorTree>\n</root>";
}
}  // namespace

TEST_CASE("tab, newline and carriage return in a tree's text survive the XML round trip",
          "[bt][xml]") {
  // The fuzzer's finding: carry_open.json with "carry" changed to "c\rry" saved a raw CR, which
  // tinyxml2 reads back as LF. This file has CR, CR LF, LF CR, tabs and newlines everywhere.
  const std::string text = read_text_file(kTrees + "xml_whitespace.json");
  const Tree tree = load_tree_json(text, "xml_whitespace.json", options());
  REQUIRE(tree.id() == "carry\topen");
  REQUIRE(save_tree_json(tree) == text);
  // A tab in the id is refused by BehaviorTree.CPP 4 (it is no node name), so the XML writer
  // refuses it; in names and parameters it is kept.
  REQUIRE_THROWS_AS(save_tree_xml(tree, &registry()), InputError);
  const Tree renamed("carry_open", tree.root().clone());
  const std::string xml = save_tree_xml(renamed, &registry());
  REQUIRE_THAT(xml, Catch::Contains("<BehaviorTree ID=\"carry_open\">"));
  REQUIRE_THAT(xml, Catch::Contains("<scripted label=\"&#13;&#10;&#9;&#10;&#13;&#13;\"/>"));
  REQUIRE_THAT(xml, Catch::Contains("CR LF&#13;&#10;, LF CR&#10;&#13;, tab&#9;, newline&#10;, "
                                    "entities &amp; &lt; &gt; &quot; &apos;\">"));
  REQUIRE(xml.find('\r') == std::string::npos);
  REQUIRE(xml.find('\t') == std::string::npos);
  REQUIRE(through_xml(renamed) == save_tree_json(renamed));
}

TEST_CASE("a tree built in code with whitespace in its text survives the XML round trip",
          "[bt][xml]") {
  std::unique_ptr<Node> root =
      sequence(action(registry(), "scripted", {{"label", "\r"}, {"outcome", "\r\n"}}),
               condition("cylinder\tin robot_goal"));
  root->set_name("\n\r \t");
  const Tree tree("ab", std::move(root));
  REQUIRE(through_xml(tree) == save_tree_json(tree));
}

TEST_CASE("characters XML cannot hold are refused in JSON trees with their place", "[bt][json]") {
  const std::string action = R"({"type": "Action", "action": "scripted", "params": )";
  REQUIRE_THAT(error_of(R"({"id": "t\u0000u", "root": null})"),
               Catch::Contains("/id") && Catch::Contains("control character U+0000"));
  REQUIRE_THAT(error_of(R"({"root": )" + action + R"({"label": "a\u001fb"}}})"),
               Catch::Contains("/root/params/label") && Catch::Contains("U+001F"));
  REQUIRE_THAT(error_of(R"({"root": {"type": "Condition", "clause": "cylinder\u0001"}})"),
               Catch::Contains("/root/clause") && Catch::Contains("U+0001"));
  REQUIRE_THAT(
      error_of(R"({"root": {"type": "Sequence", "name": "\b", "children": []}})"),
      Catch::Contains("/root/name") && Catch::Contains("U+0008") && Catch::Contains("XML"));
}

TEST_CASE("characters XML cannot hold are refused in XML trees with their line", "[bt][xml]") {
  REQUIRE_THAT(error_of(xml_tree("t", "<Sequence name=\"a&#1;\"/>")),
               Catch::Contains("tree.xml:3") && Catch::Contains("attribute `name`") &&
                   Catch::Contains("U+0001"));
  REQUIRE_THAT(error_of(xml_tree("t", "<Action ID=\"scripted\" label=\"\x02\"/>")),
               Catch::Contains("tree.xml:3") && Catch::Contains("attribute `label`") &&
                   Catch::Contains("U+0002"));
  REQUIRE_THAT(error_of(xml_tree("t&#27;", "<Sequence/>")),
               Catch::Contains("tree.xml:2") && Catch::Contains("U+001B"));
}

TEST_CASE("an empty tree id is refused, as a BehaviorTree.CPP XML tree needs an ID", "[bt][json]") {
  REQUIRE_THAT(error_of(R"({"id": "", "root": null})"),
               Catch::Contains("/id") && Catch::Contains("must not be empty"));
}
