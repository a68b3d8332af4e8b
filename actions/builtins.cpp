// The built-in action types, each registered by one line.
#include "actions/builtins.hpp"

#include "actions/grab.hpp"
#include "actions/look_at.hpp"
#include "actions/navigate.hpp"
#include "actions/place.hpp"
#include "actions/point_at.hpp"
#include "actions/posture.hpp"
#include "actions/turn.hpp"
#include "actions/wait.hpp"

namespace selfsim {

void register_builtin_actions(ActionRegistry& registry, std::shared_ptr<MotionPlanner> planner) {
  using namespace actions;
  registry.add<Navigate>("navigate", [planner] { return std::make_unique<Navigate>(planner); });
  registry.add<Turn>("turn", [planner] { return std::make_unique<Turn>(planner); });
  registry.add<Grab>("grab", [planner] { return std::make_unique<Grab>(planner); });
  registry.add<Place>("place", [planner] { return std::make_unique<Place>(planner); });
  registry.add<Posture>("posture", [planner] { return std::make_unique<Posture>(planner); });
  registry.add<LookAt>("look_at", [planner] { return std::make_unique<LookAt>(planner); });
  registry.add<PointAt>("point_at", [planner] { return std::make_unique<PointAt>(planner); });
  registry.add<Wait>("wait");
}

}  // namespace selfsim
