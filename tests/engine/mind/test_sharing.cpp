// Sharing perception between the minds of one update changes no answer: the same frames with
// sharing on and off give the same beliefs, meta and percepts in every mind, bit for bit.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>

#include "engine/mind/mind.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "tests/engine/mind/mind_fixture.hpp"

using namespace selfsim;
using selfsim::testing::kPi;

namespace {

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_pose(const Pose& a, const Pose& b) {
  return std::memcmp(a.matrix().data(), b.matrix().data(), 16 * sizeof(double)) == 0;
}

bool same_agent(const AgentState& a, const AgentState& b) {
  return same(a.base.x, b.base.x) && same(a.base.y, b.base.y) && same(a.base.yaw, b.base.yaw) &&
         a.joints.size() == b.joints.size() &&
         (a.joints.size() == 0 ||
          std::memcmp(a.joints.data(), b.joints.data(), a.joints.size() * sizeof(double)) == 0) &&
         same(a.gaze_yaw, b.gaze_yaw) && a.held == b.held && a.present == b.present;
}

// The first difference between two trees of minds, or "" when they are the same bit for bit.
std::string difference(const Mind& a, const Mind& b, const std::string& path = "root") {
  if (a.owner() != b.owner() || a.levels() != b.levels()) return path + ": owner or levels";
  const WorldState& x = a.believed();
  const WorldState& y = b.believed();
  if (x.frame != y.frame) return path + ": frame";
  for (std::size_t o = 0; o < x.objects.size(); ++o) {
    const ObjectState& p = x.objects[o];
    const ObjectState& q = y.objects[o];
    if (!same_pose(p.pose, q.pose) || p.holder != q.holder || p.hand != q.hand ||
        p.present != q.present) {
      return path + ": belief of object " + std::to_string(o);
    }
    const BeliefMeta& m = a.object_meta(static_cast<int>(o));
    const BeliefMeta& n = b.object_meta(static_cast<int>(o));
    if (m.how != n.how || m.last_seen_frame != n.last_seen_frame) {
      return path + ": meta of object " + std::to_string(o);
    }
  }
  for (std::size_t g = 0; g < x.agents.size(); ++g) {
    if (!same_agent(x.agents[g], y.agents[g]))
      return path + ": belief of agent " + std::to_string(g);
    const BeliefMeta& m = a.agent_meta(static_cast<int>(g));
    const BeliefMeta& n = b.agent_meta(static_cast<int>(g));
    if (m.how != n.how || m.last_seen_frame != n.last_seen_frame) {
      return path + ": meta of agent " + std::to_string(g);
    }
  }
  const Percepts& p = a.percepts();
  const Percepts& q = b.percepts();
  if (p.observer != q.observer || p.frame != q.frame || p.objects.size() != q.objects.size() ||
      p.agents.size() != q.agents.size() || p.holdings.size() != q.holdings.size()) {
    return path + ": percepts' sizes";
  }
  for (std::size_t i = 0; i < p.objects.size(); ++i) {
    if (p.objects[i].object != q.objects[i].object ||
        !same(p.objects[i].visible_fraction, q.objects[i].visible_fraction) ||
        !same_pose(p.objects[i].pose, q.objects[i].pose)) {
      return path + ": seen object " + std::to_string(i);
    }
  }
  for (std::size_t i = 0; i < p.agents.size(); ++i) {
    if (p.agents[i].agent != q.agents[i].agent ||
        !same(p.agents[i].visible_fraction, q.agents[i].visible_fraction) ||
        !same_agent(p.agents[i].state, q.agents[i].state) ||
        !same(p.agents[i].recorded_gaze_yaw, q.agents[i].recorded_gaze_yaw)) {
      return path + ": seen agent " + std::to_string(i);
    }
  }
  for (std::size_t i = 0; i < p.holdings.size(); ++i) {
    if (p.holdings[i].agent != q.holdings[i].agent || p.holdings[i].hand != q.holdings[i].hand ||
        p.holdings[i].object != q.holdings[i].object) {
      return path + ": seen holding " + std::to_string(i);
    }
  }
  const Proprioception& s = p.self;
  const Proprioception& t = q.self;
  if (s.embodied != t.embodied || !same_agent(s.body, t.body) ||
      s.holding.size() != t.holding.size() || s.released.size() != t.released.size()) {
    return path + ": proprioception";
  }
  for (std::size_t i = 0; i < s.released.size(); ++i) {
    if (s.released[i].object != t.released[i].object ||
        !same_pose(s.released[i].pose, t.released[i].pose)) {
      return path + ": release felt";
    }
  }
  if (a.models().size() != b.models().size()) return path + ": models";
  for (std::size_t m = 0; m < a.models().size(); ++m) {
    const std::string inner = difference(a.models()[m], b.models()[m],
                                         path + "/" + std::to_string(a.models()[m].owner()));
    if (!inner.empty()) return inner;
  }
  return "";
}

int count_minds(const Mind& mind) {
  int count = 1;
  for (const Mind& model : mind.models()) count += count_minds(model);
  return count;
}

constexpr int kRightHand = 1;

// The competitive game with `humans` humans around the table (the game's own first), all
// tracking the robot, minds `depth` deep, the robot carrying the cylinder in its right hand.
Scene game_with_people(int humans, int depth) {
  const Scene game =
      load_scene(std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json");
  auto model = std::make_shared<SceneModel>(*game.model);
  model->mind_depth = depth;
  WorldState world = game.initial;
  const int robot = model->find_agent("robot");
  const int human = model->find_agent("human");
  const double places[4][3] = {{0, -1.3, 90}, {0, 2.3, -90}, {-2.4, 0, 0}, {2.4, 0, 180}};
  for (int extra = 1; extra < humans; ++extra) {
    AgentModel copy = model->agents[human];
    copy.name = "human" + std::to_string(extra + 1);
    model->agents.push_back(copy);
    world.agents.push_back(world.agents[human]);
  }
  int placed = 0;
  for (int a = 0; a < static_cast<int>(model->agents.size()); ++a) {
    if (a == robot) continue;
    const double* place = places[placed++];
    world.agents[a].base = Pose2{place[0], place[1], place[2] * kPi / 180};
  }
  const int cylinder = model->find_object("cylinder");
  world.objects[cylinder].holder = robot;
  world.objects[cylinder].hand = kRightHand;
  world.agents[robot].held[kRightHand] = cylinder;
  update_gazes(*model, world);
  apply_holding(*model, world);
  return Scene{model, world};
}

// One frame of the hypothetical robot: it walks along the table swinging its right arm, stands
// still and swings it (minds that lose sight of the arm then believe the same base with other
// joints), puts the cylinder down where its hand is, and walks on.
void imagine(const SceneModel& scene, Mind& mind, int robot, int frame, Sharing sharing) {
  WorldState& world = mind.believed_for_writing();
  world.frame = frame;
  AgentState& body = world.agents[robot];
  if (frame < 40 || frame >= 80) body.base.x += 0.04 * (frame % 80 < 40 ? 1 : -1);
  body.joints[body.joints.size() - 2] = 0.3 + 0.5 * std::sin(frame / 9.0);
  if (frame >= 40 && frame < 80) body.joints[body.joints.size() - 5] = 0.6 * std::cos(frame / 5.0);
  if (frame == 60) {
    for (ObjectState& object : world.objects) {
      if (object.holder == robot) {
        object.holder = -1;
        object.hand = -1;
      }
    }
    std::fill(body.held.begin(), body.held.end(), -1);
  }
  update_gazes(scene, world);
  apply_holding(scene, world);
  mind.update_models(scene, sharing);
}

}  // namespace

TEST_CASE("the hypothetical robot's minds are the same with perception shared or not") {
  for (const auto& [humans, depth] : {std::pair<int, int>{2, 2}, {4, 2}, {3, 3}}) {
    const Scene scene = game_with_people(humans, depth);
    const SceneModel& model = *scene.model;
    const int robot = model.find_agent("robot");
    Mind shared(model, robot, scene.initial, depth);
    Mind alone(model, robot, scene.initial, depth);
    CAPTURE(humans, depth, count_minds(shared));
    for (int frame = 1; frame <= 120; ++frame) {
      imagine(model, shared, robot, frame, Sharing::kShared);
      imagine(model, alone, robot, frame, Sharing::kNone);
      CAPTURE(frame);
      REQUIRE(difference(shared, alone) == "");
    }
  }
}

TEST_CASE("the observer's minds are the same with perception shared or not") {
  // Three people and a ball: they walk about, turn away, and the ball is carried and put down,
  // so that beliefs part and meet again at every level of a tree three deep.
  testing::MindWorld w({"ann", "bob", "cat"}, 3);
  Mind shared(w.scene, Mind::kAllSeeing, w.world, 3, InitialBeliefs::kOnlySelf);
  Mind alone = shared;
  for (int frame = 1; frame <= 200; ++frame) {
    const double t = frame / 30.0;
    if (frame <= 150) {
      w.stand(0, 2 * std::cos(t), 2 * std::sin(t), t + kPi);
      w.stand(1, 3, 1.5 * std::sin(t / 2), frame % 60 < 30 ? kPi : 0);
      w.stand(2, frame < 75 ? 1 + 0.08 * frame : 7, -1, kPi / 2);
    } else {
      // Everyone stands still and only turns their heads: who sees whom turn decides what
      // each believes of the others' gazes, at the same bases.
      w.stand(0, 0, 0, std::sin(t));
      w.stand(1, 3, 0.5, kPi + 1.5 * std::sin(2 * t));
      w.stand(2, 2, -2, kPi / 2 + std::cos(3 * t));
    }
    if (frame == 20) w.give_ball(2);
    if (frame == 100) {
      w.world.agents[2].held[0] = -1;
      w.put_ball(6.5, -1, 1.0);
    }
    ++w.world.frame;
    apply_holding(w.scene, w.world);
    const SightIndex index(world_shapes(w.scene, w.world));
    shared.update(w.scene, w.world, index, Sharing::kShared);
    alone.update(w.scene, w.world, index, Sharing::kNone);
    CAPTURE(frame);
    REQUIRE(difference(shared, alone) == "");
  }
}

TEST_CASE("minds that believe the same places with other gazes or joints are not confused") {
  // A robot and three people on an open floor. Cat looks at bob and the robot, then turns her
  // back; bob turns his head about, then back to where cat last saw it; then the robot moves
  // its arm. Ann sees it all, so cat's mind believes everyone where ann's does, first with
  // another gaze of bob's, then with other joints of the robot's: worlds that differ in those
  // alone, which sharing must keep apart.
  testing::MindWorld w({"ann", "bob", "cat"}, 2);
  AgentModel robot;
  robot.name = "robot";
  robot.kind = AgentModel::Kind::kRobot;
  const std::string robot_dir = std::string(SELFSIM_SOURCE_DIR) + "/robots/mobile_manipulator/";
  robot.robot = RobotModel::load(robot_dir + "robot.urdf", robot_dir + "robot.sidecar.json");
  robot.fov_horizontal_deg = robot.robot->eyes().fov_horizontal_deg;
  robot.fov_vertical_deg = robot.robot->eyes().fov_vertical_deg;
  robot.range = robot.robot->eyes().range;
  w.scene.agents.push_back(robot);
  AgentState robot_state;
  robot_state.base = Pose2{2, 0, kPi};
  robot_state.joints = robot.robot->home();
  robot_state.held = {-1, -1};
  w.world.agents.push_back(robot_state);
  const int kRobot = 3;
  const int kPitch = 6;  // the right shoulder's pitch
  const int kRight = robot.robot->find_hand("right");
  w.stand(0, 0, 0, 0);           // ann looks at the robot, bob and cat
  w.stand(1, 2, 1.2, -kPi / 2);  // bob, beside the robot, looks at it
  w.stand(2, 1.2, -1, kPi / 2);  // cat looks at bob and the robot
  // The ball lies just beyond the robot's right hand as ann sees it: the arm's sweep covers it.
  const Vec3 hand = hand_pose(w.scene, w.world, kRobot, kRight).translation();
  const Vec3 ann_eye = eye_pose(w.scene, w.world, 0).translation();
  const Vec3 ball = hand + 0.15 * (hand - ann_eye).normalized();
  w.put_ball(ball.x(), ball.y(), ball.z());
  const double bob_seen_by_cat = w.world.agents[1].gaze_yaw;
  Mind shared(w.scene, Mind::kAllSeeing, w.world, 2, InitialBeliefs::kOnlySelf);
  Mind alone = shared;
  bool gazes_apart = false;
  bool joints_apart = false;
  double least_of_ball = 1;  // as much of the ball as ann sees while the arm sweeps
  double most_of_ball = 0;
  for (int frame = 1; frame <= 70; ++frame) {
    if (frame > 10) w.stand(2, 1.2, -1, -kPi / 2);  // cat turns her back
    if (frame > 10 && frame <= 40) {
      // Bob's head sweeps from the robot over ann and back.
      w.world.agents[1].gaze_yaw = -kPi / 2 - 1.2 * std::sin((frame - 10) * kPi / 30);
    }
    if (frame > 40) {
      w.world.agents[1].gaze_yaw = bob_seen_by_cat;
      w.world.agents[kRobot].joints[kPitch] =
          robot_state.joints[kPitch] + 0.6 * std::sin(frame / 3.0);
    }
    ++w.world.frame;
    const SightIndex index(world_shapes(w.scene, w.world));
    shared.update(w.scene, w.world, index, Sharing::kShared);
    alone.update(w.scene, w.world, index, Sharing::kNone);
    CAPTURE(frame);
    REQUIRE(difference(shared, alone) == "");
    const WorldState& ann = shared.model_of(0)->believed();
    const WorldState& cat = shared.model_of(2)->believed();
    if (cat.agents[1].base == ann.agents[1].base &&
        cat.agents[kRobot].joints == ann.agents[kRobot].joints &&
        cat.agents[1].gaze_yaw != ann.agents[1].gaze_yaw) {
      gazes_apart = true;
    }
    if (cat.agents[kRobot].base == ann.agents[kRobot].base &&
        cat.agents[1].gaze_yaw == ann.agents[1].gaze_yaw &&
        cat.agents[kRobot].joints != ann.agents[kRobot].joints) {
      joints_apart = true;
    }
    if (frame > 40) {
      const double seen = object_visible_fraction(w.scene, w.world, index, 0, 0);
      least_of_ball = std::min(least_of_ball, seen);
      most_of_ball = std::max(most_of_ball, seen);
    }
  }
  // The case is as described.
  CHECK(gazes_apart);
  CHECK(joints_apart);
  CHECK(least_of_ball < most_of_ball);
}
