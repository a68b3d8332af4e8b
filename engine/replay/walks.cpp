// The walk planner of a replay without planners/: straight lines.
#include "engine/replay/walks.hpp"

namespace selfsim {

WalkPlan StraightWalks::plan(const SceneModel&, const WorldState& world, int agent,
                             const std::vector<Eigen::Vector2d>& goals) {
  WalkPlan plan;
  if (goals.empty()) {
    plan.reason = "there is nowhere to walk to";
    return plan;
  }
  const AgentState& me = world.agents[agent];
  plan.found = true;
  plan.goal = 0;
  plan.points = {Eigen::Vector2d(me.base.x, me.base.y), goals.front()};
  return plan;
}

}  // namespace selfsim
