// Agents' bodies in a world state: eyes, hands, placed shapes, and held objects following hands.
#include "engine/model/bodies.hpp"

#include <cassert>
#include <cmath>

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

}  // namespace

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
  const AgentState& state = world.agents[agent];
  const double yaw = gaze_yaw(scene, world, agent);
  const double forward = kEyeForwardOfHeadRadius * model.body.head_radius;
  Pose2 planar{state.base.x + forward * std::cos(yaw), state.base.y + forward * std::sin(yaw), yaw};
  return to_pose(planar, model.body.eye_height);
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
  const AgentModel& model = scene.agents[agent];
  const AgentState& state = world.agents[agent];
  if (model.kind == AgentModel::Kind::kRobot) {
    std::vector<Pose> links;
    robot_link_poses(scene, world, agent, links);
    const std::vector<RobotLink>& robot_links = model.robot->links();
    for (int link = 0; link < static_cast<int>(robot_links.size()); ++link) {
      for (const LinkShape& shape : robot_links[link].shapes) {
        PlacedShape placed;
        placed.shape = shape.shape;
        placed.pose = links[link] * shape.origin;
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

std::vector<PlacedShape> world_shapes(const SceneModel& scene, const WorldState& world) {
  std::vector<PlacedShape> shapes;
  shapes.reserve(scene.bodies.size() + scene.objects.size() + 16 * scene.agents.size());
  for (int i = 0; i < static_cast<int>(scene.bodies.size()); ++i) {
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
    if (world.agents[i].present) append_agent_shapes(scene, world, i, shapes);
  }
  return shapes;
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

}  // namespace selfsim
