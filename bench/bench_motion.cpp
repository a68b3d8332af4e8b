// Motion planning speed in the competitive game: median arm and base motions, the work each did
// (validity checks, what the planner's budget counts), cache hit speed-up, and one full collision
// check as the baseline measured in the same run; then base path lengths around the table against
// the shortest collision-free path computed independently (tests/planners/shortest_path.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "../tests/planners/shortest_path.hpp"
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

double path_length(const Trajectory& trajectory) {
  double length = 0;
  const auto& points = trajectory.waypoints();
  for (std::size_t i = 1; i < points.size(); ++i)
    length += std::hypot(points[i].base.x - points[i - 1].base.x,
                         points[i].base.y - points[i - 1].base.y);
  return length;
}

// The floor plan the base moves among: every static box (axis-aligned here) and every other
// agent's torso (human) or base radius (robot), as seen from above.
test::FloorObstacles floor_plan(const SceneModel& model, const WorldState& world, int agent) {
  test::FloorObstacles floor;
  for (const StaticBody& b : model.bodies) {
    if (b.shape.kind != ShapeKind::kBox) continue;
    const Vec3 at = b.pose.translation();
    floor.rectangles.push_back({at.x(), at.y(), b.shape.size.x() / 2, b.shape.size.y() / 2});
  }
  for (std::size_t a = 0; a < model.agents.size(); ++a) {
    if (static_cast<int>(a) == agent || !world.agents[a].present) continue;
    if (model.agents[a].kind != AgentModel::Kind::kHuman) continue;
    floor.disks.push_back(
        {world.agents[a].base.x, world.agents[a].base.y, model.agents[a].body.torso_radius});
  }
  return floor;
}

// Base path lengths from the robot's start around the game's table, planned (several seeds)
// against the shortest collision-free path, bounded below by that of a disk of the base
// cylinder's radius plus the padding (the robot contains that disk at every heading).
void bench_path_lengths(const Scene& scene, int robot_agent, int runs) {
  const SceneModel& model = *scene.model;
  const WorldState& world = scene.initial;
  const AgentState& me = world.agents[robot_agent];
  const MotionSettings settings;
  const double base_radius = 0.28;  // robots/mobile_manipulator: base_link's cylinder
  const double inner = base_radius + settings.base_padding;
  const test::FloorObstacles floor = floor_plan(model, world, robot_agent);
  struct Goal {
    std::string name;
    Pose2 pose;
  };
  const std::vector<Goal> goals = {
      {"repository -> goal side (1.3, 0.9)", Pose2{1.3, 0.9, -M_PI / 2}},
      {"repository -> far side right (1.0, -1.0)", Pose2{1.0, -1.0, M_PI / 2}},
      {"repository -> far side left (-0.95, -0.9)", Pose2{-0.95, -0.9, M_PI / 2}},
      {"repository -> far side, by the human (0.6, -0.95)", Pose2{0.6, -0.95, M_PI / 2}},
  };
  std::printf("\n# base path length (m) from the repository side (%.2f, %.2f), seeds 1..%d\n",
              me.base.x, me.base.y, runs);
  std::printf(
      "# shortest: a lower bound, the visibility graph around the table and the human "
      "grown by a disk of r = %.3f m\n",
      inner);
  std::printf("%-50s %7s %7s %8s %7s %7s %8s %9s %7s\n", "motion", "median", "max", "shortest",
              "ratio", "max", "before", "simplify", "max");
  MotionSettings before = settings;
  before.base_shortcut_rounds = 0;
  before.base_searches = 1;
  before.base_range_fraction = before.range_fraction;  // as before issue 9's simplification
  before.use_cache = false;
  MotionSettings after = settings;
  after.use_cache = false;
  bool met = true;
  for (const Goal& g : goals) {
    const test::Point2 from{me.base.x, me.base.y}, to{g.pose.x, g.pose.y};
    const double lower = test::shortest_disk_path(floor, inner, from, to);
    std::vector<double> lengths, old_lengths, simplify;
    for (int seed = 1; seed <= runs; ++seed) {
      MotionPlanner planner(scene.model, static_cast<std::uint64_t>(seed), after);
      MotionPlanner old_planner(scene.model, static_cast<std::uint64_t>(seed), before);
      const MotionResult r = planner.plan_base(world, robot_agent, g.pose);
      const MotionResult o = old_planner.plan_base(world, robot_agent, g.pose);
      if (!r.solved() || !o.solved()) {
        std::printf("%-50s FAILED: %s\n", g.name.c_str(), (r.solved() ? o : r).reason.c_str());
        return;
      }
      lengths.push_back(path_length(r.trajectory));
      old_lengths.push_back(path_length(o.trajectory));
      simplify.push_back(static_cast<double>(r.work.simplify_checks));
    }
    const double longest = *std::max_element(lengths.begin(), lengths.end());
    met = met && longest <= 1.3 * lower;
    std::printf("%-50s %7.3f %7.3f %8.3f %7.3f %7.3f %8.3f %9.0f %7.0f\n", g.name.c_str(),
                median(lengths), longest, lower, median(lengths) / lower, longest / lower,
                median(old_lengths) / lower, median(simplify),
                *std::max_element(simplify.begin(), simplify.end()));
  }
  std::printf(
      "\n(ratio: planned over the shortest, median and max of the seeds; before: the "
      "median ratio with one search, range 0.4 and vertex reduction only; simplify: the "
      "median and max checks of the simplification)\n");
  std::printf("path length target (every seed within 1.3 of the shortest) %s\n",
              met ? "met" : "NOT met");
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
  // The arm's motions start mid-way between repository and goal area, clear of the objects on
  // the table: at the robot's start, the left hand's `front` posture reaches into the football
  // lying in the repository, so that motion could not start.
  auto posed_clear = [&](int hand, const std::string& posture) {
    return [&, hand, posture] {
      WorldState w = scene.initial;
      set_posture(robot, hand, posture, w.agents[robot_agent].joints);
      w.agents[robot_agent].base = Pose2{0, 0.9, -M_PI / 2};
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
      {"arm right home -> behind", posed_clear(right, "home"), arm_to(right, "behind"), 5},
      {"arm right front -> side", posed_clear(right, "front"), arm_to(right, "side"), 5},
      {"arm left home -> behind", posed_clear(left, "home"), arm_to(left, "behind"), 5},
      {"arm left front -> side", posed_clear(left, "front"), arm_to(left, "side"), 5},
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
  bench_path_lengths(scene, robot_agent, runs);
  return 0;
}
