// The trace's sight: eyes, and the deciding sight lines found by walking each goal's clause down
// the tree of minds, cast again in the world each model's percepts are imagined from.
#include "engine/trace/sight_json.hpp"

#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "engine/goals/compile.hpp"
#include "engine/model/bodies.hpp"
#include "engine/sight/sight_lines.hpp"
#include "engine/sight/sight_world.hpp"
#include "engine/trace/json_parts.hpp"

namespace selfsim {

using nlohmann::ordered_json;

namespace {

ordered_json vector_json(const Vec3& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

SightWorld prepare(const SceneModel& scene, const WorldState& world) {
  Kinematics kinematics;
  compute_kinematics(scene, world, kinematics);
  return SightWorld(scene, world, std::move(kinematics));
}

// A mind reached by the walk: the mind, its path of agents from the root, and the mind whose
// believed world its percepts are imagined from (itself for the root's own sight).
struct Reached {
  const Mind* mind;
  std::vector<int> path;
  const Mind* source;
  std::vector<int> source_path;
};

class LineFinder {
 public:
  LineFinder(const SceneModel& scene, ordered_json& out) : scene_(scene), out_(out) {}

  void walk(const CompiledClause& clause, const Reached& at, const std::string& goal) {
    switch (clause.kind) {
      case Clause::Kind::kFact:
        return;
      case Clause::Kind::kNot:
      case Clause::Kind::kAnd:
      case Clause::Kind::kOr:
        for (const CompiledClausePtr& operand : clause.operands) walk(*operand, at, goal);
        return;
      case Clause::Kind::kAttitude:
        break;
    }
    for (int agent = 0; agent < static_cast<int>(scene_.agents.size()); ++agent) {
      const ResolvedSpecifier& who = clause.agent;
      const bool named = who.kind == ResolvedSpecifier::Kind::kAgent
                             ? who.agent == agent
                             : agent_is(scene_, agent, who.agent_kind);
      if (!named) continue;
      Reached model = at;
      if (agent != at.mind->owner()) {
        const Mind* next = at.mind->model_of(agent);
        if (next == nullptr) continue;
        model = Reached{next, at.path, at.mind, at.path};
        model.path.push_back(agent);
      }
      std::vector<EntityRef> targets;
      if (clause.object) {
        targets.push_back(*clause.object);
      } else if (!clause.operands.empty()) {
        fact_targets(*clause.operands[0], targets);
      }
      for (const EntityRef& target : targets) add_line(model, target, goal);
      const bool looks =
          clause.attitude == AttitudeKind::kSees || clause.attitude == AttitudeKind::kNotSees;
      if (!looks && !clause.operands.empty()) {
        walk(*clause.operands[0], model, goal);
        if (clause.attitude == AttitudeKind::kKnows) walk(*clause.operands[0], at, goal);
      }
    }
  }

 private:
  // What a clause is about, as far as seeing goes: a carried object, the objects and agents of
  // a fact (not regions), not looking inside attitudes (their own walk finds those).
  static void fact_targets(const CompiledClause& clause, std::vector<EntityRef>& out) {
    if (clause.kind == Clause::Kind::kAttitude) return;
    if (clause.kind != Clause::Kind::kFact) {
      for (const CompiledClausePtr& operand : clause.operands) fact_targets(*operand, out);
      return;
    }
    if (clause.relation == Relation::kCarries) {
      out.push_back(clause.args[1]);
      return;
    }
    for (const EntityRef& arg : clause.args) {
      if (arg.kind != EntityRef::Kind::kRegion) out.push_back(arg);
    }
  }

  SightWorld& world_of(const Reached& at) {
    auto found = worlds_.find(at.source_path);
    if (found != worlds_.end()) return *found->second;
    Kinematics kinematics;
    compute_kinematics(scene_, at.source->believed(), kinematics);
    auto prepared =
        std::make_unique<SightWorld>(scene_, at.source->believed(), std::move(kinematics));
    SightWorld& world = *prepared;
    worlds_.emplace(at.source_path, std::move(prepared));
    return world;
  }

  ordered_json names(const std::vector<int>& path) const {
    ordered_json out = ordered_json::array();
    for (int agent : path) out.push_back(agent_name(scene_, agent));
    return out;
  }

  void add_line(const Reached& at, const EntityRef& target, const std::string& goal) {
    if (target.kind == EntityRef::Kind::kRegion) return;
    const bool object = target.kind == EntityRef::Kind::kObject;
    const int observer = at.mind->owner();
    if (observer < 0 || (!object && target.index == observer)) return;
    if (!done_.insert({goal, at.path, {object, target.index}}).second) return;
    const ShapeOwner owner{object ? ShapeOwner::Kind::kObject : ShapeOwner::Kind::kAgent,
                           target.index, 0};
    SightWorld& world = world_of(at);
    const std::vector<TracedLine> lines = target_lines(world, observer, owner);
    if (lines.empty()) return;
    const Percepts& percepts = at.mind->percepts();
    const bool seen =
        object ? percepts.sees_object(target.index) : percepts.sees_agent(target.index);
    int visible = 0;
    for (const TracedLine& line : lines) visible += line.in_view && line.clear;
    // The line that tells the verdict: a visible one when seen, a hidden one when not, the
    // first (a shape's centre) when it will do.
    const TracedLine* chosen = &lines.front();
    for (const TracedLine& line : lines) {
      if ((line.in_view && line.clear) == seen) {
        chosen = &line;
        break;
      }
    }
    ordered_json entry;
    entry["path"] = names(at.path);
    entry["goal"] = goal;
    ordered_json aimed = owner_json(scene_, chosen->on);
    if (object) aimed.erase("part");
    entry["target"] = aimed;
    entry["world"] = names(at.source_path);
    entry["from"] = vector_json(chosen->from);
    entry["to"] = vector_json(chosen->to);
    entry["in_view"] = chosen->in_view;
    entry["visible"] = chosen->in_view && chosen->clear;
    if (chosen->clear) {
      entry["blocked_at"] = nullptr;
      entry["blocker"] = nullptr;
    } else {
      entry["blocked_at"] = vector_json(chosen->blocked_at);
      entry["blocker"] = owner_json(scene_, world.index().shapes()[chosen->blocker].owner);
    }
    entry["seen"] = seen;
    entry["visible_fraction"] = static_cast<double>(visible) / static_cast<double>(lines.size());
    out_.push_back(entry);
  }

  const SceneModel& scene_;
  ordered_json& out_;
  std::map<std::vector<int>, std::unique_ptr<SightWorld>> worlds_;
  std::set<std::tuple<std::string, std::vector<int>, std::pair<bool, int>>> done_;
};

}  // namespace

ordered_json eyes_json(const SceneModel& scene, const WorldState& world) {
  SightWorld prepared = prepare(scene, world);
  ordered_json out = ordered_json::array();
  for (int agent = 0; agent < static_cast<int>(world.agents.size()); ++agent) {
    if (!prepared.places(agent)) continue;
    const Viewpoint& view = prepared.viewpoint(agent);
    const Eigen::Matrix3d rotation = view.eye_from_world.linear().transpose();
    out.push_back({{"agent", agent_name(scene, agent)},
                   {"position", vector_json(view.eye)},
                   {"forward", vector_json(rotation.col(0))},
                   {"up", vector_json(rotation.col(2))},
                   {"fov_deg", scene.agents[agent].fov_horizontal_deg},
                   {"vfov_deg", scene.agents[agent].fov_vertical_deg},
                   {"range", scene.agents[agent].range},
                   {"head", owner_json(scene, view.head)["part"]}});
  }
  return out;
}

ordered_json sight_lines_json(const SceneModel& scene, const Mind& root, const GoalTracker& goals) {
  ordered_json out = ordered_json::array();
  LineFinder finder(scene, out);
  const Reached start{&root, {}, &root, {}};
  for (const GoalProgress& goal : goals.goals()) {
    if (goal.clause) finder.walk(*goal.clause, start, goal.text);
  }
  return out;
}

}  // namespace selfsim
