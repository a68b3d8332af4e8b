// The observer mode: events become walks, grasps and placements, frame by frame, minds watching.
#include "engine/replay/replay.hpp"

#include <algorithm>
#include <cmath>

#include "dsl/names.hpp"
#include "engine/model/bodies.hpp"
#include "engine/replay/places.hpp"
#include "engine/sight/perception.hpp"

namespace selfsim {
namespace {

constexpr double kReachDistance = 0.45;    // how close an agent walks to what it takes or puts
constexpr double kMaxEventSeconds = 3600;  // no event of a script takes an hour

[[noreturn]] void fail_at(const NameRef& ref, const std::string& message) {
  throw InputError({ref.place, message, ref.source_line});
}

std::vector<std::string> names_of(const SceneModel& scene, bool objects, bool agents,
                                  bool regions) {
  std::vector<std::string> names;
  const auto add = [&](const std::vector<std::string>& more) {
    names.insert(names.end(), more.begin(), more.end());
  };
  if (objects) add(scene.object_names());
  if (agents) add(scene.agent_names());
  if (regions) add(scene.region_names());
  return names;
}

/// What a name is in the scene, for messages: "an object", "an agent", "a region" or "".
std::string kind_of_name(const SceneModel& scene, const std::string& name) {
  if (scene.find_object(name) >= 0) return "an object";
  if (scene.find_agent(name) >= 0) return "an agent";
  if (scene.find_region(name) >= 0) return "a region";
  return "";
}

/// Resolves a name to an entity of the wanted kinds, or throws with "did you mean".
EntityRef resolve(const SceneModel& scene, const NameRef& ref, bool objects, bool agents,
                  bool regions, const std::string& wanted) {
  if (objects) {
    if (int o = scene.find_object(ref.name); o >= 0) return {EntityRef::Kind::kObject, o};
  }
  if (agents) {
    if (int a = scene.find_agent(ref.name); a >= 0) return {EntityRef::Kind::kAgent, a};
  }
  if (regions) {
    if (int r = scene.find_region(ref.name); r >= 0) return {EntityRef::Kind::kRegion, r};
  }
  const std::string kind = kind_of_name(scene, ref.name);
  if (!kind.empty())
    fail_at(ref, quoted(ref.name) + " is " + kind + ", not " + with_article(wanted));
  fail_at(ref, unknown_name(wanted, ref.name) +
                   did_you_mean(ref.name, names_of(scene, objects, agents, regions)));
}

}  // namespace

Observer::Observer(std::shared_ptr<const SceneModel> scene, WorldState initial)
    : scene_(std::move(scene)), world_(std::move(initial)) {
  for (std::size_t a = 0; a < world_.agents.size(); ++a) {
    const AgentModel& model = scene_->agents[a];
    const int hands = model.robot ? static_cast<int>(model.robot->hands().size()) : model.hands;
    if (static_cast<int>(world_.agents[a].held.size()) < hands) {
      world_.agents[a].held.resize(hands, -1);
    }
  }
  came_from_.resize(world_.agents.size());
  entered_.assign(world_.agents.size(), -1);
  for (std::size_t a = 0; a < world_.agents.size(); ++a) came_from_[a] = world_.agents[a].base;
  const int root = scene_->root_agent >= 0 ? scene_->root_agent : Mind::kAllSeeing;
  root_ = Mind(*scene_, root, world_, scene_->mind_depth, InitialBeliefs::kOnlySelf);
  perceive_all();
}

void Observer::perceive_all() {
  apply_holding(*scene_, world_);
  const SightIndex index(world_shapes(*scene_, world_));
  root_.update(*scene_, world_, index);
  if (frame_hook_) frame_hook_(*this);
}

void Observer::check_names(const Event& event) const {
  const SceneModel& scene = *scene_;
  const bool placing = event.kind == Event::Kind::kIsIn;
  resolve(scene, event.actor, placing, true, false, placing ? "object or agent" : "agent");
  if (event.kind == Event::Kind::kMoves || event.kind == Event::Kind::kPicksUp ||
      event.kind == Event::Kind::kPutsIn) {
    resolve(scene, event.object, true, false, false, "object");
  }
  if (event.kind != Event::Kind::kPicksUp)
    resolve(scene, event.region, false, false, true, "region");
}

void Observer::check_names(const Question& question) const {
  const SceneModel& scene = *scene_;
  if (question.kind == Question::Kind::kClause) {
    answer(question);  // compiles the clause: names and depth
    return;
  }
  int levels = 0;
  int previous = root_.owner();
  for (const NameRef& ref : question.path) {
    const int agent = resolve(scene, ref, false, true, false, "agent").index;
    if (agent != previous) ++levels;
    previous = agent;
    if (levels > scene.mind_depth) {
      fail_at(ref, "this question goes " + std::to_string(levels) +
                       " minds deep, but the scene's minds go " + std::to_string(scene.mind_depth) +
                       " deep (mind_depth)");
    }
  }
  resolve(scene, question.object, true, true, false, "object or agent");
}

std::string Observer::answer(const Question& question) const {
  const SceneModel& scene = *scene_;
  if (question.kind == Question::Kind::kClause) {
    try {
      const CompiledClausePtr clause = compile_clause(*question.clause, scene, root_.owner());
      return holds(*clause, scene, root_) ? "yes" : "no";
    } catch (const InputError& error) {
      Diagnostic diagnostic = error.diagnostic();
      if (diagnostic.source_line.empty() && diagnostic.place.line == question.place.line) {
        diagnostic.source_line = question.source_line;
      }
      throw InputError(diagnostic);
    }
  }
  std::vector<int> path;
  for (const NameRef& ref : question.path) {
    path.push_back(resolve(scene, ref, false, true, false, "agent").index);
  }
  const EntityRef entity = resolve(scene, question.object, true, true, false, "object or agent");
  const Mind* mind = follow_path(root_, path);
  if (mind == nullptr) {
    fail_at(question.path.back(), "this question goes deeper than the scene's minds (mind_depth " +
                                      std::to_string(scene.mind_depth) + ")");
  }
  const int region = believed_region(scene, *mind, entity);
  return region >= 0 ? scene.regions[region].name : "unknown";
}

std::string Observer::ask(const std::string& text) const {
  const Question question = parse_question(text, SourcePlace{"<question>", 1, 1, ""});
  check_names(question);
  return answer(question);
}

bool Observer::agent_inside(int agent, int region) const {
  const int now = region_of(*scene_, world_, {EntityRef::Kind::kAgent, agent});
  for (int r = now, guard = 0; r >= 0 && guard < 1000; r = scene_->regions[r].parent, ++guard) {
    if (r == region) return true;
  }
  return false;
}

bool Observer::busy(int agent) const {
  for (const Task& task : tasks_) {
    if (agent >= 0 && task.agent == agent) return true;
  }
  return false;
}

void Observer::start(const Event& event) {
  const SceneModel& scene = *scene_;
  Task task;
  task.place = event.place;
  task.source_line = event.actor.source_line;
  using K = Step::Kind;
  const int region =
      event.kind == Event::Kind::kPicksUp ? -1 : scene.find_region(event.region.name);
  const int object = event.object.name.empty() ? -1 : scene.find_object(event.object.name);
  if (event.kind == Event::Kind::kIsIn) {
    const int placed = scene.find_object(event.actor.name);
    task.agent = placed >= 0 ? -1 : scene.find_agent(event.actor.name);
    task.steps.push_back({K::kPlace, placed, region});
  } else {
    task.agent = scene.find_agent(event.actor.name);
  }
  if (task.agent >= 0) {
    task.home = world_.agents[task.agent].base;
    task.home_gaze = world_.agents[task.agent].gaze_yaw;
  }
  const int agent = task.agent;
  switch (event.kind) {
    case Event::Kind::kEnters: {
      const AgentState& state = world_.agents[agent];
      const Eigen::Vector2d here(state.base.x, state.base.y);
      if (!agent_inside(agent, region)) {
        came_from_[agent] = state.base;
        entered_[agent] = region;
        task.steps.push_back({K::kWalkToPoint, -1, -1, door_point(scene, region, here)});
      }
      task.steps.push_back({K::kWalkToSpot, -1, region});
      break;
    }
    case Event::Kind::kExits: {
      if (!agent_inside(agent, region)) {
        const int now = region_of(scene, world_, {EntityRef::Kind::kAgent, agent});
        fail_at(event.actor, event.actor.name + " is not in " + event.region.name + " (but in " +
                                 (now >= 0 ? scene.regions[now].name : "no region") + ")");
      }
      if (entered_[agent] == region) {
        task.home = came_from_[agent];
      } else {
        // It never walked in: it walks straight out, a metre past the region's edge.
        const Region& r = scene.regions[region];
        const Eigen::Vector2d here(world_.agents[agent].base.x, world_.agents[agent].base.y);
        Eigen::Vector2d away = here - centre_of(r);
        if (away.squaredNorm() < 1e-12) away = Eigen::Vector2d(0, -1);
        away.normalize();
        const Eigen::Vector2d half = planar_half_extents(r);
        const double reach = std::abs(away.x()) * half.x() + std::abs(away.y()) * half.y();
        const Eigen::Vector2d out = centre_of(r) + away * (reach + 1.0);
        task.home = Pose2{out.x(), out.y(), std::atan2(away.y(), away.x())};
      }
      task.home_gaze = task.home.yaw;
      entered_[agent] = -1;
      task.steps.push_back(
          {K::kWalkToPoint, -1, -1, door_point(scene, region, {task.home.x, task.home.y})});
      task.steps.push_back({K::kWalkBack, -1, -1});
      break;
    }
    case Event::Kind::kIsIn:
      if (agent >= 0) {
        came_from_[agent] = world_.agents[agent].base;
        entered_[agent] = region;
      }
      break;
    case Event::Kind::kMoves:
      task.steps = {{K::kWalkToObject, object, -1},
                    {K::kPick, object, -1},
                    {K::kWalkToDrop, object, region},
                    {K::kPut, object, region},
                    {K::kWalkBack, -1, -1}};
      break;
    case Event::Kind::kPicksUp:
      task.steps = {{K::kWalkToObject, object, -1}, {K::kPick, object, -1}, {K::kWalkBack, -1, -1}};
      break;
    case Event::Kind::kPutsIn:
      task.steps = {
          {K::kWalkToDrop, object, region}, {K::kPut, object, region}, {K::kWalkBack, -1, -1}};
      break;
  }
  tasks_.push_back(std::move(task));
}

bool Observer::advance(Task& task) {
  const SceneModel& scene = *scene_;
  if (task.next >= task.steps.size()) return true;
  const Step& step = task.steps[task.next];
  const NameRef where{"", task.place, task.source_line};
  // Walks toward moving things could in principle chase each other: no event runs for ever.
  if (++task.frames > static_cast<std::int64_t>(kMaxEventSeconds * scene.frame_rate)) {
    fail_at(where, "this event has not ended after " +
                       std::to_string(static_cast<int>(kMaxEventSeconds)) +
                       " s of simulated time (is an agent chasing a moving object?)");
  }
  using K = Step::Kind;
  if (step.kind == K::kPlace) {
    if (task.agent >= 0) {
      AgentState& agent = world_.agents[task.agent];
      const Eigen::Vector2d spot = standing_spot(scene, step.region, task.agent);
      const double yaw = heading(spot, centre_of(scene.regions[step.region]));
      agent.base = Pose2{spot.x(), spot.y(), yaw};
      agent.gaze_yaw = yaw;
    } else {
      ObjectState& object = world_.objects[step.object];
      if (object.holder >= 0) world_.agents[object.holder].held[object.hand] = -1;
      object.holder = object.hand = -1;
      object.present = true;
      object.pose = Pose::Identity();
      object.pose.translation() = drop_point(scene, step.region, step.object);
    }
    return ++task.next >= task.steps.size();
  }
  AgentState& agent = world_.agents[task.agent];
  const std::string& name = scene.agents[task.agent].name;
  if (step.kind == K::kPick) {
    ObjectState& object = world_.objects[step.object];
    const std::string& id = scene.objects[step.object].id;
    if (object.holder != task.agent) {
      if (object.holder >= 0) {
        fail_at(where, id + " is held by " + scene.agents[object.holder].name + ", so " + name +
                           " cannot pick it up");
      }
      const auto free = std::find(agent.held.begin(), agent.held.end(), -1);
      if (free == agent.held.end()) fail_at(where, name + "'s hands are full");
      *free = step.object;
      object.holder = task.agent;
      object.hand = static_cast<int>(free - agent.held.begin());
      object.present = true;
    }
    return ++task.next >= task.steps.size();
  }
  if (step.kind == K::kPut) {
    ObjectState& object = world_.objects[step.object];
    if (object.holder != task.agent) {
      fail_at(where, name + " does not hold " + scene.objects[step.object].id);
    }
    agent.held[object.hand] = -1;
    object.holder = object.hand = -1;
    object.pose = Pose::Identity();
    object.pose.translation() = drop_point(scene, step.region, step.object);
    return ++task.next >= task.steps.size();
  }
  // A walk: one frame's worth of walking toward the target.
  const Eigen::Vector2d here(agent.base.x, agent.base.y);
  Eigen::Vector2d target;
  double stop = 0;
  switch (step.kind) {
    case K::kWalkToPoint:
      target = step.point;
      break;
    case K::kWalkToSpot:
      target = standing_spot(scene, step.region, task.agent);
      break;
    case K::kWalkToObject:
      target = world_.objects[step.object].pose.translation().head<2>();
      stop = kReachDistance;
      break;
    case K::kWalkToDrop:
      if (world_.objects[step.object].holder != task.agent) {
        fail_at(where, name + " does not hold " + scene.objects[step.object].id);
      }
      target = drop_point(scene, step.region, step.object).head<2>();
      stop = kReachDistance;
      break;
    default:
      target = Eigen::Vector2d(task.home.x, task.home.y);
      break;
  }
  const double stride = kWalkingSpeed / scene.frame_rate;
  const double distance = (target - here).norm();
  if (distance > stop + 1e-9) {
    const double yaw = heading(here, target);
    const double advance_by = std::min(stride, distance - stop);
    const Eigen::Vector2d next = here + (target - here) / distance * advance_by;
    agent.base = Pose2{next.x(), next.y(), yaw};
    agent.gaze_yaw = yaw;
    if (distance - stop > stride + 1e-9) return false;
  }
  // Arrived: face the room's centre, or turn back as it stood before.
  if (step.kind == K::kWalkToSpot) {
    const double yaw = heading(target, centre_of(scene.regions[step.region]));
    agent.base.yaw = yaw;
    agent.gaze_yaw = yaw;
  } else if (step.kind == K::kWalkBack) {
    agent.base.yaw = task.home.yaw;
    agent.gaze_yaw = task.home_gaze;
  }
  return ++task.next >= task.steps.size();
}

void Observer::limit_frames(std::int64_t frames) {
  frame_limit_ = frames < 0 ? -1 : frames_simulated_ + frames;
}

void Observer::frame() {
  if (frame_limit_ >= 0 && frames_simulated_ >= frame_limit_) {
    tasks_.clear();
    throw InputError({SourcePlace{},
                      "the events need more than the " + std::to_string(frame_limit_) +
                          " simulated frames allowed",
                      ""});
  }
  ++frames_simulated_;
  try {
    for (std::size_t i = 0; i < tasks_.size();) {
      if (advance(tasks_[i])) {
        tasks_.erase(tasks_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
  } catch (const InputError&) {
    tasks_.clear();  // an event that cannot go on ends every running one: the caller is told
    throw;
  }
  // Agents whose gaze tracks another turn their heads toward it while they stand still.
  for (std::size_t a = 0; a < world_.agents.size(); ++a) {
    const Gaze& gaze = scene_->agents[a].gaze;
    if (gaze.mode != Gaze::Mode::kTrack || gaze.target < 0 || busy(static_cast<int>(a))) continue;
    const AgentState& target = world_.agents[gaze.target];
    AgentState& agent = world_.agents[a];
    agent.gaze_yaw = heading({agent.base.x, agent.base.y}, {target.base.x, target.base.y});
  }
  ++world_.frame;
  perceive_all();
}

void Observer::run_event(const Event& event) {
  check_names(event);
  while (!tasks_.empty()) frame();
  start(event);
  while (!tasks_.empty()) frame();
}

void Observer::run_events(const std::string& text) {
  const EventScript script = parse_event_script(text, "<events>");
  if (!script.questions.empty()) {
    const Question& question = script.questions.front();
    throw InputError(
        {question.place, "questions are asked with ask(), not run", question.source_line});
  }
  for (const Event& event : script.events) check_names(event);
  for (const Event& event : script.events) run_event(event);
}

void Observer::observe(const WorldState& snapshot) {
  const std::int64_t next = world_.frame + 1;
  world_ = snapshot;
  world_.frame = std::max(snapshot.frame, next);
  perceive_all();
}

std::vector<QuestionAnswer> Observer::replay(const EventScript& script,
                                             const std::vector<Question>& extra) {
  for (const Event& event : script.events) check_names(event);
  for (const Question& question : script.questions) check_names(question);
  for (const Question& question : extra) check_names(question);
  std::vector<QuestionAnswer> answers;
  for (const ScriptItem& item : script.items) {
    if (item.is_question) {
      while (!tasks_.empty()) frame();
      const Question& question = script.questions[item.index];
      answers.push_back({question.text, answer(question)});
      continue;
    }
    const Event& event = script.events[item.index];
    if (event.at_seconds) {
      const auto due =
          static_cast<std::int64_t>(std::llround(*event.at_seconds * scene_->frame_rate));
      // Nothing moves while nothing runs: once every earlier event has ended (perhaps only
      // after some frames), jump to the frame before the event's time.
      while (world_.frame < due) {
        if (tasks_.empty() && world_.frame < due - 1) world_.frame = due - 1;
        frame();
      }
      const int actor = scene_->find_agent(event.actor.name);
      while (busy(actor)) frame();
    } else {
      while (!tasks_.empty()) frame();
    }
    start(event);
  }
  while (!tasks_.empty()) frame();
  for (const Question& question : extra) answers.push_back({question.text, answer(question)});
  return answers;
}

}  // namespace selfsim
