// The observer mode's events as steps: planned walks, looking round, grasps, puts, doors, and
// where people look while they stand (the attention rule of docs/events.md).
#include <algorithm>
#include <cmath>

#include "dsl/names.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/model/bodies.hpp"
#include "engine/replay/places.hpp"
#include "engine/replay/replay.hpp"

namespace selfsim {
namespace {

constexpr double kReachDistance = 0.45;    // how close an agent walks to what it takes or puts
constexpr double kMaxEventSeconds = 3600;  // no event of a script takes an hour
constexpr int kMostReplans = 100;          // walks toward something that keeps moving
constexpr double kGiveWaySeconds = 1.0;    // how long a walker waits for another to pass

[[noreturn]] void fail_at(const NameRef& ref, const std::string& message) {
  throw InputError({ref.place(), message, ref.source_line()});
}

// Where someone stands to reach what is at `at`: round it, the side facing `from` first, then
// further out (a robot's arms keep its base further off than a person's).
std::vector<Eigen::Vector2d> reach_places(const Eigen::Vector2d& at, const Eigen::Vector2d& from) {
  std::vector<Eigen::Vector2d> places;
  for (const double distance : {kReachDistance, kReachDistance + 0.3, kReachDistance + 0.6}) {
    const std::vector<Eigen::Vector2d> ring = points_round(at, from, distance);
    places.insert(places.end(), ring.begin(), ring.end());
  }
  return places;
}

bool moves_an_object(Event::Kind kind) {
  return kind == Event::Kind::kMoves || kind == Event::Kind::kPicksUp ||
         kind == Event::Kind::kPutsIn;
}

}  // namespace

bool Observer::agent_inside(int agent, int region) const {
  const int now = region_of(*scene_, world_, {EntityRef::Kind::kAgent, agent});
  return now >= 0 && region_within(*scene_, now, region);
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
  task.source_line = event.actor.source_line();
  task.text = event.text;
  task.kind = event.kind;
  using K = Step::Kind;
  using G = Step::Goal;
  const bool has_region = !event.region.name.empty();
  const int region = has_region ? scene.find_region(event.region.name) : -1;
  const int object = event.object.name.empty() ? -1 : scene.find_object(event.object.name);
  if (event.kind == Event::Kind::kIsIn) {
    const int placed = scene.find_object(event.actor.name);
    task.agent = placed >= 0 ? -1 : scene.find_agent(event.actor.name);
    Step place;
    place.kind = K::kPlace;
    place.object = placed;
    place.region = region;
    task.steps.push_back(place);
  } else {
    task.agent = scene.find_agent(event.actor.name);
  }
  const int agent = task.agent;
  if (agent >= 0) {
    task.home = world_.agents[agent].base;
    task.home_gaze = world_.agents[agent].gaze_yaw;
  }
  const auto walk_to = [&task](G goal, int target_object = -1, int target_region = -1) {
    Step step;
    step.kind = K::kWalk;
    step.goal = goal;
    step.object = target_object;
    step.region = target_region;
    task.steps.push_back(step);
  };
  const auto look_round = [&task](int in_region) {
    Step step;
    step.kind = K::kLookRound;
    step.region = in_region;
    task.steps.push_back(step);
  };
  switch (event.kind) {
    case Event::Kind::kEnters:
    case Event::Kind::kGoesTo:
      if (!agent_inside(agent, region)) came_from_[agent][region] = world_.agents[agent].base;
      walk_to(G::kPlaceIn, -1, region);
      look_round(region);
      break;
    case Event::Kind::kExits: {
      if (!agent_inside(agent, region)) {
        const int now = region_of(scene, world_, {EntityRef::Kind::kAgent, agent});
        fail_at(event.actor, quoted(event.actor.name) + " is not in " + quoted(event.region.name) +
                                 " (but in " +
                                 (now >= 0 ? quoted(scene.regions[now].name) : "no region") + ")");
      }
      task.leaves = region;
      // Out to the space outside the room: the named place, else the region enclosing it.
      const int to =
          event.to.name.empty() ? scene.regions[region].parent : scene.find_region(event.to.name);
      const auto came = came_from_[agent].find(region);
      const bool back = came != came_from_[agent].end() &&
                        floor_region(scene, {came->second.x, came->second.y}) == to;
      // Kept before the loop below erases it (with every region inside the one left).
      const Pose2 came_pose = back ? came->second : Pose2{};
      for (auto it = came_from_[agent].begin(); it != came_from_[agent].end();) {
        it = region_within(scene, it->first, region) ? came_from_[agent].erase(it) : std::next(it);
      }
      if (back) {
        // It goes back to where it stood before it came in.
        task.home = came_pose;
        task.home_gaze = task.home.yaw;
        walk_to(G::kHome);
      } else if (to >= 0) {
        walk_to(G::kPlaceIn, -1, to);
        look_round(to);
      } else {
        const Eigen::Vector2d here(world_.agents[agent].base.x, world_.agents[agent].base.y);
        Step step;
        step.kind = K::kWalk;
        step.goal = G::kPoint;
        step.point = outside_door(scene, region, here);
        step.face = heading(centre_of(scene.regions[region]), step.point);
        task.steps.push_back(step);
      }
      break;
    }
    case Event::Kind::kIsIn:
      if (agent >= 0) came_from_[agent][region] = world_.agents[agent].base;
      break;
    case Event::Kind::kMoves:
      walk_to(G::kObject, object);
      task.steps.push_back({K::kPick, G::kHome, object});
      walk_to(G::kDrop, object, region);
      task.steps.push_back({K::kPut, G::kHome, object, region});
      walk_to(G::kHome);
      break;
    case Event::Kind::kPicksUp:
      walk_to(G::kObject, object);
      task.steps.push_back({K::kPick, G::kHome, object});
      walk_to(G::kHome);
      break;
    case Event::Kind::kPutsIn:
      walk_to(G::kDrop, object, region);
      task.steps.push_back({K::kPut, G::kHome, object, region});
      walk_to(G::kHome);
      break;
    case Event::Kind::kOpens:
    case Event::Kind::kCloses: {
      Step side;
      side.kind = K::kWalk;
      side.goal = G::kDoorSide;
      side.door = scene.find_door(event.door.name);
      task.steps.push_back(side);
      Step door = side;
      door.kind = K::kDoor;
      door.close = event.kind == Event::Kind::kCloses;
      task.steps.push_back(door);
      break;
    }
  }
  tasks_.push_back(std::move(task));
}

void Observer::plan_walk(Task& task, const Step& step) {
  const SceneModel& scene = *scene_;
  const AgentState& agent = world_.agents[task.agent];
  const Eigen::Vector2d here(agent.base.x, agent.base.y);
  const NameRef where{"", task.place, task.source_line};
  const std::string& name = scene.agents[task.agent].name;
  using G = Step::Goal;
  std::vector<Eigen::Vector2d> goals;
  std::string what;
  switch (step.goal) {
    case G::kPlaceIn:
      goals = standing_places(scene, step.region, task.agent);
      what = "a place in " + quoted(scene.regions[step.region].name);
      break;
    case G::kObject: {
      const Eigen::Vector2d at = world_.objects[step.object].pose.translation().head<2>();
      goals = reach_places(at, here);
      what = "within reach of " + quoted(scene.objects[step.object].id);
      break;
    }
    case G::kDrop: {
      if (world_.objects[step.object].holder != task.agent) {
        fail_at(where, quoted(name) + " does not hold " + quoted(scene.objects[step.object].id));
      }
      const Eigen::Vector2d at = drop_point(scene, step.region, step.object).head<2>();
      goals = reach_places(at, here);
      what = "within reach of " + quoted(scene.regions[step.region].name);
      break;
    }
    case G::kPoint:
      goals = {step.point};
      what = "the point outside its door";
      break;
    case G::kDoorSide: {
      const Door& door = scene.doors[step.door];
      goals = {door_side(door, here)};
      what = "door " + quoted(door.name);
      break;
    }
    case G::kHome:
      goals = {Eigen::Vector2d(task.home.x, task.home.y)};
      what = "where it stood before";
      break;
  }
  StraightWalks straight;
  WalkPlanner& planner = walks_ != nullptr ? *walks_ : straight;
  WalkPlan plan = planner.plan(scene, world_, task.agent, goals);
  if (!plan.found) {
    std::string hint;
    const int target = plan.goal >= 0 ? -1 : floor_region(scene, goals.front());
    std::vector<std::string> closed;
    bool any_door = false;
    for (int d = 0; d < static_cast<int>(scene.doors.size()); ++d) {
      if (target < 0 || !region_within(scene, target, scene.doors[d].region)) continue;
      any_door = true;
      if (door_closed(scene, world_, d)) closed.push_back(quoted(scene.doors[d].name));
    }
    if (any_door && !closed.empty()) {
      std::string list;
      for (const std::string& door : closed) list += (list.empty() ? "" : ", ") + door;
      hint = " (closed: " + list + ")";
    }
    fail_at(where, "no walk for " + quoted(name) + " to " + what + " in " + quoted(task.text) +
                       ": " + plan.reason + hint);
  }
  task.route = std::move(plan.points);
  task.leg = 1;
  task.waited = 0;
  task.planned_around.clear();
  for (const AgentState& other : world_.agents)
    task.planned_around.emplace_back(other.base.x, other.base.y);
  const Eigen::Vector2d goal = task.route.back();
  switch (step.goal) {
    case G::kPlaceIn:
      task.arrive_face = heading(goal, centre_of(scene.regions[step.region]));
      break;
    case G::kObject:
      task.arrive_face = heading(goal, world_.objects[step.object].pose.translation().head<2>());
      break;
    case G::kDrop:
      task.arrive_face = heading(goal, drop_point(scene, step.region, step.object).head<2>());
      break;
    case G::kPoint:
      task.arrive_face = step.face;
      break;
    case G::kDoorSide:
      task.arrive_face = heading(goal, scene.doors[step.door].at);
      break;
    case G::kHome:
      task.arrive_face = task.home.yaw;
      break;
  }
}

bool Observer::walk(Task& task, const Step& step) {
  const SceneModel& scene = *scene_;
  if (task.route.empty()) plan_walk(task, step);
  AgentState& agent = world_.agents[task.agent];
  const double speed = scene.walking_speed > 0 ? scene.walking_speed : kWalkingSpeed;
  double left = speed / scene.frame_rate;
  Eigen::Vector2d here(agent.base.x, agent.base.y);
  double yaw = agent.base.yaw;
  std::size_t leg = task.leg;
  while (left > 0 && leg < task.route.size()) {
    const Eigen::Vector2d to = task.route[leg];
    const double distance = (to - here).norm();
    if (distance > 1e-12) yaw = heading(here, to);
    if (distance <= left + 1e-9) {
      here = to;
      left -= distance;
      ++leg;
    } else {
      here += (to - here) / distance * left;
      left = 0;
    }
  }
  int blocker = -1;
  if (walks_ != nullptr && step_blocked(task, here, blocker)) {
    // Someone who moved since this walk was planned is in the way (docs/events.md, "Walkers
    // who meet"): it stands still. The later of two walkers gives way: it waits for the earlier
    // one to pass (and plans again if it has not after a while); anyone else in the way, or a
    // later walker waiting for it, it walks round at once, planning again where it stands.
    if (!walking_before(task, blocker) ||
        ++task.waited >= static_cast<int>(kGiveWaySeconds * scene.frame_rate)) {
      task.route.clear();
    }
    return false;
  }
  task.leg = leg;
  agent.base = Pose2{here.x(), here.y(), yaw};
  agent.gaze_yaw = yaw;
  if (task.leg < task.route.size()) return false;
  task.route.clear();
  // Something it walked toward may have moved meanwhile (carried by someone): it walks on.
  if (step.goal == Step::Goal::kObject) {
    const Eigen::Vector2d at = world_.objects[step.object].pose.translation().head<2>();
    if ((at - here).norm() > kReachDistance + 0.3 && ++task.replans <= kMostReplans) return false;
  }
  agent.base.yaw = task.arrive_face;
  agent.gaze_yaw = step.goal == Step::Goal::kHome ? task.home_gaze : task.arrive_face;
  rest_gaze_[task.agent] = agent.gaze_yaw;
  return true;
}

bool Observer::look_round(Task& task, const Step& step) {
  // On arriving, one look at each other person in the room, one a frame, then at the middle.
  AgentState& me = world_.agents[task.agent];
  const Eigen::Vector2d here(me.base.x, me.base.y);
  int seen = 0;
  for (int other = 0; other < static_cast<int>(world_.agents.size()); ++other) {
    if (other == task.agent || !world_.agents[other].present || !agent_inside(other, step.region))
      continue;
    if (seen++ < task.looked) continue;
    ++task.looked;
    const AgentState& them = world_.agents[other];
    me.gaze_yaw = heading(here, {them.base.x, them.base.y});
    return false;
  }
  // One frame more at the middle while it is still arriving, so those who watch it arrive see
  // where it rests its eyes.
  if (task.looked == seen) {
    ++task.looked;
    me.gaze_yaw = me.base.yaw;
    rest_gaze_[task.agent] = me.gaze_yaw;
    return false;
  }
  return true;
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
      const Eigen::Vector2d spot = standing_places(scene, step.region, task.agent).front();
      const double yaw = heading(spot, centre_of(scene.regions[step.region]));
      agent.base = Pose2{spot.x(), spot.y(), yaw};
      agent.gaze_yaw = yaw;
      rest_gaze_[task.agent] = yaw;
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
  const std::string name = quoted(scene.agents[task.agent].name);
  switch (step.kind) {
    case K::kWalk:
      if (!walk(task, step)) return false;
      break;
    case K::kLookRound:
      if (!look_round(task, step)) return false;
      break;
    case K::kDoor:
      world_.doors_closed[step.door] = step.close ? 1 : 0;
      break;
    case K::kPick: {
      ObjectState& object = world_.objects[step.object];
      const std::string id = quoted(scene.objects[step.object].id);
      if (object.holder != task.agent) {
        if (object.holder >= 0) {
          fail_at(where, id + " is held by " + quoted(scene.agents[object.holder].name) + ", so " +
                             name + " cannot pick it up");
        }
        const auto free = std::find(agent.held.begin(), agent.held.end(), -1);
        if (free == agent.held.end()) fail_at(where, name + "'s hands are full");
        *free = step.object;
        object.holder = task.agent;
        object.hand = static_cast<int>(free - agent.held.begin());
        object.present = true;
      }
      break;
    }
    case K::kPut: {
      ObjectState& object = world_.objects[step.object];
      if (object.holder != task.agent) {
        fail_at(where, name + " does not hold " + quoted(scene.objects[step.object].id));
      }
      agent.held[object.hand] = -1;
      object.holder = object.hand = -1;
      object.pose = Pose::Identity();
      object.pose.translation() = drop_point(scene, step.region, step.object);
      break;
    }
    case K::kPlace:
      break;
  }
  return ++task.next >= task.steps.size();
}

void Observer::attend() {
  // Where people look while they stand (docs/events.md, "Where people look"): at whoever in
  // their room is moving an object, else at whoever walks there, else where they last rested
  // their eyes. Agents whose gaze tracks another keep tracking it.
  const SceneModel& scene = *scene_;
  for (int a = 0; a < static_cast<int>(world_.agents.size()); ++a) {
    const AgentModel& model = scene.agents[a];
    AgentState& me = world_.agents[a];
    if (!me.present || busy(a)) continue;
    if (model.gaze.mode == Gaze::Mode::kTrack && model.gaze.target >= 0) {
      const AgentState& target = world_.agents[model.gaze.target];
      me.gaze_yaw = heading({me.base.x, me.base.y}, {target.base.x, target.base.y});
      continue;
    }
    if (model.kind != AgentModel::Kind::kHuman) continue;
    const int room = region_of(scene, world_, {EntityRef::Kind::kAgent, a});
    const Eigen::Vector2d here(me.base.x, me.base.y);
    int best = -1;
    int best_rank = 2;
    double best_distance = 0;
    for (const Task& task : tasks_) {
      if (task.agent < 0 || task.agent == a || room < 0) continue;
      // Someone leaving the room is watched out of it, to the end of its walk.
      const bool leaving = task.leaves >= 0 && region_within(scene, room, task.leaves);
      if (!leaving && !agent_inside(task.agent, room)) continue;
      // Walking, or arriving: looking round at its new place.
      const bool walking =
          task.next < task.steps.size() && (task.steps[task.next].kind == Step::Kind::kWalk ||
                                            task.steps[task.next].kind == Step::Kind::kLookRound);
      const int rank = moves_an_object(task.kind) ? 0 : walking ? 1 : 2;
      if (rank == 2) continue;
      const AgentState& them = world_.agents[task.agent];
      const double distance = (Eigen::Vector2d(them.base.x, them.base.y) - here).norm();
      if (best < 0 || rank < best_rank || (rank == best_rank && distance < best_distance)) {
        best = task.agent;
        best_rank = rank;
        best_distance = distance;
      }
    }
    if (best >= 0) {
      const AgentState& them = world_.agents[best];
      me.gaze_yaw = heading(here, {them.base.x, them.base.y});
    } else {
      me.gaze_yaw = rest_gaze_[a];
    }
  }
}

}  // namespace selfsim
