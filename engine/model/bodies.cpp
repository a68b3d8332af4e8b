// Agents' bodies in a world state: eyes, hands, placed shapes, and held objects following hands.
#include "engine/model/bodies.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace selfsim {

namespace {

// A human's eye sits at the front of the head, inside the head sphere.
constexpr double kEyeForwardOfHeadRadius = 0.75;
// A human's hands: in front of the torso, apart, at this fraction of the torso's height.
constexpr double kHandForward = 0.15;
constexpr double kHandApart = 0.2;
constexpr double kHandHeightOfTorso = 0.65;

void robot_link_poses(const SceneModel& scene, const WorldState& world, int agent,
                      std::vector<Pose>& links) {
  const AgentModel& model = scene.agents[agent];
  const AgentState& state = world.agents[agent];
  assert(model.robot);
  forward_kinematics(*model.robot, state.base, state.joints, links);
}

Pose human_hand_pose(const AgentModel& model, const AgentState& state, int hand) {
  const double side = hand == 0 ? 1.0 : -1.0;  // hand 0 is the left (+y of the body)
  const double forward = model.body.torso_radius + kHandForward;
  const double c = std::cos(state.base.yaw), s = std::sin(state.base.yaw);
  const double lateral = side * kHandApart / 2;
  Pose2 planar;
  planar.x = state.base.x + c * forward - s * lateral;
  planar.y = state.base.y + s * forward + c * lateral;
  planar.yaw = state.base.yaw;
  return to_pose(planar, kHandHeightOfTorso * model.body.torso_height);
}

Pose human_eye_pose(const AgentModel& model, const AgentState& state, double yaw) {
  const double forward = kEyeForwardOfHeadRadius * model.body.head_radius;
  Pose2 planar{state.base.x + forward * std::cos(yaw), state.base.y + forward * std::sin(yaw), yaw};
  return to_pose(planar, model.body.eye_height);
}

}  // namespace

void compute_body_frames(const SceneModel& scene, const WorldState& world, int agent,
                         BodyFrames& out) {
  const AgentModel& model = scene.agents[agent];
  const AgentState& state = world.agents[agent];
  if (model.kind == AgentModel::Kind::kRobot) {
    robot_link_poses(scene, world, agent, out.links);
    const RobotModel& robot = *model.robot;
    out.eye = out.links[robot.eyes().link] * robot.eyes().offset;
    out.gaze_yaw = 0;
    const std::vector<RobotHand>& hands = robot.hands();
    out.hands.resize(hands.size());
    for (std::size_t hand = 0; hand < hands.size(); ++hand) {
      out.hands[hand] = out.links[hands[hand].link] * hands[hand].grasp;
    }
    return;
  }
  out.links.clear();
  out.gaze_yaw = gaze_yaw(scene, world, agent);
  out.eye = human_eye_pose(model, state, out.gaze_yaw);
  out.hands.resize(std::max(0, model.hands));
  for (int hand = 0; hand < static_cast<int>(out.hands.size()); ++hand) {
    out.hands[hand] = human_hand_pose(model, state, hand);
  }
}

void compute_kinematics(const SceneModel& scene, const WorldState& world, Kinematics& out) {
  out.agents.resize(world.agents.size());
  for (int agent = 0; agent < static_cast<int>(world.agents.size()); ++agent) {
    BodyFrames& frames = out.agents[agent];
    if (world.agents[agent].present) {
      compute_body_frames(scene, world, agent, frames);
    } else {
      frames.links.clear();
      frames.hands.clear();
    }
  }
}

const BodyFrames& BodyFramesCache::frames(const SceneModel& scene, const WorldState& world,
                                          int agent) {
  const AgentState& state = world.agents[agent];
  const bool robot = scene.agents[agent].kind == AgentModel::Kind::kRobot;
  // What a human's gaze_yaw() reads besides its base: the tracked agent's base when it turns
  // to it (the heading recorded is then not read), otherwise the heading recorded (marked by a
  // NaN, which a tracked base never is: gaze_yaw() does not turn to a NaN).
  double gaze_key[3] = {0, 0, 0};
  if (!robot) {
    const Gaze& gaze = scene.agents[agent].gaze;
    bool tracks = false;
    if (gaze.mode == Gaze::Mode::kTrack && gaze.target >= 0 &&
        gaze.target < static_cast<int>(world.agents.size()) && world.agents[gaze.target].present) {
      const Pose2& target = world.agents[gaze.target].base;
      const double dx = target.x - state.base.x, dy = target.y - state.base.y;
      tracks = dx * dx + dy * dy > 1e-12;
      gaze_key[0] = target.x;
      gaze_key[1] = target.y;
    }
    if (!tracks) {
      gaze_key[0] = std::numeric_limits<double>::quiet_NaN();
      gaze_key[1] = 0;
      gaze_key[2] = state.gaze_yaw;
    }
  }
  if (remember_) {
    for (const Entry& entry : entries_) {
      if (entry.agent == agent && same_bits(entry.base, state.base) &&
          (robot ? same_bits(entry.joints, state.joints)
                 : same_bits(entry.gaze_key, gaze_key, 3))) {
        return entry.frames;
      }
    }
  }
  Entry& entry = entries_.emplace_back();
  entry.agent = agent;
  entry.base = state.base;
  if (robot) entry.joints = state.joints;
  std::copy(gaze_key, gaze_key + 3, entry.gaze_key);
  compute_body_frames(scene, world, agent, entry.frames);
  return entry.frames;
}

double gaze_yaw(const SceneModel& scene, const WorldState& world, int agent) {
  const AgentModel& model = scene.agents[agent];
  const AgentState& state = world.agents[agent];
  if (model.gaze.mode == Gaze::Mode::kTrack && model.gaze.target >= 0 &&
      model.gaze.target < static_cast<int>(world.agents.size()) &&
      world.agents[model.gaze.target].present) {
    const Pose2& target = world.agents[model.gaze.target].base;
    const double dx = target.x - state.base.x, dy = target.y - state.base.y;
    if (dx * dx + dy * dy > 1e-12) return std::atan2(dy, dx);
  }
  return state.gaze_yaw;
}

void update_gazes(const SceneModel& scene, WorldState& world) {
  for (int agent = 0; agent < static_cast<int>(scene.agents.size()); ++agent) {
    if (scene.agents[agent].kind == AgentModel::Kind::kHuman) {
      world.agents[agent].gaze_yaw = gaze_yaw(scene, world, agent);
    }
  }
}

Pose eye_pose(const SceneModel& scene, const WorldState& world, int agent) {
  const AgentModel& model = scene.agents[agent];
  if (model.kind == AgentModel::Kind::kRobot) {
    std::vector<Pose> links;
    robot_link_poses(scene, world, agent, links);
    return links[model.robot->eyes().link] * model.robot->eyes().offset;
  }
  return human_eye_pose(model, world.agents[agent], gaze_yaw(scene, world, agent));
}

Pose hand_pose(const SceneModel& scene, const WorldState& world, int agent, int hand) {
  const AgentModel& model = scene.agents[agent];
  if (model.kind == AgentModel::Kind::kRobot) {
    std::vector<Pose> links;
    robot_link_poses(scene, world, agent, links);
    const RobotHand& robot_hand = model.robot->hands()[hand];
    return links[robot_hand.link] * robot_hand.grasp;
  }
  return human_hand_pose(model, world.agents[agent], hand);
}

void append_agent_shapes(const SceneModel& scene, const WorldState& world, int agent,
                         std::vector<PlacedShape>& out) {
  BodyFrames frames;
  if (scene.agents[agent].kind == AgentModel::Kind::kRobot) {
    robot_link_poses(scene, world, agent, frames.links);
  }
  append_agent_shapes(scene, world, agent, frames, out);
}

void append_agent_shapes(const SceneModel& scene, const WorldState& world, int agent,
                         const BodyFrames& frames, std::vector<PlacedShape>& out) {
  const AgentModel& model = scene.agents[agent];
  const AgentState& state = world.agents[agent];
  if (model.kind == AgentModel::Kind::kRobot) {
    const std::vector<RobotLink>& robot_links = model.robot->links();
    for (int link = 0; link < static_cast<int>(robot_links.size()); ++link) {
      for (const LinkShape& shape : robot_links[link].shapes) {
        PlacedShape placed;
        placed.shape = shape.shape;
        placed.pose = frames.links[link] * shape.origin;
        placed.owner = ShapeOwner{ShapeOwner::Kind::kAgent, agent, link};
        out.push_back(placed);
      }
    }
    return;
  }
  const HumanBody& body = model.body;
  PlacedShape torso;
  torso.shape = Shape::cylinder(body.torso_radius, body.torso_height);
  torso.pose = to_pose(state.base, body.torso_height / 2);
  torso.owner = ShapeOwner{ShapeOwner::Kind::kAgent, agent, 0};
  out.push_back(torso);
  PlacedShape head;
  head.shape = Shape::sphere(body.head_radius);
  head.pose = to_pose(state.base, body.torso_height + body.head_radius);
  head.owner = ShapeOwner{ShapeOwner::Kind::kAgent, agent, 1};
  out.push_back(head);
}

PlacedShape object_shape(const SceneModel& scene, const WorldState& world, int object) {
  PlacedShape placed;
  placed.shape = scene.objects[object].shape;
  placed.pose = world.objects[object].pose;
  placed.owner = ShapeOwner{ShapeOwner::Kind::kObject, object, 0};
  return placed;
}

bool door_closed(const SceneModel& scene, const WorldState& world, int door) {
  if (door < static_cast<int>(world.doors_closed.size())) return world.doors_closed[door] != 0;
  return scene.doors[door].closed;
}

bool body_present(const SceneModel& scene, const WorldState& world, int body) {
  const int door = scene.bodies[body].door;
  return door < 0 || door_closed(scene, world, door);
}

std::vector<PlacedShape> world_shapes(const SceneModel& scene, const WorldState& world) {
  Kinematics kinematics;
  compute_kinematics(scene, world, kinematics);
  std::vector<PlacedShape> shapes;
  world_shapes(scene, world, kinematics, shapes);
  return shapes;
}

void world_shapes(const SceneModel& scene, const WorldState& world, const Kinematics& kinematics,
                  std::vector<PlacedShape>& shapes) {
  shapes.clear();
  shapes.reserve(scene.bodies.size() + scene.objects.size() + 16 * scene.agents.size());
  for (int i = 0; i < static_cast<int>(scene.bodies.size()); ++i) {
    if (!body_present(scene, world, i)) continue;
    PlacedShape placed;
    placed.shape = scene.bodies[i].shape;
    placed.pose = scene.bodies[i].pose;
    placed.owner = ShapeOwner{ShapeOwner::Kind::kStatic, i, 0};
    shapes.push_back(placed);
  }
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    if (world.objects[i].present) shapes.push_back(object_shape(scene, world, i));
  }
  for (int i = 0; i < static_cast<int>(scene.agents.size()); ++i) {
    if (world.agents[i].present) {
      append_agent_shapes(scene, world, i, kinematics.agents[i], shapes);
    }
  }
}

void apply_holding(const SceneModel& scene, WorldState& world) {
  // One forward-kinematics pass per robot that holds something.
  std::vector<std::vector<Pose>> links(scene.agents.size());
  for (ObjectState& object : world.objects) {
    const int agent = object.holder;
    if (agent < 0 || agent >= static_cast<int>(scene.agents.size()) || object.hand < 0) continue;
    const AgentModel& model = scene.agents[agent];
    if (model.kind == AgentModel::Kind::kRobot) {
      if (object.hand >= static_cast<int>(model.robot->hands().size())) continue;
      if (links[agent].empty()) robot_link_poses(scene, world, agent, links[agent]);
      const RobotHand& hand = model.robot->hands()[object.hand];
      object.pose = links[agent][hand.link] * hand.grasp;
    } else {
      if (object.hand >= model.hands) continue;
      object.pose = human_hand_pose(model, world.agents[agent], object.hand);
    }
  }
}

void apply_holding(const SceneModel& scene, WorldState& world, const Kinematics& kinematics) {
  for (ObjectState& object : world.objects) {
    const int agent = object.holder;
    if (agent < 0 || agent >= static_cast<int>(scene.agents.size()) || object.hand < 0) continue;
    const AgentModel& model = scene.agents[agent];
    const int hands =
        model.kind == AgentModel::Kind::kRobot ? int(model.robot->hands().size()) : model.hands;
    if (object.hand >= hands) continue;
    const std::vector<Pose>& frames = kinematics.agents[agent].hands;
    // An absent holder has no frames in the kinematics: its hand is where its state puts it.
    object.pose = object.hand < static_cast<int>(frames.size())
                      ? frames[object.hand]
                      : hand_pose(scene, world, agent, object.hand);
  }
}

}  // namespace selfsim
