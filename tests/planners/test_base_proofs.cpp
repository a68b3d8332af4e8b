// Clearance proofs for base motions (planners/collision_clearance.hpp): every base pose a proof
// calls free the exact test finds free, in the game and among turned bodies at every height; and
// base motions planned with the proofs are the motions planned without them, byte for byte, with
// the same counts of checks, proofs doing most of them.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "engine/model/scene.hpp"
#include "fixtures.hpp"
#include "planners/collision.hpp"
#include "planners/motion.hpp"

using namespace selfsim;

namespace {

const Scene& game() { return test::game_scene(); }

// The test room with clutter at every height: a turned and tilted crate, a pole, a ball, a shelf
// at arm height, a low beam over the floor, a box hanging under a ceiling, and a barrel on a
// table.
test::TestScene cluttered_room() {
  test::TestScene t = test::make_room();
  const int crate = t.add_body("crate", Shape::box(0.6, 0.3, 0.8), Vec3(1.0, 0.8, 0.4));
  test::turn_body(t.model->bodies[crate], 0.7, 0.3);
  t.add_body("pole", Shape::cylinder(0.05, 1.2), Vec3(2.5, -1.0, 0.6));
  t.add_body("ball", Shape::sphere(0.2), Vec3(3.5, 1.0, 0.9));
  t.add_body("shelf", Shape::box(1.2, 0.4, 0.05), Vec3(0.5, -1.6, 1.0));
  t.add_body("beam", Shape::box(0.1, 2.0, 0.1), Vec3(4.2, -1.0, 0.15));
  const int hanging = t.add_body("hanging", Shape::box(0.5, 0.5, 0.3), Vec3(2.0, 1.8, 1.6));
  test::turn_body(t.model->bodies[hanging], 0.4, 0);
  t.add_body("table", Shape::box(1.0, 0.6, 0.7), Vec3(4.5, 1.5, 0.35));
  t.add_object("barrel", Shape::cylinder(0.15, 0.4), Vec3(4.5, 1.5, 0.9));
  return t;
}

// How a base edge's poses are interpolated (as OMPL's SE(2) does: straight, turning the short way).
Pose2 along(const Pose2& from, const Pose2& to, double fraction) {
  return Pose2{from.x + (to.x - from.x) * fraction, from.y + (to.y - from.y) * fraction,
               wrap_angle(from.yaw + wrap_angle(to.yaw - from.yaw) * fraction)};
}

struct ProofCounts {
  long long proven = 0, tested = 0;
};

// Random edges of `steps` poses; at each pose a proof is asked for, every pose it proves free is
// checked with the exact test.
ProofCounts check_proofs(CollisionWorld& world, const Eigen::VectorXd& q, const Aabb& area,
                         unsigned seed) {
  world.fix_joints(q);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> x(area.min.x(), area.max.x()),
      y(area.min.y(), area.max.y()), yaw(-M_PI, M_PI), length(0.05, 2.5);
  std::uniform_int_distribution<int> some(0, 40);
  ProofCounts counts;
  for (int edge = 0; edge < 150; ++edge) {
    const Pose2 from{x(random), y(random), yaw(random)};
    const double heading = yaw(random), far = length(random);
    const Pose2 to{from.x + far * std::cos(heading), from.y + far * std::sin(heading), yaw(random)};
    const int steps = 1 + static_cast<int>(far / 0.02);
    const Vec3 step((to.x - from.x) / steps, (to.y - from.y) / steps,
                    std::abs(wrap_angle(to.yaw - from.yaw)) / steps);
    world.begin_base_edge(step);
    for (int index = some(random) % (steps + 1); index <= steps; index += 1 + some(random)) {
      const Pose2 at = along(from, to, static_cast<double>(index) / steps);
      const double free = world.base_free_steps(at, index, steps);
      ++counts.tested;
      if (free < 0) continue;
      const int reach = static_cast<int>(free);
      for (int k = std::max(0, index - reach); k <= std::min(steps, index + reach); ++k) {
        const Pose2 proven = along(from, to, static_cast<double>(k) / steps);
        INFO("edge " << edge << ": pose " << k << " of " << steps << " proven from " << index
                     << " (" << free << " steps) at " << proven.x << " " << proven.y << " "
                     << proven.yaw);
        REQUIRE(world.is_valid_base(proven));
        ++counts.proven;
      }
    }
  }
  return counts;
}

Eigen::VectorXd arm(double shoulder, double elbow) { return Eigen::Vector2d(shoulder, elbow); }

}  // namespace

TEST_CASE("a clearance proof calls free only base poses the exact test finds free",
          "[collision][proofs]") {
  SECTION("the game, the robot in each of its postures, holding the cylinder or not") {
    const SceneModel& model = *game().model;
    const int robot = model.find_agent("robot");
    const RobotModel& body = *model.agents[robot].robot;
    const Aabb area{Vec3(-2.6, -1.6, 0), Vec3(2.6, 1.6, 0)};
    for (bool holding : {false, true}) {
      WorldState world = game().initial;
      if (holding) {
        world.objects[0].holder = robot;
        world.objects[0].hand = 0;
        world.agents[robot].held[0] = 0;
        apply_holding(model, world);
      }
      CollisionOptions options;
      options.padding = MotionSettings{}.base_padding;
      CollisionWorld collision(game().model, world, robot, options);
      unsigned seed = 1;
      for (const RobotPosture& posture : body.postures()) {
        Eigen::VectorXd q = world.agents[robot].joints;
        const RobotHand& hand = body.hands()[posture.hand];
        for (std::size_t i = 0; i < hand.arm_q_indices.size(); ++i)
          q[hand.arm_q_indices[i]] = posture.arm_values[i];
        INFO("posture " << posture.name << (holding ? ", holding" : ""));
        const ProofCounts counts = check_proofs(collision, q, area, seed++);
        // Proofs are made, most near the table where the edges run.
        CHECK(counts.proven > counts.tested);
      }
    }
  }
  SECTION("among turned bodies at every height, with a held barrel") {
    test::TestScene t = cluttered_room();
    const Aabb area{Vec3(-1.5, -2.5, 0), Vec3(5.5, 2.5, 0)};
    CollisionOptions options;
    options.padding = 0.02;
    for (double shoulder : {0.0, 0.8, -1.2}) {
      CollisionWorld plain(t.model, t.world, 0, options);
      INFO("shoulder " << shoulder);
      const ProofCounts counts = check_proofs(plain, arm(shoulder, 0.5), area, 7);
      CHECK(counts.proven > counts.tested);
    }
    t.hold(0);
    CollisionWorld holding(t.model, t.world, 0, options);
    const ProofCounts counts = check_proofs(holding, arm(0.3, -0.4), area, 11);
    CHECK(counts.proven > counts.tested);
  }
}

TEST_CASE("base motions planned with clearance proofs are the motions planned without them",
          "[motion][proofs]") {
  // The same paths to the bit and the same counts of checks: a proof only spares a test.
  auto compare = [](const std::shared_ptr<const SceneModel>& model, const WorldState& world,
                    int robot, const std::vector<Pose2>& goals, const MotionRequest& request) {
    MotionSettings with, without;
    with.use_cache = without.use_cache = false;
    without.base_clearance_proofs = false;
    long long proven = 0, checks = 0;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      MotionPlanner proving(model, seed, with), testing(model, seed, without);
      for (const Pose2& goal : goals) {
        INFO("seed " << seed << ", goal " << goal.x << " " << goal.y << " " << goal.yaw);
        const MotionResult a = proving.plan_base(world, robot, goal, request);
        const MotionResult b = testing.plan_base(world, robot, goal, request);
        REQUIRE(a.status == b.status);
        CHECK(a.work.search_checks == b.work.search_checks);
        CHECK(a.work.iterations == b.work.iterations);
        CHECK(a.work.simplify_checks == b.work.simplify_checks);
        CHECK(b.work.proven_checks == 0);
        proven += a.work.proven_checks;
        checks += a.work.search_checks + a.work.simplify_checks;
        const auto& pa = a.trajectory.waypoints();
        const auto& pb = b.trajectory.waypoints();
        REQUIRE(pa.size() == pb.size());
        for (std::size_t i = 0; i < pa.size(); ++i) {
          CHECK(pa[i].time == pb[i].time);
          CHECK(pa[i].base.x == pb[i].base.x);
          CHECK(pa[i].base.y == pb[i].base.y);
          CHECK(pa[i].base.yaw == pb[i].base.yaw);
        }
      }
    }
    return std::make_pair(proven, checks);
  };
  SECTION("round the game's table, the arms in a carrying posture") {
    const SceneModel& model = *game().model;
    const int robot = model.find_agent("robot");
    WorldState world = game().initial;
    world.agents[robot].base = Pose2{-1.2, 0.95, -M_PI / 2};
    const std::vector<Pose2> goals = {
        {1.2, 0.95, -M_PI / 2}, {1.2, -0.95, M_PI / 2}, {-1.5, -1.0, 0.3}, {0.0, 1.2, 3.0}};
    const auto [proven, checks] = compare(game().model, world, robot, goals, {});
    CHECK(proven * 2 > checks);  // proofs answer most checks
    SECTION("and with budgets that run out, in the search and in the shortcuts") {
      MotionRequest tight;
      tight.budget.max_validity_checks = 400;
      tight.budget.max_simplify_checks = 150;
      compare(game().model, world, robot, goals, tight);
    }
  }
  SECTION("among turned bodies at every height, holding a barrel") {
    test::TestScene t = cluttered_room();
    t.hold(0);
    t.world.agents[0].joints = arm(0.3, -0.4);
    apply_holding(*t.model, t.world);
    const std::vector<Pose2> goals = {{5.0, -2.0, 1.0}, {3.0, 0.2, -2.0}, {0.2, 2.2, 0.5}};
    const auto [proven, checks] = compare(t.model, t.world, 0, goals, {});
    CHECK(proven > 0);
    CHECK(checks > 0);
  }
}
