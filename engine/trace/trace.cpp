// The simulator's state, frames, report and trace as JSON (docs/simulator.md).
#include "engine/trace/trace.hpp"

#include "engine/goals/evaluate.hpp"
#include "engine/model/bodies.hpp"
#include "engine/trace/json_parts.hpp"

namespace selfsim {

using nlohmann::ordered_json;

ordered_json state_json(const Simulator& simulator) {
  ordered_json out;
  out["frame"] = simulator.frame();
  out["time_s"] = simulator.time();
  out["agent"] = agent_name(simulator.scene(), simulator.agent());
  out["mind"] = mind_json(simulator.scene(), simulator.mind());
  out["goals"] = goals_json(simulator.goals());
  out["goals_finished"] = simulator.goals_finished();
  out["tree"] =
      simulator.tree().empty() ? ordered_json(nullptr) : statuses_json(simulator.tree().root());
  return out;
}

ordered_json frame_json(const Simulator& simulator) {
  const SceneModel& scene = simulator.scene();
  const WorldState& world = simulator.world();
  ordered_json out;
  out["frame"] = world.frame;
  out["time_s"] = simulator.time();
  ordered_json shapes = ordered_json::array();
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    if (!world.objects[i].present) continue;
    shapes.push_back(shape_json(scene, object_shape(scene, world, static_cast<int>(i))));
  }
  std::vector<PlacedShape> bodies;
  for (std::size_t i = 0; i < world.agents.size(); ++i) {
    if (world.agents[i].present) append_agent_shapes(scene, world, static_cast<int>(i), bodies);
  }
  for (const PlacedShape& placed : bodies) shapes.push_back(shape_json(scene, placed));
  out["shapes"] = shapes;
  ordered_json holding = ordered_json::array();
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const ObjectState& object = world.objects[i];
    if (object.holder < 0) continue;
    holding.push_back({{"agent", agent_name(scene, object.holder)},
                       {"hand", scene.hand_name(object.holder, object.hand)},
                       {"object", object_name(scene, static_cast<int>(i))}});
  }
  out["holding"] = holding;
  ordered_json sees = ordered_json::array();
  sees_json(scene, simulator.mind(), ordered_json::array(), sees);
  out["sees"] = sees;
  out["goals"] = goals_json(simulator.goals());
  ordered_json running = ordered_json::array();
  for (const bt::ActionNode* node : simulator.tree().running_actions()) {
    running.push_back({{"action", node->action()}, {"params", node->params().to_string()}});
  }
  out["running"] = running;
  return out;
}

ordered_json report_json(const Simulator& simulator, const std::vector<ActionRecord>& actions) {
  const SceneModel& scene = simulator.scene();
  const WorldState& world = simulator.world();
  ordered_json out;
  const bt::Status status = simulator.tree().status();
  out["status"] = simulator.tree().empty() ? "no_tree" : bt::status_name(status);
  if (status == bt::Status::kFailure) out["reason"] = simulator.tree().failure_reason();
  out["frames"] = world.frame;
  out["time_s"] = simulator.time();
  ordered_json records = ordered_json::array();
  for (const ActionRecord& record : actions) records.push_back(record_json(record));
  out["actions"] = records;
  ordered_json objects = ordered_json::array();
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const ObjectState& object = world.objects[i];
    const int region =
        region_of(scene, world, EntityRef{EntityRef::Kind::kObject, static_cast<int>(i)});
    objects.push_back({{"id", object_name(scene, static_cast<int>(i))},
                       {"region", region >= 0 ? scene.regions[region].name : ""},
                       {"holder", agent_name(scene, object.holder)},
                       {"hand", scene.hand_name(object.holder, object.hand)},
                       {"position", position_json(object.pose)}});
  }
  ordered_json agents = ordered_json::array();
  for (std::size_t i = 0; i < world.agents.size(); ++i) {
    const AgentState& agent = world.agents[i];
    const int region =
        region_of(scene, world, EntityRef{EntityRef::Kind::kAgent, static_cast<int>(i)});
    agents.push_back({{"name", agent_name(scene, static_cast<int>(i))},
                      {"region", region >= 0 ? scene.regions[region].name : ""},
                      {"base", {agent.base.x, agent.base.y, agent.base.yaw}}});
  }
  out["final"] = {{"objects", objects}, {"agents", agents}};
  out["goals"] = goals_json(simulator.goals());
  return out;
}

void TraceRecorder::clear() { frames_.clear(); }

bool TraceRecorder::frame_done(const Simulator& simulator) {
  frames_.push_back(frame_json(simulator));
  return true;
}

namespace {

// The trace's opening members, before `frames`.
ordered_json trace_header(const Simulator& simulator) {
  const SceneModel& scene = simulator.scene();
  ordered_json out;
  out["format"] = "selfsim-trace";
  out["version"] = 1;
  out["scene"] = scene.name;
  out["frame_rate"] = scene.frame_rate;
  out["agent"] = agent_name(scene, simulator.agent());
  ordered_json statics = ordered_json::array();
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    PlacedShape placed;
    placed.shape = scene.bodies[i].shape;
    placed.pose = scene.bodies[i].pose;
    placed.owner = ShapeOwner{ShapeOwner::Kind::kStatic, static_cast<int>(i), 0};
    statics.push_back(shape_json(scene, placed));
  }
  out["static_shapes"] = statics;
  return out;
}

ordered_json records_json(const std::vector<ActionRecord>& actions) {
  ordered_json records = ordered_json::array();
  for (const ActionRecord& record : actions) records.push_back(record_json(record));
  return records;
}

}  // namespace

ordered_json TraceRecorder::trace_json(const Simulator& simulator,
                                       const std::vector<ActionRecord>& actions) const {
  ordered_json out = trace_header(simulator);
  out["frames"] = frames_;
  out["actions"] = records_json(actions);
  return out;
}

void TraceWriter::begin(const Simulator& simulator) {
  std::string header = trace_header(simulator).dump();
  header.pop_back();  // the closing brace: the members that follow are written as they come
  out_ << header << ",\"frames\":[";
  begun_ = true;
}

bool TraceWriter::frame_done(const Simulator& simulator) {
  if (!begun_) begin(simulator);
  if (frames_ > 0) out_ << ',';
  out_ << frame_json(simulator).dump();
  ++frames_;
  return true;
}

void TraceWriter::finish(const Simulator& simulator, const std::vector<ActionRecord>& actions) {
  if (!begun_) begin(simulator);
  out_ << "],\"actions\":" << records_json(actions).dump() << '}';
}

}  // namespace selfsim
