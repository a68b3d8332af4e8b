// The built-in action types, registered one line each exactly as a user's own action would be.
#pragma once

#include <memory>

#include "engine/action/action.hpp"
#include "planners/motion.hpp"

namespace selfsim {

/// Registers navigate, turn, grab, place, posture, look_at, point_at and wait; the motion
/// actions share `planner` (one planner per thread: it is not thread-safe).
void register_builtin_actions(ActionRegistry& registry, std::shared_ptr<MotionPlanner> planner);

}  // namespace selfsim
