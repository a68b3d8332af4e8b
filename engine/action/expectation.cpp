// Expectations: made, applied to a world, and described for reports.
#include "engine/action/expectation.hpp"

#include <stdexcept>
#include <vector>

#include "engine/action/ports.hpp"

namespace selfsim {

Expectation Expectation::held(int object, int agent, int hand) {
  Expectation expectation;
  expectation.kind = Kind::kHeld;
  expectation.object = object;
  expectation.agent = agent;
  expectation.hand = hand;
  return expectation;
}

Expectation Expectation::placed(int object, int region, const Pose& pose) {
  Expectation expectation;
  expectation.kind = Kind::kPlaced;
  expectation.object = object;
  expectation.region = region;
  expectation.pose = pose;
  return expectation;
}

namespace {
// Takes the object out of whichever hand holds it.
void release(WorldState& world, int object) {
  ObjectState& state = world.objects[object];
  if (state.holder >= 0 && state.holder < static_cast<int>(world.agents.size())) {
    std::vector<int>& held = world.agents[state.holder].held;
    for (int& slot : held) {
      if (slot == object) slot = -1;
    }
  }
  state.holder = -1;
  state.hand = -1;
}
}  // namespace

void apply_expectation(const Expectation& expectation, WorldState& world) {
  if (expectation.object < 0 || expectation.object >= static_cast<int>(world.objects.size())) {
    throw std::invalid_argument("apply_expectation: object index " +
                                std::to_string(expectation.object) + " out of range");
  }
  release(world, expectation.object);
  ObjectState& object = world.objects[expectation.object];
  object.present = true;
  switch (expectation.kind) {
    case Expectation::Kind::kHeld: {
      if (expectation.agent < 0 || expectation.agent >= static_cast<int>(world.agents.size()) ||
          expectation.hand < 0) {
        throw std::invalid_argument("apply_expectation: holder " +
                                    std::to_string(expectation.agent) + " hand " +
                                    std::to_string(expectation.hand) + " out of range");
      }
      std::vector<int>& held = world.agents[expectation.agent].held;
      if (static_cast<int>(held.size()) <= expectation.hand) held.resize(expectation.hand + 1, -1);
      if (held[expectation.hand] >= 0 && held[expectation.hand] != expectation.object) {
        release(world, held[expectation.hand]);
      }
      held[expectation.hand] = expectation.object;
      object.holder = expectation.agent;
      object.hand = expectation.hand;
      break;
    }
    case Expectation::Kind::kPlaced:
      object.pose = expectation.pose;
      break;
  }
}

std::string describe(const Expectation& expectation, const SceneModel& scene) {
  const auto name_of = [](const auto& list, int index, auto field) {
    return index >= 0 && index < static_cast<int>(list.size()) ? field(list[index])
                                                               : "#" + std::to_string(index);
  };
  const std::string object =
      name_of(scene.objects, expectation.object, [](const ObjectModel& o) { return o.id; });
  if (expectation.kind == Expectation::Kind::kHeld) {
    const std::string agent =
        name_of(scene.agents, expectation.agent, [](const AgentModel& a) { return a.name; });
    const std::vector<std::string> hands = scene.hand_names(expectation.agent);
    const std::string hand =
        expectation.hand >= 0 && expectation.hand < static_cast<int>(hands.size())
            ? hands[expectation.hand]
            : std::to_string(expectation.hand);
    return object + " held in " + agent + "'s " + hand + " hand";
  }
  if (expectation.region < 0) return object + " placed";
  return object + " placed in " +
         name_of(scene.regions, expectation.region, [](const Region& r) { return r.name; });
}

}  // namespace selfsim
