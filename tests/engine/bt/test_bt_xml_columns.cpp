// The columns of XML tree errors: each element's `<name` and each attribute's `name=`, found in
// the source (tinyxml2 gives lines only), however the elements and attributes share lines.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/bt/tree_xml.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;

namespace {

std::string message_of(const std::string& text) {
  try {
    load_tree_xml(text, "tree.xml", selfsim::testing::toy_read_options());
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

std::string error_of(const std::string& text) { return first_line(message_of(text)); }

std::string v4(const std::string& body) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"t\">\n" + body +
         "\n</BehaviorTree>\n</root>";
}

}  // namespace

TEST_CASE("an error names the element's column when several elements share its line",
          "[bt][xml][columns]") {
  REQUIRE_THAT(error_of(v4("<Sequence><scripted/><Sequense/></Sequence>")),
               Catch::StartsWith("tree.xml:3:22: error: unknown node <Sequense>"));
  // A comment holding the same text, and a '>' inside an attribute's value, move nothing.
  REQUIRE_THAT(
      error_of(v4("<Sequence><!-- <Sequense/> --><scripted label=\"a>b\"/><Sequense/></Sequence>")),
      Catch::StartsWith("tree.xml:3:54: error: unknown node <Sequense>"));
}

TEST_CASE("an attribute's error names the attribute, on its own line and in its own element",
          "[bt][xml][columns]") {
  // The same attribute in two elements of one line: the second one's, with the caret under it.
  REQUIRE(message_of(v4("<Repeat num_cycles=\"2\"><Repeat num_cycles=\"x\"><scripted/></Repeat>"
                        "</Repeat>")) ==
          "tree.xml:3:32: error: attribute `num_cycles` must be an integer, got `x`\n"
          "<Repeat num_cycles=\"2\"><Repeat num_cycles=\"x\"><scripted/></Repeat></Repeat>\n" +
              std::string(31, ' ') + "^");
  // An attribute on a continuation line is found there.
  REQUIRE(error_of(v4("<RetryUntilSuccessful\n    num_attempts=\"many\"><scripted/>"
                      "</RetryUntilSuccessful>")) ==
          "tree.xml:4:5: error: attribute `num_attempts` must be an integer, got `many`");
  REQUIRE(error_of("<root BTCPP_format=\"4\" version=\"2\">\n<BehaviorTree ID=\"t\"><scripted/>"
                   "</BehaviorTree></root>") ==
          "tree.xml:1:24: error: unknown attribute `version` on <root> (it takes BTCPP_format and "
          "main_tree_to_execute)");
  // After a byte-order mark, columns count from the first character, as the other readers do.
  REQUIRE(error_of("\xEF\xBB\xBF<root BTCPP_format=\"3\"><BehaviorTree ID=\"t\"><scripted/>"
                   "</BehaviorTree></root>") ==
          "tree.xml:1:7: error: only BehaviorTree.CPP v4 XML is read: <root BTCPP_format=\"4\">, "
          "got BTCPP_format=\"3\"");
}

TEST_CASE("text inside a tree is placed at its first character", "[bt][xml][columns]") {
  REQUIRE(error_of(v4("<Sequence><scripted/>  grab it <scripted/></Sequence>")) ==
          "tree.xml:3:24: error: text inside <Sequence>: a tree holds only elements and "
          "attributes (parameters are attributes)");
  REQUIRE(error_of(v4("<Sequence>\n  <scripted/><![CDATA[x]]>\n</Sequence>")) ==
          "tree.xml:4:14: error: CDATA inside <Sequence>: a tree holds only elements and "
          "attributes (parameters are attributes)");
}
