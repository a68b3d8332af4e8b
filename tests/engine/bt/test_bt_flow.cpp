// SequenceWithMemory, ReactiveFallback, IfThenElse, WhileDoElse, Repeat and
// KeepRunningUntilFailure: ticks as BehaviorTree.CPP 4 runs them, both file forms, the work bound.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/bt/tree_flow.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;
using selfsim::testing::TreeBench;
using Log = std::vector<std::string>;

namespace {
const ActionRegistry& registry() { return selfsim::testing::toy_actions(); }

TreeReadOptions options() { return selfsim::testing::toy_read_options(); }

std::unique_ptr<Node> step(const std::string& label, int frames,
                           const std::string& outcome = "success") {
  return action(registry(), "scripted",
                {{"label", label}, {"frames", std::to_string(frames)}, {"outcome", outcome}});
}

std::unique_ptr<Node> answer(bool success) { return std::make_unique<Constant>(success); }

std::vector<std::unique_ptr<Node>> list(std::unique_ptr<Node> a, std::unique_ptr<Node> b,
                                        std::unique_ptr<Node> c = nullptr) {
  std::vector<std::unique_ptr<Node>> out;
  out.push_back(std::move(a));
  out.push_back(std::move(b));
  if (c) out.push_back(std::move(c));
  return out;
}
}  // namespace

TEST_CASE("a SequenceWithMemory starts again at the child that failed", "[bt][flow]") {
  TreeBench bench;
  Tree tree("t", std::make_unique<SequenceWithMemory>(list(step("a", 0), step("b", 0, "failure"))));
  REQUIRE(bench.tick(tree) == Status::kFailure);
  REQUIRE(bench.tick(tree) == Status::kFailure);
  // `a` ran once: the second tick began at `b`.
  REQUIRE(bench.observer.log ==
          Log{"start a", "end a success", "start b", "end b failure", "start b", "end b failure"});
  TreeBench plain_bench;
  Tree plain("t", sequence(step("a", 0), step("b", 0, "failure")));
  plain_bench.tick(plain);
  plain_bench.tick(plain);
  REQUIRE(plain_bench.observer.log.size() == 8);  // a plain Sequence starts over at `a`
}

TEST_CASE("a ReactiveFallback halts the running child when an earlier one succeeds", "[bt][flow]") {
  TreeBench bench;
  const std::string clause = "cylinder in robot_goal";
  Tree tree("t", std::make_unique<ReactiveFallback>(list(condition(clause), step("fetch", 10))));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.tick(tree) == Status::kRunning);
  bench.conditions.truth[clause] = true;  // someone else put it there
  REQUIRE(bench.tick(tree) == Status::kSuccess);
  REQUIRE(bench.observer.log == Log{"start fetch", "halt fetch"});
  REQUIRE(bench.conditions.evaluations == 3);  // checked on every tick
}

TEST_CASE("IfThenElse takes the branch its condition chose and keeps it while it runs",
          "[bt][flow]") {
  TreeBench bench;
  Tree then_branch("t", std::make_unique<IfThenElse>(
                            list(answer(true), step("then", 1), step("else", 0)), false));
  REQUIRE(bench.tick(then_branch) == Status::kRunning);
  REQUIRE(bench.tick(then_branch) == Status::kSuccess);
  Tree else_branch("t", std::make_unique<IfThenElse>(
                            list(answer(false), step("then", 0), step("else", 0)), false));
  REQUIRE(bench.tick(else_branch) == Status::kSuccess);
  REQUIRE(bench.observer.log ==
          Log{"start then", "end then success", "start else", "end else success"});
  Tree no_else("t", std::make_unique<IfThenElse>(list(answer(false), step("then", 0)), false));
  REQUIRE(bench.tick(no_else) == Status::kFailure);
  REQUIRE_THROWS_AS(IfThenElse(list(answer(true), nullptr), false), std::invalid_argument);
}

TEST_CASE("WhileDoElse re-checks its condition every tick and halts the branch left",
          "[bt][flow]") {
  TreeBench bench;
  const std::string clause = "human sees cylinder";
  bench.conditions.truth[clause] = true;
  Tree tree("t", std::make_unique<IfThenElse>(
                     list(condition(clause), step("do", 5), step("else", 5)), true));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  bench.conditions.truth[clause] = false;
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.observer.log == Log{"start do", "halt do", "start else"});
  // IfThenElse keeps the branch chosen at the start, whatever the condition does later.
  TreeBench kept;
  kept.conditions.truth[clause] = true;
  Tree if_then("t", std::make_unique<IfThenElse>(
                        list(condition(clause), step("do", 1), step("else", 0)), false));
  REQUIRE(kept.tick(if_then) == Status::kRunning);
  kept.conditions.truth[clause] = false;
  REQUIRE(kept.tick(if_then) == Status::kSuccess);
  REQUIRE(kept.observer.log == Log{"start do", "end do success"});
  REQUIRE(kept.conditions.evaluations == 1);
}

TEST_CASE("Repeat runs its child the number of cycles and fails at the first failure",
          "[bt][flow]") {
  TreeBench bench;
  Tree three("t", std::make_unique<Repeat>(step("r", 0), 3));
  REQUIRE(bench.tick(three) == Status::kSuccess);  // instant child: all cycles in one tick
  REQUIRE(bench.observer.log.size() == 6);
  TreeBench slow;
  Tree framed("t", std::make_unique<Repeat>(step("r", 1), 2));
  std::vector<Status> statuses;
  for (int i = 0; i < 3; ++i) statuses.push_back(slow.tick(framed));
  // The second cycle starts in the tick the first ends, as in a Sequence.
  REQUIRE(statuses == std::vector<Status>{Status::kRunning, Status::kRunning, Status::kSuccess});
  TreeBench failing;
  Tree fails("t", std::make_unique<Repeat>(step("r", 0, "failure"), 3));
  REQUIRE(failing.tick(fails) == Status::kFailure);
  REQUIRE(fails.failure_reason() == "scripted: scripted failure (in cycle 1)");
}

TEST_CASE("a Repeat for ever over an instant child is cut by the tick's work bound", "[bt][flow]") {
  TreeBench bench;
  Tree forever("t", std::make_unique<Repeat>(answer(true), -1));
  REQUIRE(bench.tick(forever) == Status::kFailure);
  REQUIRE(forever.over_work_limit());
  REQUIRE(forever.work_limit_node() == "/root/child");
}

TEST_CASE("KeepRunningUntilFailure runs its child again after each success", "[bt][flow]") {
  TreeBench bench;
  Tree tree("t", std::make_unique<KeepRunningUntilFailure>(step("k", 0)));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.observer.log == Log{"start k", "end k success", "start k", "end k success"});
  Tree failing("t", std::make_unique<KeepRunningUntilFailure>(step("k", 0, "failure")));
  REQUIRE(bench.tick(failing) == Status::kFailure);
}

TEST_CASE("the flow nodes read from both forms, save back the same, and are placed when wrong",
          "[bt][flow][xml][json]") {
  const std::string text =
      read_text_file(std::string(SELFSIM_SOURCE_DIR) + "/tests/data/trees/btcpp/flow.xml");
  const Tree tree = load_tree_xml(text, "flow.xml", options());
  const std::string json = save_tree_json(tree);
  REQUIRE(save_tree_json(load_tree_json(json, "flow.json", options())) == json);
  const std::string xml = save_tree_xml(tree, &registry());
  REQUIRE(save_tree_xml(load_tree_xml(xml, "again.xml", options()), &registry()) == xml);
  REQUIRE_THAT(json,
               Catch::Contains("\"type\": \"Repeat\",\n") && Catch::Contains("\"cycles\": 2,"));
  REQUIRE_THAT(xml, Catch::Contains("<Repeat num_cycles=\"2\">"));
  TreeBench bench;
  Tree run = tree;
  Status status = Status::kRunning;
  for (int i = 0; i < 40 && status == Status::kRunning; ++i) status = bench.tick(run);
  REQUIRE(status == Status::kSuccess);

  const auto xml_error = [](const std::string& body) {
    return selfsim::testing::error_line([&] {
      load_tree_xml("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"t\">\n" + body +
                        "\n</BehaviorTree>\n</root>",
                    "t.xml", options());
    });
  };
  REQUIRE(xml_error("<IfThenElse><AlwaysSuccess/></IfThenElse>") ==
          "t.xml:3:1: error: <IfThenElse> needs 2 or 3 children (condition, then, else), has 1");
  REQUIRE(xml_error("<Repeat><AlwaysSuccess/></Repeat>") ==
          "t.xml:3:1: error: <Repeat> needs num_cycles");
  REQUIRE(xml_error("<Repeat num_cycles=\"-2\"><AlwaysSuccess/></Repeat>") ==
          "t.xml:3:1: error: num_cycles must be -1 (for ever) or from 0 to 1000, got -2");
  REQUIRE(xml_error("<KeepRunningUntilFailure/>") ==
          "t.xml:3:1: error: <KeepRunningUntilFailure> needs exactly one child, has 0");
  const auto json_error = [](const std::string& root) {
    try {
      load_tree_json("{\"root\": " + root + "}", "t.json", options());
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  REQUIRE(json_error(R"({"type": "WhileDoElse", "children": []})") ==
          "t.json: error: at /root/children: a WhileDoElse needs 2 or 3 children (condition, "
          "then, else), has 0");
  REQUIRE(
      json_error(R"({"type": "Repeat", "cycles": 1001, "child": {"type": "AlwaysSuccess"}})") ==
      "t.json: error: at /root/cycles: cycles must be -1 (for ever) or from 0 to 1000, got 1001");
}
