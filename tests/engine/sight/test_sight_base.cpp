// A world prepared on a base world (one it differs from in a few bodies): its sight lines are
// answered from the base where the base knows them, and every answer is the one casting gives.
#include <catch2/catch.hpp>
#include <cstring>
#include <random>

#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/sight_world.hpp"
#include "tests/support/crowded_game.hpp"

using namespace selfsim;

namespace {

constexpr double kPi = 3.14159265358979323846;

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The game with four humans standing round the table, all tracking the robot, which holds the
// cylinder: the people see each other and the table, and the robot blocks some of their lines.
Scene crowd() { return testing::crowded_game({4, -1, true, true}); }

// The crowd's world with the robot somewhere along the table, its arms anyhow (seeded).
WorldState robot_somewhere(const Scene& scene, std::mt19937& random) {
  std::uniform_real_distribution<double> x(-1.5, 1.5), y(-0.9, 1.2), angle(-kPi, kPi);
  const SceneModel& model = *scene.model;
  WorldState world = scene.initial;
  AgentState& robot = world.agents[model.find_agent("robot")];
  robot.base = Pose2{x(random), y(random), angle(random)};
  for (Eigen::Index j = 0; j < robot.joints.size(); ++j) robot.joints[j] = angle(random) / 3;
  update_gazes(model, world);
  apply_holding(model, world);
  return world;
}

// What a belief may differ in from the world it is imagined from: the robot (and what it
// carries) not there, an object left elsewhere, a person believed elsewhere.
WorldState believed(const Scene& scene, const WorldState& world, int how, std::mt19937& random) {
  std::uniform_real_distribution<double> shift(-0.4, 0.4);
  const SceneModel& model = *scene.model;
  WorldState belief = world;
  const int robot = model.find_agent("robot");
  if (how == 0 || how == 3) {
    belief.agents[robot].present = false;
    for (ObjectState& object : belief.objects) {
      if (object.holder == robot) object.present = false;
    }
    belief.agents[robot].held.assign(belief.agents[robot].held.size(), -1);
  }
  if (how == 1 || how == 3) {
    for (ObjectState& object : belief.objects) {
      if (object.present && object.holder < 0) object.pose.translation().x() += shift(random);
    }
  }
  if (how == 2) belief.agents[model.find_agent("human2")].base.x += shift(random);
  return belief;
}

}  // namespace

TEST_CASE("a world prepared on a base sees exactly what it sees prepared alone (seeded)",
          "[perception]") {
  const Scene scene = crowd();
  const SceneModel& model = *scene.model;
  std::mt19937 random(17);
  int inherited = 0;
  int cast = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const WorldState world = robot_somewhere(scene, random);
    const WorldState belief = believed(scene, world, trial % 4, random);
    SightWorlds pool(model);
    SightWorld& base = pool.prepare(world);
    // What the base learns of its lines first, as the minds ask it: every observer's sighting.
    for (int observer = 0; observer < int(model.agents.size()); ++observer) {
      base.sighting(observer);
    }
    SightWorld& on_base = pool.prepare(belief, &base);
    REQUIRE(&on_base != &base);  // it does not look the same
    SightWorlds unshared(model, Sharing::kNone);
    SightWorld& alone = unshared.prepare(belief);
    for (int observer = 0; observer < int(model.agents.size()); ++observer) {
      INFO("trial " << trial << ", observer " << observer);
      const Sighting& expected = alone.sighting(observer);
      const Sighting& got = on_base.sighting(observer);
      REQUIRE(got.objects.size() == expected.objects.size());
      REQUIRE(got.agents.size() == expected.agents.size());
      for (std::size_t i = 0; i < got.objects.size(); ++i) {
        CHECK(got.objects[i].index == expected.objects[i].index);
        CHECK(same(got.objects[i].visible_fraction, expected.objects[i].visible_fraction));
      }
      for (std::size_t i = 0; i < got.agents.size(); ++i) {
        CHECK(got.agents[i].index == expected.agents[i].index);
        CHECK(same(got.agents[i].visible_fraction, expected.agents[i].visible_fraction));
      }
      // Exact fractions too (no threshold cuts the count short).
      for (int object = 0; object < int(model.objects.size()); ++object) {
        const ShapeOwner target{ShapeOwner::Kind::kObject, object, 0};
        CHECK(same(on_base.visible_fraction(observer, target),
                   alone.visible_fraction(observer, target)));
      }
      for (int agent = 0; agent < int(model.agents.size()); ++agent) {
        const ShapeOwner target{ShapeOwner::Kind::kAgent, agent, 0};
        CHECK(same(on_base.visible_fraction(observer, target),
                   alone.visible_fraction(observer, target)));
      }
    }
    inherited += on_base.lines_inherited();
    cast += on_base.lines_cast();
  }
  // The point of a base: most lines of such beliefs need not be cast again.
  INFO("inherited " << inherited << ", cast " << cast);
  CHECK(inherited > cast);
}

TEST_CASE("a world prepared with perception unshared has no base and casts every line",
          "[perception]") {
  const Scene scene = crowd();
  const SceneModel& model = *scene.model;
  std::mt19937 random(5);
  const WorldState world = robot_somewhere(scene, random);
  const WorldState belief = believed(scene, world, 0, random);
  SightWorlds pool(model, Sharing::kNone);
  SightWorld& base = pool.prepare(world);
  for (int observer = 0; observer < int(model.agents.size()); ++observer) base.sighting(observer);
  SightWorld& other = pool.prepare(belief, &base);
  for (int observer = 0; observer < int(model.agents.size()); ++observer) other.sighting(observer);
  CHECK(other.lines_inherited() == 0);
  CHECK(other.lines_cast() > 0);
}
