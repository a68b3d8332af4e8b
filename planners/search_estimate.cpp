// Relevance of actions to the goals, and the estimate of the actions the open goals still need.
#include "planners/search_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "engine/goals/compile.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/robot_model.hpp"
#include "planners/search_samples.hpp"

namespace selfsim::search_detail {

namespace {

constexpr double kNavigateDistance = 1.0;   // metres: the farthest ring navigate stands on
constexpr double kPostureTolerance = 1e-6;  // radians: an arm at a named posture (as `posture`)

void add_entity(const EntityRef& entity, Entities& entities) {
  if (entity.index >= 0) entities.insert({static_cast<int>(entity.kind), entity.index});
}

void add_specifier(const SceneModel& scene, const ResolvedSpecifier& specifier,
                   Entities& entities) {
  if (specifier.kind == ResolvedSpecifier::Kind::kAgent) {
    if (specifier.agent >= 0)
      entities.insert({static_cast<int>(EntityRef::Kind::kAgent), specifier.agent});
    return;
  }
  for (int agent = 0; agent < static_cast<int>(scene.agents.size()); ++agent) {
    if (agent_is(scene, agent, specifier.agent_kind)) {
      entities.insert({static_cast<int>(EntityRef::Kind::kAgent), agent});
    }
  }
}

void collect(const SceneModel& scene, const CompiledClause& clause, Entities& entities) {
  if (clause.kind == Clause::Kind::kFact) {
    add_entity(clause.args[0], entities);
    add_entity(clause.args[1], entities);
  }
  if (clause.kind == Clause::Kind::kAttitude) {
    add_specifier(scene, clause.agent, entities);
    if (clause.object) add_entity(*clause.object, entities);
  }
  for (const CompiledClausePtr& operand : clause.operands) collect(scene, *operand, entities);
}

bool names_goal_entity(const std::string& name, PortType type, const SceneModel& scene,
                       const Entities& entities, int agent) {
  const auto has = [&](EntityRef::Kind kind, int index) {
    return index >= 0 && entities.count({static_cast<int>(kind), index}) > 0;
  };
  const int object = scene.find_object(name);
  const int region = scene.find_region(name);
  const int other = scene.find_agent(name);
  if (other >= 0 && other == agent) return true;
  switch (type) {
    case PortType::kObject:
      return has(EntityRef::Kind::kObject, object);
    case PortType::kRegion:
      return has(EntityRef::Kind::kRegion, region);
    case PortType::kAgent:
      return has(EntityRef::Kind::kAgent, other);
    case PortType::kTarget:
      return has(EntityRef::Kind::kObject, object) || has(EntityRef::Kind::kRegion, region) ||
             has(EntityRef::Kind::kAgent, other);
    default:
      return true;
  }
}

double floor_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// Whether some free hand of the acting robot has `object` within its reach (the grab's own
// offer rule: the hand's grasp point within the hand's `reach` of the object). An object out of
// every free hand's reach needs an action before its grab: a walk, a turn or an arm's posture.
bool within_free_reach(const SceneModel& scene, const WorldState& world, int agent, int object) {
  const RobotModel* robot = scene.agents[agent].robot.get();
  if (robot == nullptr) return true;  // nothing to tell: count no move
  const AgentState& me = world.agents[agent];
  const Vec3 at = world.objects[object].pose.translation();
  for (int hand = 0; hand < static_cast<int>(robot->hands().size()); ++hand) {
    if (hand < static_cast<int>(me.held.size()) && me.held[hand] >= 0) continue;
    const Vec3 grasp = hand_pose(scene, world, agent, hand).translation();
    if ((grasp - at).norm() <= robot->hands()[hand].reach) return true;
  }
  return false;
}

// The actions before the grab of an object the robot does not hold: none when a free hand has
// it within reach, else one (a walk to it when it lies out of the rings' reach, else a turn or a
// posture may do).
int steps_to_reach(const SceneModel& scene, const WorldState& world, int agent, int object) {
  return within_free_reach(scene, world, agent, object) ? 0 : 1;
}

int fact_steps(const CompiledClause& clause, const SceneModel& scene, const WorldState& world,
               int agent) {
  if (fact_holds_in(clause, scene, world)) return 0;
  const bool object_arg =
      clause.args[1].kind == EntityRef::Kind::kObject && clause.args[1].index >= 0;
  if (clause.relation == Relation::kCarries && object_arg &&
      clause.args[0].kind == EntityRef::Kind::kAgent && clause.args[0].index == agent) {
    // The acting robot carries O: a grab, and before it a move when O is out of reach.
    const ObjectState& object = world.objects[clause.args[1].index];
    if (object.holder == agent) return 0;
    return 1 + steps_to_reach(scene, world, agent, clause.args[1].index);
  }
  if (clause.relation != Relation::kIn || clause.args[0].kind != EntityRef::Kind::kObject ||
      clause.args[1].kind != EntityRef::Kind::kRegion) {
    return 1;
  }
  const ObjectState& object = world.objects[clause.args[0].index];
  const AgentState& robot = world.agents[agent];
  const Vec3 centre = scene.regions[clause.args[1].index].pose.translation();
  const Vec3 here(robot.base.x, robot.base.y, 0);
  const bool far = floor_distance(here, centre) > kNavigateDistance;
  if (object.holder == agent) return 1 + (far ? 1 : 0);
  // Not held: a grab, and before it a move when no free hand reaches the object (a walk to it
  // when it lies out of the rings' reach: the walk to R is then counted from the object, where
  // the robot will stand).
  const Vec3 at = object.pose.translation();
  const int reach = steps_to_reach(scene, world, agent, clause.args[0].index);
  if (floor_distance(here, at) <= kNavigateDistance) return 2 + reach + (far ? 1 : 0);
  return 3 + (floor_distance(at, centre) > kNavigateDistance ? 1 : 0);
}

int steps(const CompiledClause& clause, const SceneModel& scene, const Mind& root,
          const WorldState& world, int agent) {
  switch (clause.kind) {
    case Clause::Kind::kFact:
      return fact_steps(clause, scene, world, agent);
    case Clause::Kind::kAttitude: {
      if (holds(clause, scene, root)) return 0;
      int inner = 0;
      for (const CompiledClausePtr& operand : clause.operands) {
        inner += steps(*operand, scene, root, world, agent);
      }
      return 1 + inner;
    }
    case Clause::Kind::kNot:
      return holds(clause, scene, root) ? 0 : 1;
    case Clause::Kind::kAnd: {
      int sum = 0;
      for (const CompiledClausePtr& operand : clause.operands) {
        sum += steps(*operand, scene, root, world, agent);
      }
      return sum;
    }
    case Clause::Kind::kOr: {
      int least = -1;
      for (const CompiledClausePtr& operand : clause.operands) {
        const int s = steps(*operand, scene, root, world, agent);
        if (least < 0 || s < least) least = s;
      }
      return std::max(least, 0);
    }
  }
  return 1;
}

// The objects a sight clause is about: `A sees O`, or the objects of the facts `A sees P` names.
void sight_objects(const CompiledClause& clause, std::vector<int>& objects) {
  if (clause.kind == Clause::Kind::kFact) {
    for (const EntityRef& arg : clause.args) {
      if (arg.kind == EntityRef::Kind::kObject && arg.index >= 0) objects.push_back(arg.index);
    }
  }
  // `A not-sees O` names an object, or an agent (`cook not-sees robot`): only objects count.
  if (clause.kind == Clause::Kind::kAttitude && clause.object &&
      clause.object->kind == EntityRef::Kind::kObject && clause.object->index >= 0) {
    objects.push_back(clause.object->index);
  }
  for (const CompiledClausePtr& operand : clause.operands) sight_objects(*operand, objects);
}

// The named posture (an index into the robot's postures) the arm of `hand` is at, or -1.
int named_posture(const RobotModel& robot, const AgentState& me, int hand) {
  const std::vector<int>& indices = robot.hands()[hand].arm_q_indices;
  for (std::size_t p = 0; p < robot.postures().size(); ++p) {
    const RobotPosture& posture = robot.postures()[p];
    if (posture.hand != hand) continue;
    bool same = true;
    for (std::size_t k = 0; k < indices.size() && same; ++k) {
      same = std::abs(me.joints[indices[k]] - posture.arm_values[k]) <= kPostureTolerance;
    }
    if (same) return static_cast<int>(p);
  }
  return -1;
}

// The hand of the acting robot holding `object`, or -1.
int holding_hand(const RobotModel& robot, const WorldState& world, int object, int agent) {
  const ObjectState& state = world.objects[object];
  if (state.holder != agent || state.hand < 0) return -1;
  return state.hand < static_cast<int>(robot.hands().size()) ? state.hand : -1;
}

// The objects that open goals want somewhere they are not: `O in R` facts, anywhere in a pending
// `finally`/`eventually` goal, that do not hold in `world`.
void objects_to_move(const CompiledClause& clause, const SceneModel& scene, const WorldState& world,
                     std::vector<int>& objects) {
  if (clause.kind == Clause::Kind::kFact) {
    if (clause.relation == Relation::kIn && clause.args[0].kind == EntityRef::Kind::kObject &&
        clause.args[0].index >= 0 && !fact_holds_in(clause, scene, world)) {
      objects.push_back(clause.args[0].index);
    }
    return;
  }
  for (const CompiledClausePtr& operand : clause.operands) {
    objects_to_move(*operand, scene, world, objects);
  }
}

// 1 when the goal forbids a sight of an object the robot carries, or is to carry (an open goal
// wants it elsewhere), and it is not carried in an arm at one of the robot's named postures, or
// only at one that failed to hide it (docs/planning.md, "The estimate"); else 0.
int concealment_steps(const GoalProgress& goal, const GoalTracker& goals, const SceneModel& scene,
                      const WorldState& world, int agent, const FailedConcealments& failed) {
  const RobotModel* robot = scene.agents[agent].robot.get();
  const std::vector<int> objects = hidden_objects(goal);
  if (robot == nullptr || robot->postures().empty() || objects.empty()) return 0;
  std::vector<int> moved;
  for (const GoalProgress& other : goals.goals()) {
    if (other.status != GoalStatus::kPending || !other.clause) continue;
    if (other.modality == Modality::kFinally || other.modality == Modality::kEventually) {
      objects_to_move(*other.clause, scene, world, moved);
    }
  }
  for (int object : objects) {
    const int hand = holding_hand(*robot, world, object, agent);
    if (hand < 0) {
      if (std::find(moved.begin(), moved.end(), object) != moved.end()) return 1;
      continue;
    }
    const int posture = named_posture(*robot, world.agents[agent], hand);
    if (posture < 0 || failed.count({object, hand, posture}) > 0) return 1;
  }
  return 0;
}

}  // namespace

std::vector<int> hidden_objects(const GoalProgress& goal) {
  std::vector<int> objects;
  if (goal.clause && forbids_being_seen(goal)) sight_objects(*goal.clause, objects);
  return objects;
}

Entities goal_entities(const SceneModel& scene, const GoalTracker& goals) {
  Entities entities;
  for (const GoalProgress& goal : goals.goals()) {
    if (goal.clause && goal.status == GoalStatus::kPending) collect(scene, *goal.clause, entities);
  }
  return entities;
}

void add_places_of_objects(const SceneModel& scene, const WorldState& world, int agent,
                           Entities& entities) {
  std::vector<int> regions;
  for (const auto& [kind, index] : entities) {
    if (kind != static_cast<int>(EntityRef::Kind::kObject) || world.objects[index].holder == agent)
      continue;
    regions.push_back(region_of(scene, world, EntityRef{EntityRef::Kind::kObject, index}));
  }
  for (int region : regions) {
    if (region >= 0) entities.insert({static_cast<int>(EntityRef::Kind::kRegion), region});
  }
}

bool relevant(const ActionType& type, const ActionParams& params, const SceneModel& scene,
              const Entities& entities, int agent, const WorldState& world) {
  const auto named = [&](int object) {
    return entities.count({static_cast<int>(EntityRef::Kind::kObject), object}) > 0;
  };
  for (const PortSpec& port : type.ports) {
    if (!params.has(port.key)) continue;
    const std::string& value = params.values().at(port.key);
    if (port.type == PortType::kHand) {
      const RobotModel* robot = scene.agents[agent].robot.get();
      const int hand = robot != nullptr ? robot->find_hand(value) : -1;
      if (hand < 0 || hand >= static_cast<int>(world.agents[agent].held.size())) continue;
      const int held = world.agents[agent].held[hand];
      if (held >= 0) {
        if (!named(held)) return false;
        continue;
      }
      bool something_to_take = false;
      for (int object = 0; object < static_cast<int>(world.objects.size()); ++object) {
        something_to_take |= named(object) && world.objects[object].holder != agent;
      }
      if (!something_to_take) return false;
      continue;
    }
    if (!names_goal_entity(value, port.type, scene, entities, agent)) return false;
  }
  return true;
}

int open_goal_steps(const SceneModel& scene, const GoalTracker& goals, const Mind& root,
                    const WorldState& world, int agent, const FailedConcealments& failed) {
  int total = 0;
  for (const GoalProgress& goal : goals.goals()) {
    if (goal.status == GoalStatus::kSatisfied || !goal.clause) continue;
    if (goal.modality == Modality::kAlways || goal.modality == Modality::kNever) {
      total += concealment_steps(goal, goals, scene, world, agent, failed);
      continue;
    }
    total += steps(*goal.clause, scene, root, world, agent);
  }
  return total;
}

bool learn_failed_concealments(const SceneModel& scene, const GoalTracker& goals,
                               const WorldState& world, int agent, FailedConcealments& failed) {
  const RobotModel* robot = scene.agents[agent].robot.get();
  if (robot == nullptr) return false;
  bool learnt = false;
  for (const GoalProgress& goal : goals.goals()) {
    if (goal.status != GoalStatus::kFailed) continue;
    for (int object : hidden_objects(goal)) {
      const int hand = holding_hand(*robot, world, object, agent);
      const int posture = hand < 0 ? -1 : named_posture(*robot, world.agents[agent], hand);
      if (posture >= 0) learnt |= failed.insert({object, hand, posture}).second;
    }
  }
  return learnt;
}

namespace {

// FNV-1a over quantised numbers.
struct Digest {
  std::uint64_t hash = 1469598103934665603ULL;
  void add(long long value) {
    for (int byte = 0; byte < 8; ++byte) {
      hash ^= static_cast<std::uint64_t>(value >> (8 * byte)) & 0xffU;
      hash *= 1099511628211ULL;
    }
  }
  void add(double value, double step) { add(static_cast<long long>(std::llround(value / step))); }
  void add(const Vec3& p) {
    add(p.x(), 0.01);
    add(p.y(), 0.01);
    add(p.z(), 0.01);
  }
};

void add_agents(const WorldState& world, bool gazes, Digest& d) {
  for (const AgentState& agent : world.agents) {
    d.add(static_cast<long long>(agent.present));
    d.add(agent.base.x, 0.01);
    d.add(agent.base.y, 0.01);
    d.add(agent.base.yaw, 0.01);
    if (gazes) d.add(agent.gaze_yaw, 0.01);
    for (Eigen::Index j = 0; j < agent.joints.size(); ++j) d.add(agent.joints[j], 0.01);
    for (int held : agent.held) d.add(static_cast<long long>(held));
  }
}

void add_objects(const WorldState& world, Digest& d) {
  for (const ObjectState& object : world.objects) {
    d.add(static_cast<long long>(object.present));
    d.add(static_cast<long long>(object.holder));
    d.add(static_cast<long long>(object.hand));
    d.add(object.pose.translation());
  }
}

}  // namespace

std::uint64_t world_key(const WorldState& world) {
  Digest d;
  add_agents(world, false, d);
  add_objects(world, d);
  return d.hash;
}

std::uint64_t failure_key(const std::string& type, const ActionParams& params,
                          std::uint64_t world) {
  Digest d;
  d.add(static_cast<long long>(world));
  for (const char c : type + "(" + params.to_string() + ")") d.add(static_cast<long long>(c));
  return d.hash;
}

std::uint64_t state_key(const WorldState& world, const GoalTracker& goals) {
  Digest d;
  add_agents(world, true, d);
  add_objects(world, d);
  for (const GoalProgress& goal : goals.goals()) {
    d.add(static_cast<long long>(goal.status));
    d.add(static_cast<long long>(goal.holds_now));
  }
  return d.hash;
}

}  // namespace selfsim::search_detail
