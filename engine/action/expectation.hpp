// Expectations: the effects an action states it has on the acting mind's believed world.
#pragma once

#include <string>

#include "engine/model/geometry.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// An effect an action states it has on the acting mind's believed world once it succeeds
/// (grab: the object ends up in that hand; place: the object rests in the region).
struct Expectation {
  enum class Kind { kHeld, kPlaced };
  Kind kind = Kind::kHeld;
  int object = -1;
  int agent = -1;                ///< kHeld: the holder
  int hand = -1;                 ///< kHeld: the holder's hand
  int region = -1;               ///< kPlaced: the region it ends in (or -1)
  Pose pose = Pose::Identity();  ///< kPlaced: where it rests (world from object)

  static Expectation held(int object, int agent, int hand);
  static Expectation placed(int object, int region, const Pose& pose);
};

/// Applies an expectation to a world: the only way the hypothetical robot's objects change
/// besides held objects following their hands.
void apply_expectation(const Expectation& expectation, WorldState& world);

/// "cylinder held in robot's hand 0", "cylinder placed in robot_goal", for reports.
std::string describe(const Expectation& expectation, const SceneModel& scene);

}  // namespace selfsim
