// BehaviorTree.CPP 4.x export: compact forms, names refused before writing, typed models, and the
// nodes with a fixed answer that stand for empty control nodes.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;
using selfsim::testing::TreeBench;

namespace {
const ActionRegistry& registry() { return selfsim::testing::toy_actions(); }

TreeReadOptions options() { return selfsim::testing::toy_read_options(); }

std::unique_ptr<Node> grab() {
  return action(registry(), "grab", {{"object", "cylinder"}, {"hand", "left"}});
}

// What save_tree_xml says of `tree`, or "(written)".
std::string export_error(const Tree& tree, const ActionRegistry* with = &registry()) {
  try {
    save_tree_xml(tree, with, "plan.xml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "(written)";
}

const std::string kRefused = "plan.xml: error: at ";
const std::string kWhy =
    ": cannot write the tree as BehaviorTree.CPP 4 XML, which would refuse it: ";

// A fixed-duration action with typed ports, one with a default.
class Pause : public ClonableAction<Pause> {
 public:
  static PortList ports() {
    PortSpec mood = optional_port("mood", PortType::kText, "how it waits");
    mood.default_value = "calm";
    return {port("seconds", PortType::kSeconds, "how long"),
            optional_port("seed", PortType::kSeed, "a seed"), mood};
  }
  Applicability applicable(const ActionQuery&) const override { return Applicability::yes(); }
  void valid_parameters(const ActionQuery&, const ParameterVisitor&) const override {}
  ActionResult start(ActionContext&, const ActionParams&) override {
    return ActionResult::success();
  }
  ActionResult tick(ActionContext&) override { return ActionResult::success(); }
};
}  // namespace

TEST_CASE("actions and conditions are written as compact elements a reactive node accepts",
          "[bt][xml][export]") {
  const Tree tree("plan", reactive_sequence(condition("human not-sees cylinder"), grab()));
  const std::string xml = save_tree_xml(tree, &registry());
  REQUIRE_THAT(xml, Catch::Contains("<ReactiveSequence>\n"
                                    "            <Clause clause=\"human not-sees cylinder\"/>\n"
                                    "            <grab hand=\"left\" object=\"cylinder\"/>\n"
                                    "        </ReactiveSequence>"));
  REQUIRE_THAT(xml, !Catch::Contains("<Action ID=\"grab\" hand"));
  REQUIRE_THAT(xml, Catch::Contains("<root BTCPP_format=\"4\" main_tree_to_execute=\"plan\">"));
}

TEST_CASE("a tree BehaviorTree.CPP would refuse is refused before anything is written",
          "[bt][xml][export]") {
  REQUIRE(export_error(Tree()) ==
          kRefused + "/root" + kWhy +
              "the tree is empty (a BehaviorTree has exactly one root node)");
  REQUIRE(export_error(Tree("my plan", grab())) ==
          kRefused + "/id" + kWhy +
              "the tree id `my plan` is not a valid BehaviorTree ID: it holds a space");
  REQUIRE(export_error(Tree("Root", grab())) ==
          kRefused + "/id" + kWhy +
              "the tree id `Root` is not a valid BehaviorTree ID: `Root` "
              "is reserved");
  REQUIRE(export_error(Tree("plan.v2", grab())) ==
          kRefused + "/id" + kWhy +
              "the tree id `plan.v2` is not a valid BehaviorTree ID: it holds the character `.`");
  // The name of a node type: an action the program registers, the clause condition, a built-in.
  for (const char* id : {"scripted", "Clause", "Sequence", "RetryUntilSuccessful"}) {
    INFO(id);
    REQUIRE(export_error(Tree(id, grab())) ==
            kRefused + "/id" + kWhy + "the tree id `" + id +
                "` is the name of a node type (a BehaviorTree ID may not be one)");
  }
  // An action type that is not a node name, or is a built-in's, named at its node.
  ActionRegistry odd;
  odd.add<Pause>("wait.long");
  odd.add<Pause>("Delay");
  const Tree dotted("plan", sequence(action(odd, "Delay", {{"seconds", "1"}})));
  REQUIRE(export_error(dotted, &odd) ==
          kRefused + "/root/children/0/action" + kWhy +
              "the action type `Delay` is the name of a BehaviorTree.CPP node or of the `Clause` "
              "condition");
  const Tree bad_name("plan", inverter(action(odd, "wait.long", {{"seconds", "1"}})));
  REQUIRE(export_error(bad_name, &odd) ==
          kRefused + "/root/child/action" + kWhy +
              "the action type `wait.long` is not a valid node type name: it holds the character "
              "`.`");
  REQUIRE(export_error(Tree("plan", grab())) == "(written)");
}

TEST_CASE("the model declares typed ports with their defaults", "[bt][xml][export]") {
  ActionRegistry with_pause;
  with_pause.add<Pause>("pause");
  const std::string xml =
      save_tree_xml(Tree("t", action(with_pause, "pause", {{"seconds", "2"}})), &with_pause);
  REQUIRE_THAT(xml, Catch::Contains("<Action ID=\"pause\">\n"
                                    "            <input_port name=\"seconds\" type=\"double\">"
                                    "seconds: how long</input_port>\n"
                                    "            <input_port name=\"seed\" type=\"unsigned long\">"
                                    "seed, optional: a seed</input_port>\n"
                                    "            <input_port name=\"mood\" type=\"std::string\" "
                                    "default=\"calm\">text, optional: how it waits</input_port>\n"
                                    "        </Action>"));
}

TEST_CASE("empty control nodes are written as the node that answers the same",
          "[bt][xml][export]") {
  // BehaviorTree.CPP refuses a control node without children.
  const Tree tree("plan", sequence(std::make_unique<Sequence>(nodes()),
                                   inverter(std::make_unique<Fallback>(nodes()))));
  const std::string xml = save_tree_xml(tree, &registry());
  REQUIRE_THAT(xml, Catch::Contains("<AlwaysSuccess/>") && Catch::Contains("<AlwaysFailure/>"));
  REQUIRE_THAT(xml, !Catch::Contains("<Sequence/>") && !Catch::Contains("<Fallback/>"));
  Tree read = load_tree_xml(xml, "plan.xml", options());
  REQUIRE(save_tree_xml(read, &registry()) == xml);
  TreeBench bench;
  Tree original = tree;
  REQUIRE(bench.tick(original) == Status::kSuccess);
  REQUIRE(bench.tick(read) == Status::kSuccess);
}

TEST_CASE("AlwaysSuccess, AlwaysFailure, ForceSuccess and ForceFailure answer as named",
          "[bt][export]") {
  TreeBench bench;
  Tree always_failure("t", std::make_unique<Constant>(false));
  REQUIRE(bench.tick(always_failure) == Status::kFailure);
  Tree forced("t", std::make_unique<Force>(std::make_unique<Constant>(false), true));
  REQUIRE(bench.tick(forced) == Status::kSuccess);
  Tree refused("t", std::make_unique<Force>(std::make_unique<Constant>(true), false));
  REQUIRE(bench.tick(refused) == Status::kFailure);
  REQUIRE(refused.failure_reason() == "ForceFailure: its child succeeded");
  // Running passes through: the scripted action runs two ticks, then fails; forced to success.
  Tree running(
      "t", std::make_unique<Force>(
               action(registry(), "scripted", {{"frames", "2"}, {"outcome", "failure"}}), true));
  REQUIRE(bench.tick(running) == Status::kRunning);
  REQUIRE(bench.tick(running) == Status::kRunning);
  REQUIRE(bench.tick(running) == Status::kSuccess);
}

TEST_CASE("the new nodes read from both forms and are refused with their place when misused",
          "[bt][json][xml][export]") {
  const std::string json =
      R"({"id": "t", "root": {"type": "ForceFailure", "child": {"type": "AlwaysSuccess"}}})";
  const Tree from_json = load_tree_json(json, "t.json", options());
  REQUIRE(from_json.root().kind() == NodeKind::kForceFailure);
  REQUIRE(save_tree_json(load_tree_xml(save_tree_xml(from_json), "t.xml", options())) ==
          save_tree_json(from_json));
  const auto json_error = [](const std::string& text) {
    try {
      load_tree_json(text, "t.json", options());
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  REQUIRE_THAT(
      json_error(R"({"root": {"type": "AlwaysSuccess", "child": {"type": "AlwaysSuccess"}}})"),
      Catch::StartsWith("t.json: error: at /root/child: unknown key `child` in an AlwaysSuccess "
                        "(allowed: type, name)"));
  const auto xml_error = [](const std::string& body) {
    return selfsim::testing::error_line([&] {
      load_tree_xml("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"t\">\n" + body +
                        "\n</BehaviorTree>\n</root>",
                    "t.xml", options());
    });
  };
  REQUIRE(xml_error("<AlwaysFailure>\n<AlwaysSuccess/>\n</AlwaysFailure>") ==
          "t.xml:4:1: error: <AlwaysFailure> has no children");
  REQUIRE(xml_error("<ForceSuccess/>") ==
          "t.xml:3:1: error: <ForceSuccess> needs exactly one child, has 0");
  REQUIRE(xml_error("<ForceSuccess count=\"2\"><AlwaysSuccess/></ForceSuccess>") ==
          "t.xml:3:15: error: unknown attribute `count` on <ForceSuccess>");
}
