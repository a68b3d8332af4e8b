// Text in trees (ids, names, clauses, parameters) through both formats: what XML would change
// is written as character references.
#include <catch2/catch.hpp>

#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;

namespace {
const ActionRegistry& registry() {
  static const ActionRegistry instance = selfsim::testing::toy_registry();
  return instance;
}

TreeReadOptions options() {
  TreeReadOptions read;
  read.registry = &registry();
  return read;
}

const std::string kTrees = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/trees/";

// The tree saved to XML and read back, as JSON.
std::string through_xml(const Tree& tree) {
  return save_tree_json(load_tree_xml(save_tree_xml(tree, &registry()), "saved.xml", options()));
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
  const std::string xml = save_tree_xml(tree, &registry());
  REQUIRE_THAT(xml, Catch::Contains("<BehaviorTree ID=\"carry&#9;open\">"));
  REQUIRE_THAT(
      xml, Catch::Contains("<Action ID=\"scripted\" label=\"&#13;&#10;&#9;&#10;&#13;&#13;\"/>"));
  REQUIRE_THAT(xml, Catch::Contains("CR LF&#13;&#10;, LF CR&#10;&#13;, tab&#9;, newline&#10;, "
                                    "entities &amp; &lt; &gt; &quot; &apos;\">"));
  REQUIRE(xml.find('\r') == std::string::npos);
  REQUIRE(xml.find('\t') == std::string::npos);
  REQUIRE(through_xml(tree) == text);
}

TEST_CASE("a tree built in code with whitespace in its text survives the XML round trip",
          "[bt][xml]") {
  std::unique_ptr<Node> root =
      sequence(action(registry(), "scripted", {{"label", "\r"}, {"outcome", "\r\n"}}),
               condition("cylinder\tin robot_goal"));
  root->set_name("\n\r \t");
  const Tree tree("a\rb", std::move(root));
  REQUIRE(through_xml(tree) == save_tree_json(tree));
}
