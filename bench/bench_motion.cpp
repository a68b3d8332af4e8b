// Motion planning speed in the competitive game: median arm and base motions, the work each did
// (validity checks, what the planner's budget counts), cache hit speed-up, and one full collision
// check as the baseline measured in the same run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/model/scene.hpp"
#include "planners/collision.hpp"
#include "planners/motion.hpp"

using namespace selfsim;

namespace {

double now_ms() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// One motion to measure: how to set up the world and how to plan it.
struct Case {
  std::string name;
  std::function<WorldState()> world;
  std::function<MotionResult(MotionPlanner&, const WorldState&)> plan;
  double target_ms;
};

std::vector<double> arm_values(const RobotModel& robot, int hand, const std::string& posture) {
  const int p = robot.find_posture(hand, posture);
  if (p < 0) {
    std::fprintf(stderr, "no posture %s for hand %d\n", posture.c_str(), hand);
    std::exit(1);
  }
  return robot.postures()[p].arm_values;
}

void set_posture(const RobotModel& robot, int hand, const std::string& posture,
                 Eigen::VectorXd& q) {
  const std::vector<double> values = arm_values(robot, hand, posture);
  for (std::size_t i = 0; i < values.size(); ++i)
    q[robot.hands()[hand].arm_q_indices[i]] = values[i];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1]
               : std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 51;
  Scene scene;
  try {
    scene = load_scene(path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const SceneModel& model = *scene.model;
  const int robot_agent = model.find_agent("robot");
  const int cylinder = model.find_object("cylinder");
  if (robot_agent < 0 || cylinder < 0) {
    std::fprintf(stderr, "the scene needs an agent 'robot' and an object 'cylinder'\n");
    return 1;
  }
  const RobotModel& robot = *model.agents[robot_agent].robot;
  const int right = robot.find_hand("right");
  const int left = robot.find_hand("left");

  auto posed = [&](int hand, const std::string& posture) {
    return [&, hand, posture] {
      WorldState w = scene.initial;
      set_posture(robot, hand, posture, w.agents[robot_agent].joints);
      return w;
    };
  };
  auto holding = [&](int hand, const std::string& posture) {
    return [&, hand, posture] {
      WorldState w = scene.initial;
      set_posture(robot, hand, posture, w.agents[robot_agent].joints);
      // Mid-way between repository and goal area, clear of the objects on the table.
      w.agents[robot_agent].base = Pose2{0, 0.9, -M_PI / 2};
      w.objects[cylinder].holder = robot_agent;
      w.objects[cylinder].hand = hand;
      w.agents[robot_agent].held[hand] = cylinder;
      apply_holding(model, w);
      return w;
    };
  };
  auto arm_to = [&](int hand, const std::string& posture) {
    return [&, hand, posture](MotionPlanner& p, const WorldState& w) {
      return p.plan_arm(w, robot_agent, hand, arm_values(robot, hand, posture));
    };
  };
  auto base_to = [&](Pose2 goal) {
    return [&, goal](MotionPlanner& p, const WorldState& w) {
      return p.plan_base(w, robot_agent, goal);
    };
  };
  const std::vector<Case> cases = {
      {"arm right home -> behind", posed(right, "home"), arm_to(right, "behind"), 5},
      {"arm right front -> side", posed(right, "front"), arm_to(right, "side"), 5},
      {"arm left home -> behind", posed(left, "home"), arm_to(left, "behind"), 5},
      {"arm left front -> side", posed(left, "front"), arm_to(left, "side"), 5},
      {"arm right front -> behind, cylinder held, mid-path", holding(right, "front"),
       arm_to(right, "behind"), 5},
      {"base repository -> goal area", posed(right, "home"), base_to(Pose2{0.95, 0.9, -M_PI / 2}),
       10},
      {"base mid-path -> goal area, cylinder behind", holding(right, "behind"),
       base_to(Pose2{0.95, 0.9, -M_PI / 2}), 10},
      {"base around the table to the human's side", posed(right, "home"),
       base_to(Pose2{1.0, -1.0, M_PI / 2}), 10},
  };

  // Baseline: one full collision check of the robot (world and self) in its initial state.
  double check_us = 0;
  {
    CollisionWorld world(scene.model, scene.initial, robot_agent);
    const AgentState& me = scene.initial.agents[robot_agent];
    const int checks = 20000;
    int free = 0;
    const double t0 = now_ms();
    for (int i = 0; i < checks; ++i) free += world.is_valid(me.base, me.joints);
    check_us = (now_ms() - t0) * 1000 / checks;
    if (free != checks) std::printf("note: the initial state is not free of collision\n");
  }

  std::printf("# bench_motion: %s, %d runs per motion (seeds 1..%d), cache off unless noted\n",
              path.c_str(), runs, runs);
  std::printf("baseline: one full collision check (world + self) %.2f us\n\n", check_us);
  std::printf("%-50s %9s %9s %8s %8s %8s %9s %9s\n", "motion", "median", "max", "target", "checks",
              "work", "hit", "speed-up");
  bool all_met = true;
  MotionSettings no_cache;
  no_cache.use_cache = false;
  for (const Case& c : cases) {
    const WorldState world = c.world();
    {
      MotionPlanner warm_up(scene.model, 0, no_cache);  // first-call costs are not measured
      c.plan(warm_up, world);
    }
    std::vector<double> times, work;
    for (int seed = 1; seed <= runs; ++seed) {
      MotionPlanner planner(scene.model, static_cast<std::uint64_t>(seed), no_cache);
      const double t0 = now_ms();
      const MotionResult r = c.plan(planner, world);
      times.push_back(now_ms() - t0);
      work.push_back(static_cast<double>(r.work.search_checks));
      if (!r.solved()) {
        std::printf("%-50s FAILED: %s: %s\n", c.name.c_str(), motion_status_name(r.status),
                    r.reason.c_str());
        return 1;
      }
    }
    // Cache: a miss then repeated hits in one planner.
    MotionPlanner cached(scene.model, 1);
    c.plan(cached, world);
    std::vector<double> hits;
    for (int i = 0; i < runs; ++i) {
      const double t0 = now_ms();
      const MotionResult r = c.plan(cached, world);
      hits.push_back(now_ms() - t0);
      if (!r.from_cache) std::printf("note: %s missed the cache\n", c.name.c_str());
    }
    const double med = median(times);
    all_met = all_met && med <= c.target_ms;
    std::printf("%-50s %7.3fms %7.3fms %6.0fms %8.0f %8.0f %7.2fus %8.0fx\n", c.name.c_str(), med,
                *std::max_element(times.begin(), times.end()), c.target_ms, med * 1000 / check_us,
                median(work), median(hits) * 1000, med / median(hits));
  }
  std::printf(
      "\n(checks: the median motion time in units of the baseline check; work: the median "
      "validity checks of the search, the same on any machine)\n");
  std::printf("targets %s\n", all_met ? "met" : "NOT met");
  return 0;
}
