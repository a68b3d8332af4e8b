// What the goals forbid to be seen, and by whom: handed by the search to the actions it asks
// for parameters (a service), so that they can offer the ones that hide (docs/planning.md).
#pragma once

#include <vector>

#include "engine/goals/tracker.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// Whether `turn` and `navigate` also offer the headings and poses that hide what the goals
/// forbid someone to see (docs/actions.md, "Concealing headings").
enum class ConcealingHeadings {
  kAuto,  ///< when the goals forbid two or more people to see the same object (the default)
  kOn,    ///< whenever the goals forbid someone to see something
  kOff,   ///< never
};

/// The objects that goals forbidding being seen are about, each with the agents who must not
/// see it. A constant of the search, given to actions through `ActionServices` (provided by
/// `search()`; an action without it offers no concealing parameters).
struct Concealment {
  /// One object, its watchers (agent indices of the scene) and the regions the goals want it in
  /// (where the robot's hand will put it down, under the watchers' eyes or not).
  struct Secret {
    int object = -1;
    std::vector<int> watchers;
    std::vector<int> destinations;
  };
  std::vector<Secret> secrets;
};

/// The secrets of the goals that forbid being seen (`A not-sees ...`, `never A sees ...`): the
/// objects each is about (`A not-sees O`, or the objects of the facts in `A not-sees P`), and
/// the agents its outermost specifier names (every agent of the kind for `every`/`some`),
/// merged by object, in goal order; each with the regions `R` of the facts `O in R` that
/// `finally` / `eventually` goals hold anywhere in their clauses.
Concealment concealment_of(const SceneModel& scene, const GoalTracker& goals);

/// Whether the search offers the concealing headings and poses for `concealment`: with `kOn`
/// when there is a secret at all, with `kAuto` when some secret has two watchers or more (the
/// poses and postures offered anyway put the body between a hand and one person; between a
/// hand and several people it takes the headings chosen for them), or when a watcher sees a
/// secret where it lies in `start` (in plain view, a hiding posture comes too late: the robot
/// must stand with its body in the way before it takes the object up).
bool offers_concealment(const Concealment& concealment, ConcealingHeadings when,
                        const SceneModel& scene, const WorldState& start);

}  // namespace selfsim
