// The built-in action types, registered one line each exactly as a user's own action would be.
#pragma once

#include "engine/action/registry.hpp"

namespace selfsim {

/// Registers navigate, turn, grab, place, posture, look_at, point_at and wait. The motion actions
/// hold no planner: they take the MotionPlanner their context's services provide
/// (Simulator::services().provide(&planner)).
void register_builtin_actions(ActionRegistry& registry);

}  // namespace selfsim
