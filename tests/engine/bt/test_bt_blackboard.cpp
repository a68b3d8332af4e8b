// The blackboard: the BehaviorTree.CPP-style corpus in tests/data/trees/btcpp/bb_*.xml runs (which
// actions ran, with which parameters, and the final status), round trips through both formats,
// and what selfsim cannot run is refused with its line.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/bt/tree_blackboard.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;
using selfsim::testing::TreeBench;
using Log = std::vector<std::string>;

namespace {

const std::string kTrees = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/trees/btcpp/";

// Logs each action with the parameters it was started with (blackboard values resolved) and
// the frame: "3 start scripted frames=2 label=first".
class ParamsObserver : public ActionObserver {
 public:
  void action_started(const ActionNode& node, const ActionContext& context) override {
    log.push_back(std::to_string(context.frame()) + " start " + node.action() + " " +
                  node.resolved_params().to_string());
  }
  void action_ended(const ActionNode& node, const ActionResult& result,
                    const ActionContext& context) override {
    log.push_back(std::to_string(context.frame()) + " end " + label(node) + " " +
                  status_name(result.status));
  }
  void action_halted(const ActionNode& node, const ActionContext& context) override {
    log.push_back(std::to_string(context.frame()) + " halt " + label(node));
  }
  Log log;

 private:
  static std::string label(const ActionNode& node) {
    const ActionParams& params = node.resolved_params();
    return params.has("label") ? params.text("label").value() : node.action();
  }
};

struct Run {
  Status status = Status::kIdle;
  int ticks = 0;
  Log log;
  Tree tree;
};

// Ticks `tree` until it finishes (at most 100 ticks), one frame per tick.
Run run(Tree tree) {
  TreeBench bench;
  ParamsObserver observer;
  bench.context.observer = &observer;
  Run result;
  do {
    result.status = bench.tick(tree);
    ++result.ticks;
  } while (result.status == Status::kRunning && result.ticks < 100);
  result.log = observer.log;
  result.tree = std::move(tree);
  return result;
}

Run run_file(const std::string& name) {
  return run(load_tree(kTrees + name, selfsim::testing::toy_read_options()));
}

std::string key(const Tree& tree, const std::string& name) {
  const auto found = tree.blackboard().entries.find(name);
  return found == tree.blackboard().entries.end() ? "(not set)" : found->second.describe();
}

std::string error_of(const std::string& text) {
  return selfsim::testing::error_line(
      [&] { run(load_tree_xml(text, "tree.xml", selfsim::testing::toy_read_options())); });
}

using selfsim::testing::v4_file;

}  // namespace

TEST_CASE("actions read their ports from keys a Script and SetBlackboard wrote",
          "[bt][blackboard]") {
  const Run result = run_file("bb_ports.xml");
  REQUIRE(result.status == Status::kSuccess);
  // The first runs 2 frames from frame 0; the second starts in the tick the first ends and runs 3.
  REQUIRE(result.log == Log{"0 start scripted frames=2 label=first", "2 end first success",
                            "2 start scripted frames=3 label=first", "5 end first success"});
  REQUIRE(key(result.tree, "copy") == "the text 'first'");
  REQUIRE(key(result.tree, "steps") == "the number 2");
}

TEST_CASE("a SubTree's ports are remapped to keys, to the same key and to literals",
          "[bt][blackboard]") {
  const Run result = run_file("bb_subtree_remap.xml");
  REQUIRE(result.status == Status::kSuccess);  // the last ScriptCondition checks `answer`
  REQUIRE(result.log.front() == "0 start scripted frames=1 label=outer outcome=success");
  REQUIRE(key(result.tree, "answer") == "the text 'done outer'");
  REQUIRE(key(result.tree, "inner") == "(not set)");  // the SubTree's own key
  const auto& subtree = static_cast<const SubTreeNode&>(*result.tree.root().children()[1]);
  REQUIRE(subtree.blackboard().entries.at("inner") == BlackboardValue::number(7));
}

TEST_CASE("_autoremap shares every key but the private ones; a plain SubTree shares none",
          "[bt][blackboard]") {
  const Run result = run_file("bb_autoremap.xml");
  REQUIRE(result.status == Status::kSuccess);
  REQUIRE(result.log == Log{"0 start scripted frames=0 label=4", "0 end 4 success",
                            "0 start scripted frames=0 label=6", "0 end 6 success"});
  REQUIRE(key(result.tree, "count") == "the number 3");  // 100 went to Isolated's own
  REQUIRE(key(result.tree, "_mine") == "the number 10");
}

TEST_CASE("pre- and post-condition scripts run in BehaviorTree.CPP's order", "[bt][blackboard]") {
  const Run result = run_file("bb_conditions.xml");
  REQUIRE(result.status == Status::kSuccess);
  // `skipped`, `forced` and `refused` never start; `long` is halted when `_while` turns false
  // (tries: 2 after `after`, then one more per tick from the KeepRunningUntilFailure).
  REQUIRE(result.log == Log{"0 start scripted frames=1 label=after", "1 end after success",
                            "1 start scripted frames=10 label=long", "3 halt long"});
  REQUIRE(key(result.tree, "log") == "the text 'SFAH'");
  REQUIRE(key(result.tree, "tries") == "the number 4");
  // A Fallback passes over a skipped child to the next, as over a failed one.
  const Run fallback = run(load_tree_xml(
      v4_file("<Fallback><scripted label=\"a\" _skipIf=\"true\"/><scripted label=\"b\" "
              "frames=\"0\"/></Fallback>"),
      "tree.xml", selfsim::testing::toy_read_options()));
  REQUIRE(fallback.status == Status::kSuccess);
  REQUIRE(fallback.log == Log{"0 start scripted frames=0 label=b", "0 end b success"});
}

TEST_CASE("Delay and Timeout count milliseconds in frames; counts come from the blackboard",
          "[bt][blackboard]") {
  REQUIRE(frames_for_milliseconds(100, 1.0 / 30) == 3);
  REQUIRE(frames_for_milliseconds(1000, 1.0 / 30) == 30);
  REQUIRE(frames_for_milliseconds(10, 1.0 / 30) == 1);  // rounded up: never early
  REQUIRE(frames_for_milliseconds(0, 1.0 / 30) == 0);
  const Run result = run_file("bb_decorators.xml");
  REQUIRE(result.status == Status::kSuccess);
  REQUIRE(result.log ==
          Log{"3 start scripted frames=0 label=late", "3 end late success",
              "3 start scripted frames=0 label=again", "3 end again success",
              "3 start scripted frames=0 label=again", "3 end again success",
              "3 start scripted frames=0 label=again", "3 end again success",
              "3 start scripted frames=0 label=fails outcome=failure", "3 end fails failure",
              "3 start scripted frames=0 label=fails outcome=failure", "3 end fails failure",
              "3 start scripted label=guarded", "4 end guarded success",
              "4 start scripted frames=10 label=slow", "7 halt slow",
              "7 start scripted frames=2 label=quick", "9 end quick success"});
}

TEST_CASE("the features together: a counted Repeat over a remapped SubTree with a Retry",
          "[bt][blackboard]") {
  const Run result = run_file("bb_together.xml");
  REQUIRE(result.status == Status::kSuccess);
  REQUIRE(result.log == Log{"0 start scripted frames=1 label=item", "1 end item success",
                            "1 start scripted frames=1 label=item", "2 end item success",
                            "2 start scripted label=last", "3 end last success"});
  REQUIRE(key(result.tree, "done") == "the number 2");
  REQUIRE(key(result.tree, "finished") == "the boolean true");
  REQUIRE(key(result.tree, "attempt") == "(not set)");
}

TEST_CASE("every corpus file reads, writes and reads back the same, in XML and in JSON",
          "[bt][blackboard]") {
  const TreeReadOptions options = selfsim::testing::toy_read_options();
  for (const char* name : {"bb_ports.xml", "bb_subtree_remap.xml", "bb_autoremap.xml",
                           "bb_conditions.xml", "bb_decorators.xml", "bb_together.xml"}) {
    INFO(name);
    const Tree tree = load_tree(kTrees + name, options);
    const std::string json = save_tree_json(tree);
    const std::string xml = save_tree_xml(tree, &selfsim::testing::toy_actions(), "out.xml");
    const Tree from_xml = load_tree_xml(xml, "out.xml", options);
    REQUIRE(save_tree_json(from_xml) == json);
    REQUIRE(save_tree_xml(from_xml, &selfsim::testing::toy_actions(), "out.xml") == xml);
    REQUIRE(save_tree_json(load_tree_json(json, "out.json", options)) == json);
    // And it runs the same from the text it was written as.
    REQUIRE(run(Tree(from_xml)).log == run(Tree(tree)).log);
  }
}

TEST_CASE("the JSON form of blackboard nodes, ports and scripts", "[bt][blackboard]") {
  const Tree tree = load_tree_json(R"({"id": "t", "root": {"type": "Sequence", "children": [
    {"type": "Script", "code": "n := 2"},
    {"type": "Repeat", "cycles": "{n}", "child":
      {"type": "Action", "action": "scripted", "params": {"frames": "0", "label": "{n}"},
       "_post": "n := n"}},
    {"type": "SubTree", "id": "inner", "remap": {"label": "{n}"}, "child":
      {"type": "Delay", "delay_msec": 40, "child":
        {"type": "Action", "action": "scripted", "params": {"label": "{label}"}}}}]}})",
                                   "t.json", selfsim::testing::toy_read_options());
  const Run result = run(Tree(tree));
  REQUIRE(result.status == Status::kSuccess);
  REQUIRE(result.log == Log{"0 start scripted frames=0 label=2", "0 end 2 success",
                            "0 start scripted frames=0 label=2", "0 end 2 success",
                            "2 start scripted label=2", "3 end 2 success"});
  const std::string saved = save_tree_json(tree);
  REQUIRE(saved.find("\"delay_msec\": \"40\"") != std::string::npos);
  REQUIRE(saved.find("\"_post\": \"n := n\"") != std::string::npos);
}

TEST_CASE("a copied tree has its own blackboard", "[bt][blackboard]") {
  Tree tree = load_tree(kTrees + "bb_ports.xml", selfsim::testing::toy_read_options());
  TreeBench bench;
  bench.tick(tree);  // the Script has run: steps is 2
  Tree copy = tree;
  copy.blackboard().entries["steps"] = BlackboardValue::number(9);
  REQUIRE(key(tree, "steps") == "the number 2");
  tree = copy;
  REQUIRE(key(tree, "steps") == "the number 9");
  copy.blackboard().entries.clear();
  REQUIRE(key(tree, "steps") == "the number 9");
}

TEST_CASE("scripts outside the subset are refused at their line when the tree is read",
          "[bt][blackboard]") {
  REQUIRE(
      error_of(v4_file("<Sequence>\n<Script code=\"a := b &amp; 1\"/>\n</Sequence>")) ==
      "tree.xml:4:1: error: the script `code`, column 8: `&` (a bitwise operator) is outside the "
      "script subset (selfsim's script subset: numbers, 'text', true, false, blackboard keys, "
      "( ), ! - * / + - .. < <= > >= == != && || ?: and := = += -= *= /=, statements "
      "separated by ;)");
  REQUIRE(
      error_of(v4_file("<scripted _skipIf=\"x ==\"/>")) ==
      "tree.xml:3:1: error: the script `_skipIf`, column 5: expected a value (a number, 'text', "
      "true, false, a key or `(`), got the end of the script");
  REQUIRE(error_of(v4_file("<Script code=\"0x10 == a\"/>")) ==
          "tree.xml:3:1: error: the script `code`, column 1: the number `0x10` is not a decimal "
          "number (hexadecimal is outside the subset)");
  REQUIRE(error_of(v4_file("<Script code=\"3 := a\"/>")) ==
          "tree.xml:3:1: error: the script `code`, column 3: the left of `:=` must be a blackboard "
          "key");
  // Deep nesting is refused, not a risk to the stack (parsing and running recurse).
  REQUIRE_THROWS_WITH(Script::parse(std::string(300, '(') + "1" + std::string(300, ')')),
                      "the script is nested deeper than 200");
  std::string chain = "1";
  for (int i = 0; i < 300; ++i) chain += " + 1";
  REQUIRE_THROWS_WITH(Script::parse(chain), "the script is nested deeper than 200");
  REQUIRE_THROWS_WITH(Script::parse(std::string(100000, '!') + "true"),
                      "the script is nested deeper than 200");
  REQUIRE(error_of(v4_file("<Delay delay_msec=\"soon\"><scripted/></Delay>")) ==
          "tree.xml:3:1: error: the port `delay_msec` must be whole milliseconds from 0 to "
          "1000000000 or a {blackboard key}, got `soon`");
}

TEST_CASE("a port reading a key nobody set, or a value of the wrong type, fails at its line",
          "[bt][blackboard]") {
  REQUIRE(error_of(v4_file("<Sequence>\n<scripted label=\"{who}\"/>\n</Sequence>")) ==
          "tree.xml:4: error: Action: action `scripted`: the port `label` reads the blackboard key "
          "`who`, which is not set");
  REQUIRE(error_of(v4_file("<Sequence>\n<Script code=\"n := 'many'\"/>\n<scripted "
                           "frames=\"{n}\"/>\n</Sequence>")) ==
          "tree.xml:5: error: Action: action `scripted`: the port `frames` reads the blackboard "
          "key `n` (the text 'many'): expected a number from -1000000 to 1000000, got `many`");
  REQUIRE(error_of(v4_file("<Sequence>\n<Script code=\"n := 3\"/>\n<grab object=\"{n}\" "
                           "hand=\"left\"/>\n</Sequence>")) ==
          "tree.xml:5: error: Action: action `grab`: the port `object` (object) reads the "
          "blackboard key `n`, which holds the number 3, not a name");
  REQUIRE(error_of(v4_file("<Sequence>\n<Script code=\"n := 1\"/>\n<Script code=\"n = n + "
                           "'a'\"/>\n</Sequence>")) ==
          "tree.xml:5: error: Script: the script `code` (n = n + 'a'), column 7: `+` needs "
          "numbers, got the text 'a'");
  REQUIRE(error_of(v4_file("<Script code=\"m = 1\"/>")) ==
          "tree.xml:3: error: Script: the script `code` (m = 1), column 3: the blackboard key `m` "
          "is not set yet; `:=` creates it, `=` only changes it");
  REQUIRE(error_of(v4_file("<Sequence>\n<Script code=\"n := 0\"/>\n<Repeat num_cycles=\"{n}\">"
                           "<scripted/></Repeat>\n<RetryUntilSuccessful num_attempts=\"{n}\">"
                           "<scripted/></RetryUntilSuccessful>\n</Sequence>")) ==
          "tree.xml:6: error: Retry: the port `num_attempts` reads the blackboard key `n`, which "
          "holds the number 0, not an integer from 1 to 1000");
}

TEST_CASE("the script subset evaluates as BehaviorTree.CPP's language does", "[bt][blackboard]") {
  Blackboard board;
  BlackboardScope scope(board, nullptr);
  const auto value = [&](const std::string& text) { return Script::parse(text).run(scope); };
  REQUIRE(value("a := 1 + 2 * 3") == BlackboardValue::number(7));
  REQUIRE(value("a += 1; a") == BlackboardValue::number(8));
  REQUIRE(value("(a - 2) / 4") == BlackboardValue::number(1.5));
  REQUIRE(value("s := 'x' .. a") == BlackboardValue::text("x8"));
  REQUIRE(value("a > 7 && s == 'x8'") == BlackboardValue::boolean(true));
  REQUIRE(value("a < 7 || !(s != 'x8')") == BlackboardValue::boolean(true));
  REQUIRE(value("a == 8 ? 'yes' : 'no'") == BlackboardValue::text("yes"));
  REQUIRE(value("-a") == BlackboardValue::number(-8));
  // A port reads numbers in their shortest exact form, whole ones as integers.
  REQUIRE(value("10").to_text() == "10");
  REQUIRE(value("-0.1 * 3").to_text() == "-0.30000000000000004");
  REQUIRE(value("2 / 8").to_text() == "0.25");
  REQUIRE(value("1e20").to_text() == "1e+20");
  REQUIRE(value("t := '5'; t + 1") == BlackboardValue::number(6));  // a text that is a number
  REQUIRE(value("a = '12'; a") == BlackboardValue::number(12));     // an entry keeps its type
  REQUIRE_THROWS_WITH(value("a = 'twelve'"),
                      "the key `a` holds a number; cannot assign the text 'twelve' to it");
  REQUIRE_THROWS_WITH(value("a / 0"), "division by zero");
  REQUIRE_THROWS_WITH(value("s && true"), "the text 'x8' is not a condition (true or false)");
}
