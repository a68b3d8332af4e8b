// BehaviorTree.CPP v4 XML: round trips with the JSON form, ports, SubTrees and placed errors.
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
  return selfsim::testing::error_line([&] { load_tree_xml(text, "tree.xml", options()); });
}

std::string v4(const std::string& body) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"t\">\n" + body +
         "\n</BehaviorTree>\n</root>";
}
}  // namespace

TEST_CASE("BehaviorTree.CPP XML with every node kind exports back to the same text", "[bt][xml]") {
  const std::string text = read_text_file(kTrees + "every_node.xml");
  const Tree tree = load_tree_xml(text, "every_node.xml", options());
  REQUIRE(save_tree_xml(tree) == text);
}

TEST_CASE("the XML and JSON forms of a tree carry the same tree", "[bt][xml]") {
  const Tree from_xml = load_tree(kTrees + "every_node.xml", options());
  REQUIRE(save_tree_json(from_xml) == read_text_file(kTrees + "every_node.json"));
  const Tree from_json = load_tree(kTrees + "every_node.json", options());
  REQUIRE(save_tree_xml(from_json) == read_text_file(kTrees + "every_node.xml"));
}

TEST_CASE("exported XML declares the actions used with their ports", "[bt][xml]") {
  const Tree tree("plan",
                  sequence(action(registry(), "grab", {{"object", "cylinder"}, {"hand", "left"}}),
                           condition("cylinder in robot_goal")));
  const std::string xml = save_tree_xml(tree, &registry());
  REQUIRE_THAT(xml, Catch::Contains("<grab hand=\"left\" object=\"cylinder\"/>"));
  REQUIRE_THAT(xml, Catch::Contains("<TreeNodesModel>"));
  REQUIRE_THAT(
      xml, Catch::Contains("<input_port name=\"object\" type=\"std::string\">object: the object to "
                           "take</input_port>"));
  REQUIRE_THAT(xml, Catch::Contains("<Condition ID=\"Clause\">"));
  REQUIRE_THAT(xml, !Catch::Contains("ID=\"scripted\""));  // only the actions used
  // The model is skipped on reading.
  REQUIRE(save_tree_json(load_tree_xml(xml, "plan.xml", options())) == save_tree_json(tree));
}

TEST_CASE("the compact action form and SubTrees are read", "[bt][xml]") {
  const std::string text = R"(<root BTCPP_format="4" main_tree_to_execute="main">
  <BehaviorTree ID="main">
    <Sequence>
      <grab object="football" hand="right"/>
      <SubTree ID="finish"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="finish">
    <Action ID="scripted" label="place"/>
  </BehaviorTree>
</root>)";
  const Tree tree = load_tree_xml(text, "t.xml", options());
  REQUIRE(tree.id() == "main");
  // A SubTree is a node over a copy of its BehaviorTree's body (it has a blackboard of its own).
  const Node& second = *tree.root().children()[1];
  REQUIRE(second.kind() == NodeKind::kSubTree);
  const Node& body = *second.children()[0];
  REQUIRE(body.kind() == NodeKind::kAction);
  REQUIRE(static_cast<const ActionNode&>(body).action() == "scripted");
  REQUIRE(static_cast<const ActionNode&>(*tree.root().children()[0]).params() ==
          ActionParams{{"hand", "right"}, {"object", "football"}});
}

TEST_CASE("an XML tree with bytes that are not UTF-8 is refused at the first of them",
          "[bt][xml]") {
  // Names reach JSON output (saved trees, traces), which must be UTF-8.
  REQUIRE(error_of(v4("<Action ID=\"wait\" name=\"x\x99\" seconds=\"1\"/>")) ==
          "tree.xml:3:26: error: the text is not UTF-8 (byte 0x99)");
}

TEST_CASE("a chain of SubTrees deeper than the tree limit is refused, not a stack overflow",
          "[bt][xml]") {
  // Each BehaviorTree is shallow, so tinyxml2's own nesting limit never applies; inlined, the
  // chain nests one Inverter per tree.
  std::string text = "<root BTCPP_format=\"4\" main_tree_to_execute=\"t0\">\n";
  for (int i = 0; i < 300; ++i) {
    text += "<BehaviorTree ID=\"t" + std::to_string(i) + "\"><Inverter><SubTree ID=\"t" +
            std::to_string(i + 1) + "\"/></Inverter></BehaviorTree>\n";
  }
  text += "<BehaviorTree ID=\"t300\"><Sequence/></BehaviorTree>\n</root>";
  REQUIRE_THAT(error_of(text),
               Catch::EndsWith("error: the tree is nested deeper than 200 nodes once its SubTrees "
                               "are inlined"));
}

TEST_CASE("XML integers are read strictly and Retry attempts are bounded", "[bt][xml]") {
  const auto retry = [](const std::string& attempts) {
    return error_of(v4("<RetryUntilSuccessful num_attempts=\"" + attempts +
                       "\"><Sequence/></RetryUntilSuccessful>"));
  };
  // tinyxml2's own query would read 1.5 as 1 and wrap 4294967297 to 1.
  REQUIRE(retry("1.5") ==
          "tree.xml:3:23: error: attribute `num_attempts` must be an integer, got `1.5`");
  REQUIRE(retry("4294967297") ==
          "tree.xml:3:23: error: attribute `num_attempts` must be an integer, got `4294967297`");
  REQUIRE(
      retry("1001") ==
      "tree.xml:3:1: error: num_attempts must be from 1 to 1000 (no endless retries), got 1001");
  REQUIRE(retry("1000") == "(no error)");
}

TEST_CASE("bad XML trees get errors with the line and column", "[bt][xml]") {
  REQUIRE_THAT(error_of("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"t\">\n<Sequence>\n</root>"),
               Catch::StartsWith("tree.xml:") && Catch::Contains("malformed XML"));
  REQUIRE(
      error_of(
          "<root BTCPP_format=\"3\"><BehaviorTree ID=\"t\"><Sequence/></BehaviorTree></root>") ==
      "tree.xml:1:7: error: only BehaviorTree.CPP v4 XML is read: <root BTCPP_format=\"4\">, got "
      "BTCPP_format=\"3\"");
  REQUIRE(error_of(v4("<Sequense/>")) ==
          "tree.xml:3:1: error: unknown node <Sequense> (selfsim reads Sequence, Fallback, "
          "ReactiveSequence, Parallel, Inverter, RetryUntilSuccessful, AlwaysSuccess, "
          "AlwaysFailure, ForceSuccess, ForceFailure, SequenceWithMemory, SequenceStar, "
          "ReactiveFallback, IfThenElse, WhileDoElse, Repeat, KeepRunningUntilFailure, Sleep, "
          "Script, ScriptCondition, SetBlackboard, Precondition, Delay, Timeout, SubTree, "
          "Condition, Action and registered actions); did you mean `Sequence`?");
  REQUIRE(error_of(v4("<Action ID=\"grab\" object=\"cylinder\" hnd=\"left\"/>")) ==
          "tree.xml:3:1: error: action `grab`: unknown parameter `hnd` (this action takes: object, "
          "hand); did you mean `hand`?");
  // A blackboard reference is kept as written and read when the action starts
  // (test_bt_blackboard.cpp); a literal is still checked when the tree is read.
  REQUIRE(error_of(v4("<Action ID=\"grab\" object=\"{target}\" hand=\"left\"/>")) == "(no error)");
  REQUIRE(error_of(v4("<Inverter>\n<Condition ID=\"Clause\" clause=\"a in b\"/>\n<Condition "
                      "ID=\"Clause\" clause=\"b in c\"/>\n</Inverter>")) ==
          "tree.xml:3:1: error: <Inverter> needs exactly one child, has 2");
  REQUIRE(error_of(v4(
              "<RetryUntilSuccessful num_attempts=\"many\"><Sequence/></RetryUntilSuccessful>")) ==
          "tree.xml:3:23: error: attribute `num_attempts` must be an integer, got `many`");
  REQUIRE(error_of(v4("<Condition ID=\"IsDoorOpen\"/>")) ==
          "tree.xml:3:1: error: unknown condition `IsDoorOpen`; selfsim conditions are <Condition "
          "ID=\"Clause\" clause=\"...\"/>");
  REQUIRE(error_of(v4("<SubTree ID=\"t\"/>")) ==
          "tree.xml:3:1: error: SubTree `t` includes itself");
  REQUIRE(error_of("<root BTCPP_format=\"4\" main_tree_to_execute=\"mainn\"><BehaviorTree "
                   "ID=\"main\"><Sequence/></BehaviorTree></root>") ==
          "tree.xml:1:24: error: main_tree_to_execute names `mainn`, which is not a BehaviorTree "
          "here; did you mean `main`?");
}

TEST_CASE("SubTrees that multiply into a huge tree are refused", "[bt][xml]") {
  std::string text = "<root BTCPP_format=\"4\" main_tree_to_execute=\"t0\">\n";
  for (int i = 0; i < 20; ++i) {
    const std::string next = "t" + std::to_string(i + 1);
    text += "<BehaviorTree ID=\"t" + std::to_string(i) + "\"><Sequence><SubTree ID=\"" + next +
            "\"/><SubTree ID=\"" + next + "\"/></Sequence></BehaviorTree>\n";
  }
  text += "<BehaviorTree ID=\"t20\"><Sequence/></BehaviorTree>\n</root>";
  REQUIRE_THAT(error_of(text), Catch::Contains("more than 100000 nodes"));
}

TEST_CASE("an XML tree of as many nodes as the cap reads; one more is refused at its line",
          "[bt][xml]") {
  // The same cap as the JSON reader's, one node a line: the node past it is on line 100,003.
  const auto wide = [](int count) {
    std::string body = "<Sequence>\n";
    for (int i = 0; i < count; ++i) body += "<scripted/>\n";
    return v4(body + "</Sequence>");
  };
  const Tree full = load_tree_xml(wide(kMaxTreeNodes - 1), "tree.xml", options());
  REQUIRE(full.root().children().size() == static_cast<std::size_t>(kMaxTreeNodes - 1));
  REQUIRE(error_of(wide(kMaxTreeNodes)) ==
          "tree.xml:100003:1: error: the tree has more than 100000 nodes once its SubTrees are "
          "inlined");
}

TEST_CASE("text and CDATA inside a tree are refused at their line, not dropped", "[bt][xml]") {
  REQUIRE(error_of(v4("<Sequence>\n  grab the cylinder\n  <scripted/>\n</Sequence>")) ==
          "tree.xml:4:3: error: text inside <Sequence>: a tree holds only elements and attributes "
          "(parameters are attributes)");
  REQUIRE(
      error_of(v4("<scripted><![CDATA[frames=3]]></scripted>")) ==
      "tree.xml:3:11: error: CDATA inside <scripted>: a tree holds only elements and attributes "
      "(parameters are attributes)");
  REQUIRE(error_of("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"t\">\nhello <scripted/>\n"
                   "</BehaviorTree>\n</root>") ==
          "tree.xml:3:1: error: text inside <BehaviorTree>: a tree holds only elements and "
          "attributes (parameters are attributes)");
  REQUIRE(error_of("<root BTCPP_format=\"4\">\nstray words\n<BehaviorTree ID=\"t\"><scripted/>"
                   "</BehaviorTree>\n</root>") ==
          "tree.xml:2:1: error: text inside <root>: a tree holds only elements and attributes "
          "(parameters are attributes)");
  // White space between elements is layout, not text.
  REQUIRE(error_of(v4("<Sequence>\n\t <scripted/>\r\n</Sequence>")) == "(no error)");
}
