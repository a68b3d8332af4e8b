// The simulator's state, frames, report and trace as JSON (docs/simulator.md).
#include "engine/trace/trace.hpp"

#include "engine/goals/evaluate.hpp"
#include "engine/model/bodies.hpp"
#include "engine/trace/json_parts.hpp"
#include "engine/trace/sight_json.hpp"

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

ordered_json world_frame_json(const SceneModel& scene, const WorldState& world, const Mind& root,
                              const GoalTracker* goals) {
  ordered_json out;
  out["frame"] = world.frame;
  out["time_s"] = static_cast<double>(world.frame) / scene.frame_rate;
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
  out["eyes"] = eyes_json(scene, world);
  ordered_json sees = ordered_json::array();
  sees_json(scene, root, ordered_json::array(), sees);
  out["sees"] = sees;
  if (goals != nullptr) {
    out["sight_lines"] = sight_lines_json(scene, root, *goals);
    out["goals"] = goals_json(*goals);
  } else {
    out["sight_lines"] = ordered_json::array();
    out["goals"] = ordered_json::array();
  }
  return out;
}

ordered_json frame_json(const Simulator& simulator) {
  ordered_json out =
      world_frame_json(simulator.scene(), simulator.world(), simulator.mind(), &simulator.goals());
  out["time_s"] = simulator.time();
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

ordered_json trace_header(const SceneModel& scene, const std::string& agent,
                          const GoalTracker* goals, const TraceSettings& settings) {
  ordered_json out;
  out["format"] = "selfsim-trace";
  out["version"] = 2;
  out["kind"] = settings.kind;
  out["scene"] = scene.name;
  out["frame_rate"] = scene.frame_rate;
  out["agent"] = agent;
  if (goals != nullptr && !goals->goals().empty()) {
    ordered_json declared = ordered_json::array();
    for (const GoalProgress& goal : goals->goals()) {
      declared.push_back({{"goal", goal.text}, {"mode", to_string(goal.modality)}});
    }
    out["goals_declared"] = declared;
  }
  if (!settings.search.is_null()) out["search"] = settings.search;
  ordered_json statics = ordered_json::array();
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    PlacedShape placed;
    placed.shape = scene.bodies[i].shape;
    placed.pose = scene.bodies[i].pose;
    placed.owner = ShapeOwner{ShapeOwner::Kind::kStatic, static_cast<int>(i), 0};
    statics.push_back(shape_json(scene, placed));
  }
  out["static_shapes"] = statics;
  ordered_json regions = ordered_json::array();
  for (const Region& region : scene.regions) {
    ordered_json entry = {{"name", region.name}};
    entry.update(shape_json(scene, PlacedShape{region.shape, region.pose, {}}));
    entry.erase("owner");
    regions.push_back(entry);
  }
  out["regions"] = regions;
  return out;
}

namespace {

ordered_json simulator_header(const Simulator& simulator, const TraceSettings& settings) {
  return trace_header(simulator.scene(), agent_name(simulator.scene(), simulator.agent()),
                      &simulator.goals(), settings);
}

ordered_json records_json(const std::vector<ActionRecord>& actions) {
  ordered_json records = ordered_json::array();
  for (const ActionRecord& record : actions) records.push_back(record_json(record));
  return records;
}

}  // namespace

ordered_json TraceRecorder::trace_json(const Simulator& simulator,
                                       const std::vector<ActionRecord>& actions) const {
  ordered_json out = simulator_header(simulator, TraceSettings{});
  out["frames"] = frames_;
  out["actions"] = records_json(actions);
  out["goals"] = goals_json(simulator.goals());
  return out;
}

void TraceWriter::begin(const ordered_json& header) {
  if (begun_) return;
  std::string text = header.dump();
  text.pop_back();  // the closing brace: the members that follow are written as they come
  out_ << text << ",\"frames\":[";
  begun_ = true;
}

void TraceWriter::write_pending(bool last) {
  if (pending_.is_null()) return;
  const long long every = settings_.shapes_every < 1 ? 1 : settings_.shapes_every;
  const bool first = frames_written_ == 0;
  if (!last && !first && pending_["frame"].get<long long>() % every != 0) pending_.erase("shapes");
  if (frames_written_ > 0) out_ << ',';
  out_ << pending_.dump();
  ++frames_written_;
  pending_ = nullptr;
}

void TraceWriter::add_frame(ordered_json frame) {
  write_pending(false);
  pending_ = std::move(frame);
  ++frames_;
  // Every frame keeps its shapes: none is held back. Otherwise one is, until the next shows
  // whether it was the last (which keeps its shapes).
  if (settings_.shapes_every <= 1) write_pending(true);
}

bool TraceWriter::frame_done(const Simulator& simulator) {
  if (!begun_) begin(simulator_header(simulator, settings_));
  add_frame(frame_json(simulator));
  return true;
}

void TraceWriter::finish(const ordered_json& actions, const ordered_json& goals) {
  write_pending(true);
  out_ << "],\"actions\":" << actions.dump() << ",\"goals\":" << goals.dump() << '}';
}

void TraceWriter::finish(const Simulator& simulator, const std::vector<ActionRecord>& actions) {
  if (!begun_) begin(simulator_header(simulator, settings_));
  finish(records_json(actions), goals_json(simulator.goals()));
}

}  // namespace selfsim
