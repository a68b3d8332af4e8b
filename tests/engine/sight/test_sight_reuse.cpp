// A world prepared beside another takes the other's answer for a target only where nothing that
// differs between the two may block it: its sightings are those of the same world prepared alone.
#include <catch2/catch.hpp>
#include <cstring>
#include <random>
#include <string>

#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/sight_world.hpp"
#include "tests/support/crowded_game.hpp"

using namespace selfsim;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Both sightings list the same targets with the same fractions, bit for bit.
bool same_sighting(const Sighting& a, const Sighting& b) {
  const auto same_list = [](const std::vector<Sighting::Seen>& x,
                            const std::vector<Sighting::Seen>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i].index != y[i].index ||
          std::memcmp(&x[i].visible_fraction, &y[i].visible_fraction, sizeof(double)) != 0) {
        return false;
      }
    }
    return true;
  };
  return same_list(a.objects, b.objects) && same_list(a.agents, b.agents);
}

const Sighting::Seen* seen_agent(const Sighting& sighting, int agent) {
  for (const Sighting::Seen& seen : sighting.agents) {
    if (seen.index == agent) return &seen;
  }
  return nullptr;
}

// `changed` prepared beside `reference` (every observer's sighting of the reference to be
// asked, as a mind's models ask them), each sighting compared with `changed` prepared alone.
// Returns how many targets were taken from the reference.
int compare_beside(const SceneModel& model, const WorldState& reference,
                   const WorldState& changed) {
  SightWorlds pool(model);
  SightWorld& first = pool.prepare(reference);
  for (int observer = 0; observer < int(model.agents.size()); ++observer) {
    first.will_be_asked(observer);
  }
  SightWorld& second = pool.prepare(changed, &first);
  SightWorlds alone(model, Sharing::kNone);
  SightWorld& fresh = alone.prepare(changed);
  for (int observer = 0; observer < int(model.agents.size()); ++observer) {
    INFO("observer " << observer);
    CHECK(same_sighting(second.sighting(observer), fresh.sighting(observer)));
  }
  return &second == &first ? 0 : second.targets_reused();
}

}  // namespace

TEST_CASE("a person stepping into a line of sight is not taken from the world beside",
          "[perception]") {
  // The game's human looks across the table at human2; in the second world human3 steps in
  // between. Nobody else moves, so the observer's eye is the same in both worlds.
  const Scene scene = testing::crowded_game({4, -1, true, false});
  const SceneModel& model = *scene.model;
  const int observer = model.find_agent("human");
  const int target = model.find_agent("human2");
  const int blocker = model.find_agent("human3");
  const WorldState& clear = scene.initial;
  WorldState blocked = clear;
  blocked.agents[blocker].base = Pose2{0.05, 1.2, -kPi / 2};
  update_gazes(model, blocked);

  SightWorlds pool(model);
  SightWorld& before = pool.prepare(clear);
  before.will_be_asked(observer);
  SightWorld& after = pool.prepare(blocked, &before);
  REQUIRE(&after != &before);
  REQUIRE(
      same_bits(after.kinematics().agents[observer].eye, before.kinematics().agents[observer].eye));
  const Sighting::Seen* seen_before = seen_agent(before.sighting(observer), target);
  REQUIRE(seen_before != nullptr);

  SightWorlds alone(model, Sharing::kNone);
  const Sighting& fresh = alone.prepare(blocked).sighting(observer);
  const Sighting::Seen* seen_fresh = seen_agent(fresh, target);
  // The step matters: less of human2 is seen (or none of it).
  REQUIRE((seen_fresh == nullptr || seen_fresh->visible_fraction < seen_before->visible_fraction));
  CHECK(same_sighting(after.sighting(observer), fresh));
  // What the step cannot hide (the objects across the table) is taken from the first world.
  CHECK(after.targets_reused() > 0);
}

TEST_CASE("worlds prepared beside others see what they see alone (seeded)", "[perception]") {
  const Scene scene = testing::crowded_game({4, -1, true, true});
  const SceneModel& model = *scene.model;
  const int robot = model.find_agent("robot");
  std::mt19937 random(8);
  std::uniform_real_distribution<double> x(-2.5, 2.5), y(-2, 2), angle(-kPi, kPi), step(-0.3, 0.3);
  int reused = 0;
  for (int trial = 0; trial < 72; ++trial) {
    INFO("trial " << trial);
    WorldState reference = scene.initial;
    reference.agents[robot].base = Pose2{x(random), y(random) / 2 + 1.2, angle(random)};
    update_gazes(model, reference);
    apply_holding(model, reference);
    WorldState changed = reference;
    const int agent = std::uniform_int_distribution<int>(0, int(model.agents.size()) - 1)(random);
    switch (trial % 6) {
      case 0:  // somebody walks a little
        changed.agents[agent].base.x += step(random);
        changed.agents[agent].base.y += step(random);
        break;
      case 1:  // an object at rest is moved
        changed.objects[1 + trial % 3].pose.translation() += Vec3(step(random), step(random), 0);
        break;
      case 2:  // the robot moves its arm (and what it holds follows)
        for (Eigen::Index j = 0; j < changed.agents[robot].joints.size(); ++j) {
          changed.agents[robot].joints[j] += step(random);
        }
        break;
      case 3:  // somebody is believed gone
        changed.agents[agent].present = false;
        break;
      case 4:  // the carried object is put down where it is
        changed.objects[0].holder = -1;
        changed.objects[0].hand = -1;
        changed.agents[robot].held.assign(changed.agents[robot].held.size(), -1);
        changed.objects[0].pose.translation().z() = 0.8;
        break;
      case 5:  // the robot turns where it stands: every gaze follows it, no body moves but its
        changed.agents[robot].base.yaw += step(random);
        for (int a = 0; a < int(model.agents.size()); ++a) {
          if (a != robot) changed.agents[a].gaze_yaw += step(random);  // recorded, not tracked
        }
        changed.agents[robot].present = trial % 12 == 5;  // gone: each looks where it records
        break;
    }
    update_gazes(model, changed);
    apply_holding(model, changed);
    reused += compare_beside(model, reference, changed);
  }
  CHECK(reused > 100);  // enough targets were taken for the comparison to mean something
}

TEST_CASE("an index made again keeps only the shapes that stayed, and answers as a fresh one",
          "[sight]") {
  // A table, a wall, a ball and a box; between two assignments some move (a little or much),
  // some change size, one is added: every line gives the fresh index's answer.
  std::mt19937 random(31);
  std::uniform_real_distribution<double> coordinate(-2, 2), unit(0, 1), nudge(-1e-3, 1e-3);
  const auto place = [](Shape shape, const Vec3& at, int owner) {
    PlacedShape placed;
    placed.shape = std::move(shape);
    placed.pose = Pose::Identity();
    placed.pose.translation() = at;
    placed.owner = ShapeOwner{ShapeOwner::Kind::kObject, owner, 0};
    return placed;
  };
  std::vector<PlacedShape> shapes = {place(Shape::box(3.2, 1.0, 0.75), Vec3(0, 0, 0.375), 0),
                                     place(Shape::box(1.5, 0.04, 0.5), Vec3(-1.1, 0, 1), 1),
                                     place(Shape::sphere(0.3), Vec3(0.5, -0.5, 1.2), 2),
                                     place(Shape::box(0.2, 0.2, 0.2), Vec3(0.5, 0.5, 1.0), 3)};
  SightIndex index;
  std::vector<PlacedShape> given = shapes;
  index.assign(given, true);
  int kept = 0, made = 0, blocked = 0;
  for (int round = 0; round < 40; ++round) {
    std::vector<PlacedShape> next = shapes;
    for (PlacedShape& shape : next) {
      const double dice = unit(random);
      if (dice < 0.3)
        shape.pose.translation().x() += nudge(random);  // barely moved
      else if (dice < 0.4)
        shape.pose.translation().y() = coordinate(random) / 2;
      else if (dice < 0.5)
        shape.shape.size *= 1.5;
      else if (dice < 0.55)
        shape.owner.index += 10;  // another's, at the same place
    }
    if (round % 7 == 3) next.push_back(place(Shape::box(0.3, 0.3, 0.3), Vec3(0, 0.4, 1.3), 9));
    const SightIndex fresh(next);
    given = next;
    index.assign(given, true);
    for (int i = 0; i < int(next.size()); ++i) (index.kept(i) ? kept : made) += 1;
    for (int line = 0; line < 200; ++line) {
      const Vec3 from(coordinate(random), coordinate(random), 1 + unit(random));
      const Vec3 to(coordinate(random), coordinate(random), unit(random) * 1.5);
      const bool expected = fresh.line_clear(from, to, SightIgnore{});
      CHECK(index.line_clear(from, to, SightIgnore{}) == expected);
      if (!expected) ++blocked;
    }
    shapes = next;
  }
  CHECK(kept > 40);  // both kinds happened often enough to mean something
  CHECK(made > 40);
  CHECK(blocked > 1000);
}
