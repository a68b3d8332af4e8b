// Tick semantics of behaviour-tree nodes, node by node, with scripted fake actions.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/bt/tree.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;
using selfsim::testing::TreeBench;
using Log = std::vector<std::string>;

namespace {
const ActionRegistry& registry() { return selfsim::testing::toy_actions(); }

// A scripted action labelled `label` running `frames` ticks after its start, then `outcome`.
std::unique_ptr<Node> step(const std::string& label, int frames,
                           const std::string& outcome = "success") {
  return action(registry(), "scripted",
                {{"label", label}, {"frames", std::to_string(frames)}, {"outcome", outcome}});
}
}  // namespace

TEST_CASE("a sequence starts the next action in the tick its predecessor ends", "[bt]") {
  TreeBench bench;
  Tree tree("main", sequence(step("a", 2), step("b", 2)));
  std::vector<Status> statuses;
  for (int i = 0; i < 5; ++i) statuses.push_back(bench.tick(tree));
  REQUIRE(statuses == std::vector<Status>{Status::kRunning, Status::kRunning, Status::kRunning,
                                          Status::kRunning, Status::kSuccess});
  REQUIRE(bench.observer.log == Log{"start a", "end a success", "start b", "end b success"});
}

TEST_CASE("a sequence fails at the first failing child and skips the rest", "[bt]") {
  TreeBench bench;
  Tree tree("main", sequence(step("a", 0), step("b", 1, "failure"), step("c", 0)));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.tick(tree) == Status::kFailure);
  REQUIRE(tree.failure_reason() == "scripted: scripted failure");
  REQUIRE(bench.observer.log == Log{"start a", "end a success", "start b", "end b failure"});
}

TEST_CASE("a sequence resumes at its running child without re-ticking earlier ones", "[bt]") {
  TreeBench bench;
  bench.conditions.truth["door in hall"] = true;
  Tree tree("main", sequence(condition("door in hall"), step("walk", 3)));
  bench.tick(tree);
  bench.conditions.truth["door in hall"] = false;  // not looked at again while walking
  while (bench.tick(tree) == Status::kRunning) {
  }
  REQUIRE(tree.status() == Status::kSuccess);
  REQUIRE(bench.conditions.evaluations == 1);
}

TEST_CASE("a fallback tries alternatives until one succeeds", "[bt]") {
  TreeBench bench;
  Tree tree("main", fallback(step("a", 1, "failure"), step("b", 0), step("c", 0)));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.tick(tree) == Status::kSuccess);
  REQUIRE(bench.observer.log == Log{"start a", "end a failure", "start b", "end b success"});
  TreeBench empty_bench;
  Tree empty("main", fallback());
  REQUIRE(empty_bench.tick(empty) == Status::kFailure);
}

TEST_CASE("a reactive sequence halts the running action when an earlier condition fails", "[bt]") {
  TreeBench bench;
  bench.conditions.truth["human not-sees robot carries cylinder"] = true;
  Tree tree("main", reactive_sequence(condition("human not-sees robot carries cylinder"),
                                      step("carry", 10)));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.tick(tree) == Status::kRunning);
  bench.conditions.truth["human not-sees robot carries cylinder"] = false;
  REQUIRE(bench.tick(tree) == Status::kFailure);
  REQUIRE(bench.observer.log == Log{"start carry", "halt carry"});
  REQUIRE(tree.running_actions().empty());
  REQUIRE(bench.conditions.evaluations == 3);  // checked on every tick
}

TEST_CASE("a parallel succeeds at its success threshold and halts the rest", "[bt]") {
  TreeBench bench;
  std::vector<std::unique_ptr<Node>> children =
      nodes(step("quick", 1), step("medium", 2), step("slow", 5));
  Tree tree("main", parallel(std::move(children), 2, 1));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(tree.running_actions().size() == 3);
  REQUIRE(bench.tick(tree) == Status::kRunning);  // quick done, others still running
  REQUIRE(tree.running_actions().size() == 2);
  REQUIRE(bench.tick(tree) == Status::kSuccess);  // medium done: 2 of 3
  REQUIRE(bench.observer.log == Log{"start quick", "start medium", "start slow",
                                    "end quick success", "end medium success", "halt slow"});
}

TEST_CASE("a parallel fails at its failure threshold, and when success is out of reach", "[bt]") {
  TreeBench bench;
  Tree tree("main", parallel(nodes(step("ok", 3), step("bad", 1, "failure"))));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.tick(tree) == Status::kFailure);
  REQUIRE(bench.observer.log.back() == "halt ok");
  // All must succeed (-1) but two may fail: one failure already makes success impossible.
  TreeBench second;
  Tree lenient("main", parallel(nodes(step("ok", 3), step("bad", 1, "failure")), -1, 2));
  second.tick(lenient);
  REQUIRE(second.tick(lenient) == Status::kFailure);
  REQUIRE_THROWS_AS(parallel(nodes(step("a", 1)), 2, 1), std::invalid_argument);
}

TEST_CASE("an inverter swaps success and failure and passes running through", "[bt]") {
  TreeBench bench;
  Tree tree("main", inverter(step("a", 1)));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.tick(tree) == Status::kFailure);
  Tree negated("main", inverter(condition("unicorn in robot_goal")));
  REQUIRE(bench.tick(negated) == Status::kSuccess);
}

TEST_CASE("a retry reruns a failing child up to its attempts", "[bt]") {
  TreeBench bench;
  Tree tree("main", retry(step("flaky", 0, "failure"), 3));
  REQUIRE(bench.tick(tree) == Status::kFailure);  // instant failures retried in the same tick
  REQUIRE(bench.observer.log.size() == 6);
  REQUIRE(tree.failure_reason() == "scripted: scripted failure (after 3 attempts)");
  // A condition that comes to hold stops the retrying.
  TreeBench later;
  Tree waiting("main", retry(sequence(step("look", 1), condition("key in drawer")), 5));
  later.tick(waiting);
  later.tick(waiting);  // look ends, found fails, look restarts
  later.conditions.truth["key in drawer"] = true;
  REQUIRE(later.tick(waiting) == Status::kSuccess);
  REQUIRE(later.conditions.evaluations == 2);
  REQUIRE_THROWS_AS(retry(step("a", 1), 0), std::invalid_argument);
}

TEST_CASE("nested retries over an instant failure are cut at the work limit of one tick", "[bt]") {
  // 1000^3 attempts in one tick before the limit: hours of work, whatever the frame limit.
  TreeBench bench;
  bench.context.observer = nullptr;
  Tree tree("main", retry(retry(retry(step("flaky", 0, "failure"), 1000), 1000), 1000));
  REQUIRE(bench.tick(tree) == Status::kFailure);
  REQUIRE(bench.context.work == kMaxTickWork + 1);
  REQUIRE(tree.over_work_limit());
  REQUIRE(tree.status() == Status::kFailure);
  REQUIRE(tree.failure_reason().find("one tick did more than 1000000 node ticks and halts") !=
          std::string::npos);
  REQUIRE(tree.failure_reason().find("/root/child/child") != std::string::npos);
  REQUIRE(tree.work_limit_node().rfind("/root/child/child", 0) == 0);
  REQUIRE(tree.running_actions().empty());
  // A finished tree stays failed; halting it makes it new again.
  REQUIRE(bench.tick(tree) == Status::kFailure);
  tree.halt(bench.context);
  REQUIRE_FALSE(tree.over_work_limit());
  REQUIRE(tree.status() == Status::kIdle);
}

TEST_CASE("a tick that needs exactly the work limit runs whole; one less cuts it", "[bt]") {
  TreeBench measure;
  Tree tree("main", sequence(retry(step("flaky", 0, "failure"), 50), step("after", 0)));
  REQUIRE(measure.tick(tree) == Status::kFailure);
  const std::int64_t needed = measure.context.work;
  REQUIRE(needed > 100);  // every attempt ticked and halted its child
  for (const std::int64_t limit : {needed, needed - 1}) {
    TreeBench bench;
    bench.context.work_limit = limit;
    Tree copy("main", sequence(retry(step("flaky", 0, "failure"), 50), step("after", 0)));
    REQUIRE(bench.tick(copy) == Status::kFailure);
    REQUIRE(copy.over_work_limit() == (limit < needed));
    REQUIRE(copy.running_actions().empty());
  }
}

TEST_CASE("a condition answers at once and needs an evaluator", "[bt]") {
  TreeBench bench;
  bench.conditions.truth["cylinder in robot_goal"] = true;
  Tree tree("main", condition("cylinder in robot_goal"));
  REQUIRE(bench.tick(tree) == Status::kSuccess);
  bench.context.conditions = nullptr;
  REQUIRE_THROWS_AS(bench.tick(tree), std::logic_error);
}

TEST_CASE("an action node applies its expectations when it succeeds", "[bt]") {
  TreeBench bench;
  Tree tree("main", action(registry(), "grab", {{"object", "football"}, {"hand", "left"}}));
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.world.objects[1].holder == -1);  // not yet in the hand
  REQUIRE(bench.tick(tree) == Status::kRunning);
  REQUIRE(bench.tick(tree) == Status::kSuccess);
  REQUIRE(bench.world.objects[1].holder == 0);
  REQUIRE(bench.world.agents[0].held[0] == 1);
}

TEST_CASE("an action that cannot apply fails with its reason", "[bt]") {
  TreeBench bench;
  bench.world.agents[0].held = {0, 1};
  Tree tree("main", action(registry(), "grab", {{"object", "football"}, {"hand", "left"}}));
  REQUIRE(bench.tick(tree) == Status::kFailure);
  REQUIRE(tree.failure_reason() == "grab: cannot apply: both hands are full");
}

TEST_CASE("an action node with wrong parameters is refused when built", "[bt]") {
  REQUIRE_THROWS_WITH(action(registry(), "grab", {{"object", "football"}}),
                      Catch::Contains("action `grab`: missing parameter `hand`"));
  REQUIRE_THROWS_AS(action(registry(), "grap", {}), InputError);
}

TEST_CASE("a copied running tree continues independently from the same point", "[bt]") {
  TreeBench bench;
  Tree tree("main", sequence(step("a", 2), step("b", 3)));
  bench.tick(tree);
  bench.tick(tree);
  bench.tick(tree);  // a done, b started
  Tree copy = tree;
  int original_ticks = 0;
  while (bench.tick(tree) == Status::kRunning) ++original_ticks;
  REQUIRE(tree.status() == Status::kSuccess);
  REQUIRE(copy.status() == Status::kRunning);
  REQUIRE(copy.running_actions().size() == 1);
  REQUIRE(copy.running_actions()[0]->params().text("label").value() == "b");
  int copy_ticks = 0;
  while (bench.tick(copy) == Status::kRunning) ++copy_ticks;
  REQUIRE(copy_ticks == original_ticks);
}
