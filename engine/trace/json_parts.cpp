// The pieces of selfsim's JSON outputs: names, shapes, worlds, minds, goals, action records.
#include "engine/trace/json_parts.hpp"

#include <Eigen/Geometry>

#include "engine/model/mesh.hpp"

namespace selfsim {

using nlohmann::ordered_json;

ordered_json position_json(const Pose& pose) {
  const Vec3 p = pose.translation();
  return ordered_json::array({p.x(), p.y(), p.z()});
}

// Unit quaternion [w, x, y, z] of the pose's rotation.
ordered_json rotation_json(const Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  return ordered_json::array({q.w(), q.x(), q.y(), q.z()});
}

std::string agent_name(const SceneModel& scene, int agent) {
  if (agent < 0 || agent >= static_cast<int>(scene.agents.size())) return "";
  return scene.agents[agent].name;
}

std::string object_name(const SceneModel& scene, int object) {
  if (object < 0 || object >= static_cast<int>(scene.objects.size())) return "";
  return scene.objects[object].id;
}

ordered_json owner_json(const SceneModel& scene, const ShapeOwner& owner) {
  ordered_json out;
  switch (owner.kind) {
    case ShapeOwner::Kind::kStatic:
      out["kind"] = "static";
      out["name"] = owner.index < static_cast<int>(scene.bodies.size())
                        ? scene.bodies[owner.index].name
                        : std::to_string(owner.index);
      break;
    case ShapeOwner::Kind::kObject:
      out["kind"] = "object";
      out["name"] = object_name(scene, owner.index);
      break;
    case ShapeOwner::Kind::kAgent: {
      out["kind"] = "agent";
      out["name"] = agent_name(scene, owner.index);
      const AgentModel& model = scene.agents[owner.index];
      if (model.robot && owner.part < static_cast<int>(model.robot->links().size())) {
        out["part"] = model.robot->links()[owner.part].name;
      } else {
        out["part"] = owner.part == 0 ? "torso" : "head";
      }
      break;
    }
  }
  return out;
}

ordered_json shape_json(const SceneModel& scene, const PlacedShape& placed) {
  ordered_json out;
  out["owner"] = owner_json(scene, placed.owner);
  out["primitive"] = shape_kind_name(placed.shape.kind);
  switch (placed.shape.kind) {
    case ShapeKind::kBox:
      out["size"] = ordered_json::array(
          {placed.shape.size.x(), placed.shape.size.y(), placed.shape.size.z()});
      break;
    case ShapeKind::kSphere:
      out["radius"] = placed.shape.radius;
      break;
    case ShapeKind::kCylinder:
    case ShapeKind::kCapsule:
      out["radius"] = placed.shape.radius;
      out["length"] = placed.shape.length;
      break;
    case ShapeKind::kMesh: {
      // The bounding box, and how to place the file's vertices in the shape's frame.
      const TriangleMesh& mesh = *placed.shape.mesh;
      out["size"] = ordered_json::array(
          {placed.shape.size.x(), placed.shape.size.y(), placed.shape.size.z()});
      out["mesh"] = mesh.source;
      out["scale"] = ordered_json::array({mesh.scale.x(), mesh.scale.y(), mesh.scale.z()});
      out["offset"] = ordered_json::array({mesh.offset.x(), mesh.offset.y(), mesh.offset.z()});
      out["triangles"] = mesh.triangles.size();
      break;
    }
  }
  out["position"] = position_json(placed.pose);
  out["rotation"] = rotation_json(placed.pose);
  return out;
}

ordered_json world_json(const SceneModel& scene, const WorldState& world) {
  ordered_json out;
  out["frame"] = world.frame;
  ordered_json objects = ordered_json::array();
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const ObjectState& object = world.objects[i];
    objects.push_back({{"id", object_name(scene, static_cast<int>(i))},
                       {"present", object.present},
                       {"position", position_json(object.pose)},
                       {"rotation", rotation_json(object.pose)},
                       {"holder", agent_name(scene, object.holder)},
                       {"hand", scene.hand_name(object.holder, object.hand)}});
  }
  out["objects"] = objects;
  ordered_json agents = ordered_json::array();
  for (std::size_t i = 0; i < world.agents.size(); ++i) {
    const AgentState& agent = world.agents[i];
    ordered_json joints = ordered_json::array();
    for (Eigen::Index j = 0; j < agent.joints.size(); ++j) joints.push_back(agent.joints[j]);
    agents.push_back({{"name", agent_name(scene, static_cast<int>(i))},
                      {"present", agent.present},
                      {"base", {agent.base.x, agent.base.y, agent.base.yaw}},
                      {"joints", joints},
                      {"gaze_yaw", agent.gaze_yaw},
                      {"held", agent.held}});
  }
  out["agents"] = agents;
  return out;
}

ordered_json percepts_json(const SceneModel& scene, const Percepts& percepts) {
  ordered_json objects = ordered_json::array();
  for (const SeenObject& seen : percepts.objects) {
    objects.push_back(
        {{"object", object_name(scene, seen.object)}, {"visible_fraction", seen.visible_fraction}});
  }
  ordered_json agents = ordered_json::array();
  for (const SeenAgent& seen : percepts.agents) {
    agents.push_back(
        {{"agent", agent_name(scene, seen.agent)}, {"visible_fraction", seen.visible_fraction}});
  }
  ordered_json carries = ordered_json::array();
  for (const SeenHolding& seen : percepts.holdings) {
    carries.push_back({{"agent", agent_name(scene, seen.agent)},
                       {"hand", scene.hand_name(seen.agent, seen.hand)},
                       {"object", object_name(scene, seen.object)}});
  }
  return {{"objects", objects}, {"agents", agents}, {"carries", carries}};
}

ordered_json meta_json(const BeliefMeta& meta) {
  return {{"how", knowledge_name(meta.how)}, {"last_seen_frame", meta.last_seen_frame}};
}

ordered_json mind_json(const SceneModel& scene, const Mind& mind) {
  ordered_json out;
  out["owner"] = mind.owner() == Mind::kAllSeeing ? "" : agent_name(scene, mind.owner());
  out["levels"] = mind.levels();
  out["believed"] = world_json(scene, mind.believed());
  ordered_json objects = ordered_json::array();
  for (std::size_t i = 0; i < mind.believed().objects.size(); ++i) {
    objects.push_back(meta_json(mind.object_meta(static_cast<int>(i))));
  }
  out["object_beliefs"] = objects;
  ordered_json agents = ordered_json::array();
  for (std::size_t i = 0; i < mind.believed().agents.size(); ++i) {
    agents.push_back(meta_json(mind.agent_meta(static_cast<int>(i))));
  }
  out["agent_beliefs"] = agents;
  out["percepts"] = percepts_json(scene, mind.percepts());
  ordered_json models = ordered_json::array();
  for (const Mind& model : mind.models()) models.push_back(mind_json(scene, model));
  out["models"] = models;
  return out;
}

// What every modelled agent sees, each with its path from the root.
void sees_json(const SceneModel& scene, const Mind& mind, ordered_json path, ordered_json& out) {
  for (const Mind& model : mind.models()) {
    ordered_json here = path;
    here.push_back(agent_name(scene, model.owner()));
    ordered_json entry = {{"path", here}};
    entry.update(percepts_json(scene, model.percepts()));
    out.push_back(entry);
    sees_json(scene, model, here, out);
  }
}

ordered_json goals_json(const GoalTracker& goals) {
  ordered_json out = ordered_json::array();
  for (const GoalProgress& goal : goals.goals()) {
    out.push_back({{"goal", goal.text},
                   {"status", goal_status_name(goal.status)},
                   {"frame", goal.frame},
                   {"holds_now", goal.holds_now}});
  }
  return out;
}

ordered_json record_json(const ActionRecord& record) {
  ordered_json params = ordered_json::object();
  for (const auto& [key, value] : record.params.values()) params[key] = value;
  ordered_json out = {{"action", record.action},
                      {"params", params},
                      {"start_frame", record.start_frame},
                      {"end_frame", record.end_frame},
                      {"start_s", record.start_s},
                      {"end_s", record.end_s},
                      {"outcome", status_name(record.outcome)}};
  if (!record.reason.empty() && record.outcome == Status::kFailure) {
    out["reason"] = record.reason;
  }
  return out;
}

ordered_json statuses_json(const bt::Node& node) {
  ordered_json out = {{"type", bt::kind_name(node.kind())},
                      {"status", bt::status_name(node.status())}};
  if (!node.children().empty()) {
    ordered_json children = ordered_json::array();
    for (const std::unique_ptr<bt::Node>& child : node.children()) {
      children.push_back(statuses_json(*child));
    }
    out["children"] = children;
  }
  return out;
}

}  // namespace selfsim
