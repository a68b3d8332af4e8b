// The observer mode: events become walks, grasps and placements, frame by frame, minds watching.
#include "engine/replay/replay.hpp"

#include <algorithm>
#include <cmath>

#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "engine/model/bodies.hpp"
#include "engine/replay/places.hpp"
#include "engine/sight/perception.hpp"

namespace selfsim {
namespace {

constexpr double kReachDistance = 0.45;    // how close an agent walks to what it takes or puts
constexpr double kMaxEventSeconds = 3600;  // no event of a script takes an hour

[[noreturn]] void fail_at(const NameRef& ref, const std::string& message) {
  throw InputError({ref.place(), message, ref.source_line()});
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
  if (scene.find_door(name) >= 0) return "a door";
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

Observer::Observer(std::shared_ptr<const SceneModel> scene, WorldState initial, WalkPlanner* walks)
    : scene_(std::move(scene)), walks_(walks), world_(std::move(initial)) {
  for (std::size_t a = 0; a < world_.agents.size(); ++a) {
    const AgentModel& model = scene_->agents[a];
    const int hands = model.robot ? static_cast<int>(model.robot->hands().size()) : model.hands;
    if (static_cast<int>(world_.agents[a].held.size()) < hands) {
      world_.agents[a].held.resize(hands, -1);
    }
  }
  came_from_.resize(world_.agents.size());
  for (const AgentState& agent : world_.agents) rest_gaze_.push_back(agent.gaze_yaw);
  if (world_.doors_closed.size() != scene_->doors.size()) {
    world_.doors_closed.clear();
    for (const Door& door : scene_->doors) world_.doors_closed.push_back(door.closed ? 1 : 0);
  }
  const int root = scene_->root_agent >= 0 ? scene_->root_agent : Mind::kAllSeeing;
  root_ = Mind(*scene_, root, world_, scene_->mind_depth, InitialBeliefs::kOnlySelf);
  root_.expect_attention_rule(true);  // its people follow the attention rule, and know it
  perceive_all();
  history_.push_back({world_.frame, 0, "", root_});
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
  if (event.kind == Event::Kind::kOpens || event.kind == Event::Kind::kCloses) {
    if (scene.find_door(event.door.name) < 0) {
      std::vector<std::string> doors;
      for (const Door& door : scene.doors) doors.push_back(door.name);
      const std::string kind = kind_of_name(scene, event.door.name);
      if (!kind.empty())
        fail_at(event.door, quoted(event.door.name) + " is " + kind + ", not a door");
      fail_at(event.door,
              unknown_name("door", event.door.name) + did_you_mean(event.door.name, doors));
    }
    const Door& door = scene.doors[scene.find_door(event.door.name)];
    if (door.body < 0) {
      fail_at(event.door, "door " + quoted(door.name) +
                              " is an opening without a door body: there is nothing to " +
                              (event.kind == Event::Kind::kOpens ? "open" : "close"));
    }
    return;
  }
  if (event.kind != Event::Kind::kPicksUp)
    resolve(scene, event.region, false, false, true, "region");
  if (!event.to.name.empty()) {
    const int to = resolve(scene, event.to, false, false, true, "region").index;
    const int from = scene.find_region(event.region.name);
    if (region_within(scene, to, from)) {
      fail_at(event.to, quoted(event.to.name) + " is inside " + quoted(event.region.name) +
                            ", which the event leaves");
    }
  }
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
  const Mind& root = question.when == Question::When::kNow ? root_ : moment_of(question).root;
  const Mind* mind = follow_path(root, path);
  if (mind == nullptr) {
    fail_at(question.path.back(), "this question goes deeper than the scene's minds (mind_depth " +
                                      std::to_string(scene.mind_depth) + ")");
  }
  const int region = believed_region(scene, *mind, entity);
  return region >= 0 ? scene.regions[region].name : "unknown";
}

const Observer::Moment& Observer::moment_of(const Question& question) const {
  const NameRef where{"", question.when_place, question.source_line};
  switch (question.when) {
    case Question::When::kNow:
    case Question::When::kBeginning:
      break;
    case Question::When::kEvent:
      for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
        if (it->event == question.when_event) return *it;
      }
      fail_at(where, "no event " + quoted(question.when_event) + " has ended yet");
    case Question::When::kLine:
      for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
        if (it->line == question.when_line && !it->event.empty()) return *it;
      }
      fail_at(where, "no event of line " + std::to_string(question.when_line) + " has ended yet");
    case Question::When::kTime: {
      const auto frame =
          static_cast<std::int64_t>(std::llround(question.when_seconds * scene_->frame_rate));
      if (frame > world_.frame) {
        fail_at(where, "the replay's clock has not reached " +
                           format_number(question.when_seconds) + " s yet (it is at " +
                           format_number(time_seconds()) + " s)");
      }
      const Moment* latest = &history_.front();
      for (const Moment& moment : history_) {
        if (moment.frame <= frame) latest = &moment;
      }
      return *latest;
    }
  }
  return history_.front();
}

void Observer::check_moment(const EventScript& script, std::size_t before,
                            const Question& question) const {
  if (question.when != Question::When::kEvent && question.when != Question::When::kLine) return;
  for (std::size_t i = 0; i < before; ++i) {
    if (script.items[i].is_question) continue;
    const Event& event = script.events[script.items[i].index];
    if (question.when == Question::When::kEvent ? event.text == question.when_event
                                                : event.place.line == question.when_line)
      return;
  }
  const NameRef where{"", question.when_place, question.source_line};
  if (question.when == Question::When::kEvent)
    fail_at(where, "no event " + quoted(question.when_event) + " comes before this question");
  fail_at(where,
          "line " + std::to_string(question.when_line) + " holds no event before this question");
}

std::string Observer::ask(const std::string& text) const {
  const Question question = parse_question(text, SourcePlace{"<question>", 1, 1, ""});
  check_names(question);
  return answer(question);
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
  std::vector<std::pair<int, std::string>> ended;
  try {
    for (std::size_t i = 0; i < tasks_.size();) {
      if (advance(tasks_[i])) {
        ended.push_back({tasks_[i].place.line, tasks_[i].text});
        tasks_.erase(tasks_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
  } catch (const InputError&) {
    tasks_.clear();  // an event that cannot go on ends every running one: the caller is told
    throw;
  }
  attend();
  ++world_.frame;
  perceive_all();
  for (const auto& [line, text] : ended) history_.push_back({world_.frame, line, text, root_});
  if (ended.empty() &&
      std::binary_search(wanted_frames_.begin(), wanted_frames_.end(), world_.frame))
    history_.push_back({world_.frame, 0, "", root_});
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
  for (std::size_t i = 0; i < script.items.size(); ++i) {
    if (script.items[i].is_question)
      check_moment(script, i, script.questions[script.items[i].index]);
  }
  for (const Question& question : extra) check_moment(script, script.items.size(), question);
  // The times questions ask about: the root mind is kept as it is on each of those frames.
  for (const std::vector<Question>* questions : {&script.questions, &extra}) {
    for (const Question& question : *questions) {
      if (question.when != Question::When::kTime) continue;
      wanted_frames_.push_back(
          static_cast<std::int64_t>(std::llround(question.when_seconds * scene_->frame_rate)));
    }
  }
  std::sort(wanted_frames_.begin(), wanted_frames_.end());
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
