// The motion planner's budget: work, not wall time, ends a search, so a busy machine gives the
// same outcome as an idle one; the wall-time safety limit is reported as such; the cache keeps to
// the budget.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cstring>
#include <thread>
#include <vector>

#include "fixtures.hpp"
#include "planners/motion.hpp"

using namespace selfsim;

namespace {

// The room with a divider wall from the south wall to y = 1.5: the base must go around it.
test::TestScene divided_room() {
  test::TestScene t = test::make_room();
  t.add_body("divider", Shape::box(0.2, 4.5, 2), Vec3(2, -0.75, 1));
  return t;
}

// A closed pen around (4.5, -1.5): no path leads into it.
test::TestScene penned_room() {
  test::TestScene t = test::make_room();
  t.add_body("pen_w", Shape::box(0.1, 2.2, 2), Vec3(3.4, -1.5, 1));
  t.add_body("pen_e", Shape::box(0.1, 2.2, 2), Vec3(5.6, -1.5, 1));
  t.add_body("pen_s", Shape::box(2.3, 0.1, 2), Vec3(4.5, -2.6, 1));
  t.add_body("pen_n", Shape::box(2.3, 0.1, 2), Vec3(4.5, -0.4, 1));
  return t;
}

bool same_work(const MotionWork& a, const MotionWork& b) {
  return a.search_checks == b.search_checks && a.iterations == b.iterations &&
         a.simplify_checks == b.simplify_checks;
}

// Keeps every core busy (twice over) while it lives, so the planner runs on a loaded machine.
class BusyMachine {
 public:
  BusyMachine() {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < 2 * cores; ++i) {
      spinners_.emplace_back([this] {
        volatile double sink = 0;
        while (!stop_.load(std::memory_order_relaxed)) sink = sink + 1;
      });
    }
  }
  ~BusyMachine() {
    stop_ = true;
    for (std::thread& spinner : spinners_) spinner.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> spinners_;
};

MotionSettings without_cache() {
  MotionSettings settings;
  settings.use_cache = false;
  return settings;
}

// One base search rather than several (the shortest kept): a budget of half its checks is then
// surely too small. Budgets that cover only some of several searches: test_motion_shortcuts.cpp.
MotionSettings one_search(MotionSettings settings) {
  settings.base_searches = 1;
  return settings;
}

}  // namespace

TEST_CASE("an enclosed goal fails when the budget is spent, not with a straight line",
          "[motion][budget]") {
  test::TestScene t = penned_room();
  MotionPlanner planner(t.model, 1);
  MotionRequest request;
  request.budget.max_validity_checks = 20000;
  const MotionResult r = planner.plan_base(t.world, 0, Pose2{4.5, -1.5, 0}, request);
  CHECK(r.status == MotionStatus::kNoPathWithinBudget);
  CHECK(r.reason == "no collision-free base path found within 20000 validity checks");
  CHECK(r.trajectory.empty());
  // The search stops at the first iteration that begins with the budget spent.
  CHECK(r.work.search_checks >= 20000);
  CHECK(r.work.search_checks < 21000);
  CHECK(r.work.iterations > 0);
}

TEST_CASE("a solved motion reports the work it took, within its budget", "[motion][budget]") {
  test::TestScene t = divided_room();
  MotionPlanner planner(t.model, 1, without_cache());
  const MotionResult r = planner.plan_base(t.world, 0, Pose2{4, 0, 0});
  REQUIRE(r.solved());
  CHECK(r.work.search_checks > 0);
  CHECK(r.work.search_checks < MotionBudget().max_validity_checks);
  CHECK(r.work.iterations > 0);
  CHECK(r.work.simplify_checks > 0);
  // A motion that needs no search does no work.
  const MotionResult still = planner.plan_base(t.world, 0, t.world.agents[0].base);
  REQUIRE(still.solved());
  CHECK(same_work(still.work, MotionWork{}));
}

TEST_CASE("the same seed gives the same motion and the same work on a busy machine",
          "[motion][budget][determinism]") {
  test::TestScene t = divided_room();
  const MotionResult idle_base =
      MotionPlanner(t.model, 3, without_cache()).plan_base(t.world, 0, Pose2{4, 0, 1.0});
  const MotionResult idle_arm =
      MotionPlanner(t.model, 3, without_cache()).plan_arm(t.world, 0, 0, {-1.0, 0.5});
  REQUIRE(idle_base.solved());
  REQUIRE(idle_arm.solved());
  // A budget the search runs out of, about half what it needed: a failure on any machine.
  const MotionResult idle_single = MotionPlanner(t.model, 3, one_search(without_cache()))
                                       .plan_base(t.world, 0, Pose2{4, 0, 1.0});
  REQUIRE(idle_single.solved());
  MotionRequest tight;
  tight.budget.max_validity_checks = idle_single.work.search_checks / 2;
  const MotionResult idle_short = MotionPlanner(t.model, 3, one_search(without_cache()))
                                      .plan_base(t.world, 0, Pose2{4, 0, 1.0}, tight);
  REQUIRE(idle_short.status == MotionStatus::kNoPathWithinBudget);

  BusyMachine busy;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const MotionResult base =
        MotionPlanner(t.model, 3, without_cache()).plan_base(t.world, 0, Pose2{4, 0, 1.0});
    const MotionResult arm =
        MotionPlanner(t.model, 3, without_cache()).plan_arm(t.world, 0, 0, {-1.0, 0.5});
    const MotionResult short_of_budget = MotionPlanner(t.model, 3, one_search(without_cache()))
                                             .plan_base(t.world, 0, Pose2{4, 0, 1.0}, tight);
    REQUIRE(base.solved());
    REQUIRE(arm.solved());
    CHECK(test::same_bytes(base.trajectory, idle_base.trajectory));
    CHECK(test::same_bytes(arm.trajectory, idle_arm.trajectory));
    CHECK(same_work(base.work, idle_base.work));
    CHECK(same_work(arm.work, idle_arm.work));
    CHECK(short_of_budget.status == MotionStatus::kNoPathWithinBudget);
    CHECK(same_work(short_of_budget.work, idle_short.work));
  }
}

TEST_CASE("the wall-time safety limit ends a search and is reported as such", "[motion][budget]") {
  test::TestScene t = penned_room();
  MotionPlanner planner(t.model, 1);
  MotionRequest request;
  request.budget.max_validity_checks = 1LL << 40;  // never reached
  request.budget.safety_time_s = 0.05;
  const MotionResult r = planner.plan_base(t.world, 0, Pose2{4.5, -1.5, 0}, request);
  CHECK(r.status == MotionStatus::kSafetyTimeLimit);
  CHECK(r.reason.find("the safety time limit of 0.05 s ended the search for a base path") == 0);
  CHECK(r.reason.find("depends on the machine's load") != std::string::npos);
  CHECK(r.work.search_checks > 0);
  CHECK(r.trajectory.empty());
}

TEST_CASE("a cached motion is served only to a budget its search fits in", "[motion][budget]") {
  test::TestScene t = divided_room();
  MotionPlanner planner(t.model, 5, one_search(MotionSettings{}));
  const MotionResult first = planner.plan_base(t.world, 0, Pose2{4, 0, 0});
  REQUIRE(first.solved());
  // With too small a budget the answer is what a fresh planner gives, not the cached motion.
  MotionRequest tight;
  tight.budget.max_validity_checks = first.work.search_checks / 2;
  const MotionResult refused = planner.plan_base(t.world, 0, Pose2{4, 0, 0}, tight);
  CHECK(refused.status == MotionStatus::kNoPathWithinBudget);
  CHECK_FALSE(refused.from_cache);
  MotionPlanner fresh(t.model, 5, one_search(MotionSettings{}));
  CHECK(fresh.plan_base(t.world, 0, Pose2{4, 0, 0}, tight).status ==
        MotionStatus::kNoPathWithinBudget);
  // The checks it made in all suffice: it last asked whether to stop before its final round.
  MotionRequest enough;
  enough.budget.max_validity_checks = first.work.search_checks;
  const MotionResult served = planner.plan_base(t.world, 0, Pose2{4, 0, 0}, enough);
  REQUIRE(served.solved());
  CHECK(served.from_cache);
  CHECK(test::same_bytes(served.trajectory, first.trajectory));
}
