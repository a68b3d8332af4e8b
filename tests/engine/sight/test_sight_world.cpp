// A prepared world's sightings against a plain count of sample points, and what makes two
// worlds look the same to perception.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/perception.hpp"
#include "engine/sight/sight_world.hpp"
#include "tests/support/crowded_game.hpp"

using namespace selfsim;

namespace {

constexpr double kPi = 3.14159265358979323846;

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The competitive game with three more humans, all tracking the robot (where the game's human
// stands: the tests put everyone in random states).
Scene crowded_game() { return testing::crowded_game({4, -1, false, false}); }

// A seeded random state of the crowded game: people anywhere around the table looking any
// way, the robot anywhere with its arms anyhow, objects on the table or in the robot's hands.
WorldState random_state(const Scene& scene, std::mt19937& random) {
  std::uniform_real_distribution<double> x(-3, 3), y(-2.5, 2.5), angle(-kPi, kPi), unit(0, 1);
  const SceneModel& model = *scene.model;
  WorldState world = scene.initial;
  for (int a = 0; a < int(model.agents.size()); ++a) {
    AgentState& agent = world.agents[a];
    agent.base = Pose2{x(random), y(random), angle(random)};
    agent.gaze_yaw = angle(random);
    if (model.agents[a].kind == AgentModel::Kind::kRobot) {
      for (Eigen::Index j = 0; j < agent.joints.size(); ++j) agent.joints[j] = angle(random) / 2;
    }
  }
  for (ObjectState& object : world.objects) {
    object.pose = Pose::Identity();
    object.pose.translation() = Vec3(x(random) / 2, y(random) / 5, 0.8 + 0.5 * unit(random));
    object.holder = -1;
    object.hand = -1;
  }
  const int robot = model.find_agent("robot");
  if (unit(random) < 0.7) {
    world.objects[0].holder = robot;
    world.objects[0].hand = 1;
  }
  update_gazes(model, world);
  apply_holding(model, world);
  return world;
}

// The oracle: the fraction of `target`'s sample points in view with a clear single line.
double counted_fraction(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                        int observer, const ShapeOwner& target, int surface_points) {
  const Viewpoint view = make_viewpoint(scene, observer, eye_pose(scene, world, observer));
  SightIgnore ignore;
  ignore.add(target, true);
  ignore.add(view.head, false);
  int total = 0;
  int visible = 0;
  for (const PlacedShape& shape : index.shapes()) {
    if (shape.owner.kind != target.kind || shape.owner.index != target.index) continue;
    std::vector<Vec3> points;
    append_sample_points(shape, surface_points, points);
    total += int(points.size());
    for (const Vec3& point : points) {
      if (view.in_view(point) && index.line_clear(view.eye, point, ignore)) ++visible;
    }
  }
  return total > 0 ? double(visible) / total : 0.0;
}

}  // namespace

TEST_CASE("a prepared world's sightings are a plain count of points in view and in clear sight",
          "[perception]") {
  const Scene scene = crowded_game();
  const SceneModel& model = *scene.model;
  std::mt19937 random(2026);
  int seen = 0;
  int hidden = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const WorldState world = random_state(scene, random);
    const SightIndex index(world_shapes(model, world));
    SightWorlds pool(model);
    SightWorld& prepared = pool.prepare(world, nullptr, &index);
    for (int observer = 0; observer < int(model.agents.size()); ++observer) {
      const Sighting& sighting = prepared.sighting(observer);
      std::size_t next_object = 0;
      for (int object = 0; object < int(world.objects.size()); ++object) {
        const ShapeOwner target{ShapeOwner::Kind::kObject, object, 0};
        const double expected =
            counted_fraction(model, world, index, observer, target, kObjectSurfacePoints);
        CHECK(same(prepared.visible_fraction(observer, target), expected));
        if (expected >= model.visibility_threshold) {
          REQUIRE(next_object < sighting.objects.size());
          CHECK(sighting.objects[next_object].index == object);
          CHECK(same(sighting.objects[next_object].visible_fraction, expected));
          ++next_object;
          ++seen;
        } else {
          ++hidden;
        }
      }
      CHECK(next_object == sighting.objects.size());
      std::size_t next_agent = 0;
      for (int agent = 0; agent < int(world.agents.size()); ++agent) {
        if (agent == observer) continue;
        const ShapeOwner target{ShapeOwner::Kind::kAgent, agent, 0};
        const double expected =
            counted_fraction(model, world, index, observer, target, kBodySurfacePoints);
        CHECK(same(prepared.visible_fraction(observer, target), expected));
        if (expected >= model.visibility_threshold) {
          REQUIRE(next_agent < sighting.agents.size());
          CHECK(sighting.agents[next_agent].index == agent);
          CHECK(same(sighting.agents[next_agent].visible_fraction, expected));
          ++next_agent;
          ++seen;
        } else {
          ++hidden;
        }
      }
      CHECK(next_agent == sighting.agents.size());
    }
  }
  CHECK(seen > 100);  // the random states see and hide enough for the test to mean something
  CHECK(hidden > 100);
}

TEST_CASE("a place is in a prepared world's view exactly when point_in_view says so",
          "[perception]") {
  const Scene scene = crowded_game();
  const SceneModel& model = *scene.model;
  std::mt19937 random(77);
  std::uniform_real_distribution<double> x(-3, 3), y(-2.5, 2.5), z(0, 2);
  int in_view = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const WorldState world = random_state(scene, random);
    const SightIndex index(world_shapes(model, world));
    SightWorlds pool(model);
    SightWorld& prepared = pool.prepare(world, nullptr, &index);
    for (int k = 0; k < 50; ++k) {
      const Vec3 point(x(random), y(random), z(random));
      for (int observer = 0; observer < int(model.agents.size()); ++observer) {
        const bool expected = point_in_view(model, world, index, observer, point);
        CHECK(prepared.place_in_view(observer, point) == expected);
        CHECK(prepared.place_in_view(observer, point) == expected);  // asked again: the same
        if (expected) ++in_view;
        // A place that shares a coordinate with one asked before is a place of its own.
        const Vec3 aside(point.x(), -point.y(), z(random));
        CHECK(prepared.place_in_view(observer, aside) ==
              point_in_view(model, world, index, observer, aside));
      }
    }
  }
  CHECK(in_view > 200);
}

TEST_CASE("a ball wholly in or out of view has every point in or out of view (seeded)",
          "[perception]") {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-6, 6), angle(-kPi, kPi), unit(-1, 1);
  std::uniform_real_distribution<double> radius(0.01, 1.5), fov(20, 170);
  SceneModel scene;
  AgentModel observer;
  scene.agents = {observer};
  int decided = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    scene.agents[0].fov_horizontal_deg = fov(random);
    scene.agents[0].fov_vertical_deg = fov(random);
    scene.agents[0].range = 3 + 6 * (unit(random) + 1);
    Pose eye = Pose::Identity();
    eye.linear() = Eigen::AngleAxisd(angle(random), Vec3::UnitZ()).toRotationMatrix();
    eye.translation() = Vec3(coordinate(random), coordinate(random), 1.6);
    const Viewpoint view = make_viewpoint(scene, 0, eye);
    const Vec3 centre(coordinate(random), coordinate(random), coordinate(random) / 3 + 1);
    const double r = radius(random);
    const int where = view.ball_in_view(centre, r);
    if (where == 0) continue;
    ++decided;
    for (int k = 0; k < 30; ++k) {
      Vec3 offset(unit(random), unit(random), unit(random));
      if (offset.norm() > 1) offset /= offset.norm();
      CHECK(view.in_view(centre + r * offset) == (where > 0));
    }
  }
  CHECK(decided > 500);
}

TEST_CASE("worlds look the same by their bodies and gazes, not by who holds what", "[perception]") {
  const Scene scene = crowded_game();
  const SceneModel& model = *scene.model;
  std::mt19937 random(11);
  const WorldState world = random_state(scene, random);
  SightWorlds pool(model);
  SightWorld& prepared = pool.prepare(world);
  const int tracker = model.find_agent("human2");
  REQUIRE(model.agents[tracker].gaze.mode == Gaze::Mode::kTrack);

  WorldState other = world;
  other.agents[tracker].gaze_yaw += 1;  // recorded, but it looks at the robot all the same
  other.objects[1].holder = tracker;    // who holds what is read off each world, not seen
  other.frame += 7;
  CHECK(prepared.looks_same(other));
  CHECK(&pool.prepare(other) == &prepared);

  WorldState moved = world;
  moved.objects[2].pose.translation().x() += 1e-9;
  CHECK_FALSE(prepared.looks_same(moved));
  WorldState bent = world;
  bent.agents[model.find_agent("robot")].joints[0] += 1e-9;
  CHECK_FALSE(prepared.looks_same(bent));
  WorldState gone = world;
  gone.agents[tracker].present = false;
  CHECK_FALSE(prepared.looks_same(gone));
  // Without its tracked agent a human looks where its state records.
  WorldState lost = world;
  lost.agents[model.find_agent("robot")].present = false;
  SightWorld& without = pool.prepare(lost);
  CHECK(&without != &prepared);
  WorldState lost_turned = lost;
  lost_turned.agents[tracker].gaze_yaw += 1;
  CHECK_FALSE(without.looks_same(lost_turned));
  CHECK(pool.worlds_prepared() == 2);

  SightWorlds alone(model, Sharing::kNone);
  SightWorld& first = alone.prepare(world);
  CHECK(&alone.prepare(world, &first) != &first);
}
