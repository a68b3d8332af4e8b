// Reading ordinary BehaviorTree.CPP 4 files: no BTCPP_format, port defaults from the model, and
// every element and attribute either used or refused at its line.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_xml.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;
using selfsim::testing::TreeBench;
using Log = std::vector<std::string>;

namespace {
const ActionRegistry& registry() { return selfsim::testing::toy_actions(); }

TreeReadOptions options() { return selfsim::testing::toy_read_options(); }

const std::string kTrees = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/trees/btcpp/";

std::string error_of(const std::string& text) {
  return selfsim::testing::error_line([&] { load_tree_xml(text, "tree.xml", options()); });
}

using selfsim::testing::v4_file;
}  // namespace

TEST_CASE("a BehaviorTree.CPP file without BTCPP_format, with model defaults, loads and runs",
          "[bt][xml][btcpp]") {
  Tree tree = load_tree(kTrees + "defaults_no_format.xml", options());
  TreeBench bench;
  std::vector<Status> statuses;
  for (int i = 0; i < 6 && (statuses.empty() || statuses.back() == Status::kRunning); ++i) {
    statuses.push_back(bench.tick(tree));
  }
  // The model's frames="2" applies to both scripted actions; outcome defaults to success but the
  // first one says failure (forced to success); the SubTree's is inverted twice to success.
  REQUIRE(statuses == std::vector<Status>{Status::kRunning, Status::kRunning, Status::kRunning,
                                          Status::kRunning, Status::kSuccess});
  const auto& first = static_cast<const ActionNode&>(*tree.root().children()[0]->children()[0]);
  REQUIRE(first.params() == ActionParams{{"frames", "2"}, {"outcome", "failure"}});
  const Node& walk = *tree.root().children()[1];
  REQUIRE(walk.name() == "walk a little");
}

TEST_CASE("a port given in the file wins over the model's default", "[bt][xml][btcpp]") {
  const std::string models =
      "<TreeNodesModel><Action ID=\"scripted\"><input_port name=\"label\" default=\"d\"/>"
      "</Action></TreeNodesModel>\n";
  const Tree given =
      load_tree_xml(v4_file("<scripted label=\"mine\"/>", models), "t.xml", options());
  REQUIRE(static_cast<const ActionNode&>(given.root()).params() == ActionParams{{"label", "mine"}});
  const Tree left_out = load_tree_xml(v4_file("<scripted/>", models), "t.xml", options());
  REQUIRE(static_cast<const ActionNode&>(left_out.root()).params() == ActionParams{{"label", "d"}});
  // A default for a port the action does not have is the same error as the port written out.
  REQUIRE(error_of(v4_file("<scripted/>",
                           "<TreeNodesModel><Action ID=\"scripted\"><input_port "
                           "name=\"speed\" default=\"2\"/></Action></TreeNodesModel>\n")) ==
          "tree.xml:3:1: error: action `scripted`: unknown parameter `speed` (this action takes: "
          "frames, outcome, label)");
}

TEST_CASE("what selfsim does not read is refused at its line, never dropped", "[bt][xml][btcpp]") {
  REQUIRE(error_of("<root BTCPP_format=\"4\">\n<include path=\"other.xml\"/>\n<BehaviorTree "
                   "ID=\"t\"><scripted/></BehaviorTree></root>") ==
          "tree.xml:2:10: error: cannot read the included file `other.xml`: no such file");
  // SubTree remapping and _autoremap are read (test_bt_blackboard.cpp); what they cannot be is
  // refused.
  REQUIRE(error_of(v4_file("<SubTree ID=\"u\" _autoremap=\"maybe\"/>",
                           "<BehaviorTree ID=\"u\"><scripted/></BehaviorTree>\n")) ==
          "tree.xml:3:17: error: attribute `_autoremap` must be true or false, got `maybe`");
  REQUIRE(
      error_of(v4_file("<SubTree ID=\"u\" _private=\"{goal}\"/>",
                       "<BehaviorTree ID=\"u\"><scripted/></BehaviorTree>\n")) ==
      "tree.xml:3:1: error: the SubTree port `_private` is not a port name (`_autoremap` is the "
      "only attribute with `_`)");
  REQUIRE(error_of("<root BTCPP_format=\"4\" version=\"2\">\n<BehaviorTree ID=\"t\"><scripted/>"
                   "</BehaviorTree></root>") ==
          "tree.xml:1:24: error: unknown attribute `version` on <root> (it takes BTCPP_format and "
          "main_tree_to_execute)");
  REQUIRE(error_of("<root>\n<BehaviorTree ID=\"t\" _fullpath=\"x\"><scripted/></BehaviorTree>"
                   "</root>") ==
          "tree.xml:2:22: error: unknown attribute `_fullpath` on <BehaviorTree> (it takes ID)");
  REQUIRE(error_of(v4_file("<scripted/>", "<TreeNodesModel/>\n<TreeNodesModel/>\n")) ==
          "tree.xml:6:1: error: a second <TreeNodesModel>");
  REQUIRE(error_of(v4_file("<scripted/>",
                           "<TreeNodesModel>\n<Actoin ID=\"x\"/>\n"
                           "</TreeNodesModel>\n")) ==
          "tree.xml:6:1: error: unknown <Actoin> in <TreeNodesModel> (it holds Action, Condition, "
          "Control, Decorator and SubTree models); did you mean `Action`?");
  REQUIRE(error_of(v4_file("<scripted/>",
                           "<TreeNodesModel>\n<Action ID=\"x\">\n<port "
                           "name=\"a\"/>\n</Action>\n</TreeNodesModel>\n")) ==
          "tree.xml:7:1: error: unknown <port> in a node model (ports are input_port, output_port "
          "and inout_port)");
  REQUIRE(
      error_of(v4_file("<scripted/>",
                       "<TreeNodesModel>\n<Action ID=\"x\">\n<input_port "
                       "name=\"a\" deafult=\"1\"/>\n</Action>\n</TreeNodesModel>\n")) ==
      "tree.xml:7:22: error: unknown attribute `deafult` on <input_port>; did you mean `default`?");
  REQUIRE(error_of(v4_file("<SubTree ID=\"u\"><scripted/></SubTree>",
                           "<BehaviorTree ID=\"u\"><scripted/></BehaviorTree>\n")) ==
          "tree.xml:3:17: error: a <SubTree> has no children");
  REQUIRE(
      error_of("<root BTCPP_format=\"3\"><BehaviorTree ID=\"t\"><scripted/></BehaviorTree>"
               "</root>") ==
      "tree.xml:1:7: error: only BehaviorTree.CPP v4 XML is read: <root BTCPP_format=\"4\">, got "
      "BTCPP_format=\"3\"");
}
