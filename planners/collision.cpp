// The FCL collision world of one robot: a broadphase of everything else, the robot's own shapes.
#include "planners/collision.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include "engine/model/bodies.hpp"
#include "engine/model/robot_model.hpp"
#include "planners/box_overlap.hpp"
#include "planners/collision_clearance.hpp"
#include "planners/collision_geometry.hpp"
#include "planners/collision_pairs.hpp"

namespace selfsim {

struct CollisionWorld::Impl {
  // Something in the world the robot may touch.
  struct WorldEntry {
    std::unique_ptr<fcl::CollisionObjectd> object;
    ShapeOwner owner;
    Vec3 half = Vec3::Zero();  // of its bounding box (box_overlap.hpp)
    Pose pose = Pose::Identity();
    Aabb box;      // around that bounding box
    Aabb fcl_box;  // FCL's box of the object, as its broadphase holds it
  };
  // A shape that moves with a robot link: a link's primitive or a held object.
  struct RobotShape {
    std::unique_ptr<fcl::CollisionObjectd> object;       // grown by the world padding
    std::unique_ptr<fcl::CollisionObjectd> self_object;  // grown by the self padding, if other
    // A padded mesh's box (half extents `half`), which asks the broadphase for what may come
    // within the margin: the mesh's own box is not grown.
    std::unique_ptr<fcl::CollisionObjectd> proxy;
    fcl::CollisionObjectd* self() const { return self_object ? self_object.get() : object.get(); }
    Vec3 half = Vec3::Zero();       // of the bounding box, world padding
    Vec3 self_half = Vec3::Zero();  // the same with the self padding
    int link = 0;
    // Meshes are not grown (collision_geometry.hpp): how near they may not come instead.
    double margin = 0, self_margin = 0;
    Pose origin = Pose::Identity();  // link from shape
    ShapeOwner owner;
    double radius = 0;   // bounding_radius + padding: the planner's metric (fixed_radius, lever)
    double reach = 0;    // the padded shape's own bounding ball: what fix_joints' bound holds
    double ball = 0;     // radius of the ball around its bounding box, and a millimetre
    bool round = false;  // round about its box's z axis (box_overlap.hpp's is_round)
    Pose in_base = Pose::Identity();  // base from shape, with the joints of fix_joints
    bool moving = true;               // moved by the arm of fix_base_for_arm
    // Where the shape is and the axis-aligned boxes around its bounding boxes. The arm's fast
    // path moves only these, and the FCL objects when an exact test needs them (`synced`).
    mutable Pose placed = Pose::Identity();
    mutable Aabb box, self_box;
    mutable bool synced = true;
    void place(const Pose& pose) const {
      placed = pose;
      box = box_around(pose, half);
      self_box = box_around(pose, self_half);
      synced = false;
    }
    void sync() const {
      if (synced) return;
      synced = true;
      object->setTransform(placed);
      object->computeAABB();
      if (proxy) {
        proxy->setTransform(placed);
        proxy->computeAABB();
      }
      if (!self_object) return;
      self_object->setTransform(placed);
      self_object->computeAABB();
    }
    void set_pose(const Pose& pose) const {
      place(pose);
      sync();
    }
  };

  std::shared_ptr<const SceneModel> scene;
  int agent = 0;
  const RobotModel* robot = nullptr;
  CollisionOptions options;
  std::vector<WorldEntry> world;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<RobotShape> shapes;
  std::vector<std::pair<int, int>> self_pairs;    // shape indices checked against each other
  std::vector<std::pair<int, int>> moving_pairs;  // those with at least one moving shape
  mutable std::vector<Pose> link_world;
  double fixed_radius = 0;
  double lever = 0;
  Pose2 base_for_arm;
  std::vector<int> arm_chain;  // joints moved by the arm of fix_base_for_arm, parents first
  Eigen::VectorXd q_for_arm;   // the joints fix_base_for_arm was given
  // Whether link_world and the still shapes are placed for the arm fast path; other queries
  // move them.
  mutable bool placed_for_arm = false;

  std::string describe(const ShapeOwner& owner) const {
    return describe_owner(*scene, agent, owner);
  }

  void place_shapes(const Pose2& base, const Eigen::VectorXd& q) const {
    placed_for_arm = false;
    forward_kinematics(*robot, base, q, link_world);
    for (const RobotShape& s : shapes) s.set_pose(link_world[s.link] * s.origin);
  }

  // Does the placed shape touch the world entry? Boxes first (axis-aligned, then oriented), the
  // FCL object moved and FCL's exact test only when they cannot tell the two apart.
  bool placed_touches(const RobotShape& s, const WorldEntry& w) const {
    if (!overlaps(s.box, w.box) || boxes_apart(s.placed, s.half, w.pose, w.half)) return false;
    s.sync();
    return objects_touch(s.object.get(), w.object.get(), s.margin);
  }

  // The arm's fast path: are the moving shapes free of the world and of the robot?
  bool moving_shapes_free() const {
    for (const RobotShape& s : shapes) {
      if (!s.moving) continue;
      for (const WorldEntry& w : world)
        if (placed_touches(s, w)) return false;
    }
    for (const auto& [i, k] : moving_pairs) {
      const RobotShape& a = shapes[i];
      const RobotShape& b = shapes[k];
      if (!overlaps(a.self_box, b.self_box) ||
          boxes_apart(a.placed, a.self_half, b.placed, b.self_half))
        continue;
      a.sync();
      b.sync();
      if (objects_touch(a.self(), b.self(), a.self_margin + b.self_margin)) return false;
    }
    return true;
  }

  // An exact test of two placed shapes, after the cheap rejections: their axis-aligned boxes,
  // then their oriented bounding boxes (half extents `ha`, `hb`).
  bool pair_hits(const fcl::CollisionObjectd* a, const Vec3& ha, const fcl::CollisionObjectd* b,
                 const Vec3& hb, double margin) const {
    // FCL's boxes are not grown by a mesh's margin; the oriented boxes below are.
    if (margin == 0 && !a->getAABB().overlap(b->getAABB())) return false;
    if (boxes_apart(a->getTransform(), ha, b->getTransform(), hb)) return false;
    return objects_touch(a, b, margin);
  }

  BaseClearance clearance;  // the base's fast path: the robot of fix_joints, the world's boxes
  mutable std::vector<int> candidates;

  // Collects the world entries whose boxes overlap the query's box; no narrow phase.
  static bool candidate_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto* out = static_cast<std::vector<int>*>(data);
    for (fcl::CollisionObjectd* o : {o1, o2})
      if (o->getUserData()) out->push_back(world_index(o));
    return false;
  }

  struct HitData {
    const Impl* impl;
    const fcl::CollisionObjectd* robot_object;
    Vec3 robot_half;
    double margin;
    const fcl::CollisionObjectd* hit = nullptr;
  };

  static bool hit_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto* hit = static_cast<HitData*>(data);
    const fcl::CollisionObjectd* other = o1 == hit->robot_object ? o2 : o1;
    const WorldEntry& entry = hit->impl->world[world_index(other)];
    const Pose& at = hit->robot_object->getTransform();
    if (boxes_apart(at, hit->robot_half, other->getTransform(), entry.half)) return false;
    if (objects_touch(o1, o2, hit->margin)) hit->hit = other;
    return hit->hit != nullptr;  // true stops the traversal
  }

  static int world_index(const fcl::CollisionObjectd* o) {
    return static_cast<int>(reinterpret_cast<std::intptr_t>(o->getUserData())) - 1;
  }

  // The world entry the shape touches, or -1.
  int world_hit(const RobotShape& s) const {
    if (s.proxy) {
      candidates.clear();
      manager.collide(s.proxy.get(), &candidates, &candidate_callback);
      for (int c : candidates)
        if (pair_hits(s.object.get(), s.half, world[c].object.get(), world[c].half, s.margin))
          return c;
      return -1;
    }
    HitData data{this, s.object.get(), s.half, s.margin};
    manager.collide(s.object.get(), &data, &hit_callback);
    return data.hit ? world_index(data.hit) : -1;
  }

  std::optional<Contact> contact(bool only_moving, bool include_self) const {
    for (const RobotShape& s : shapes) {
      if (only_moving && !s.moving) continue;
      const int hit = world_hit(s);
      if (hit >= 0)
        return Contact{s.owner, world[hit].owner,
                       describe(s.owner) + " touches " + describe(world[hit].owner)};
    }
    if (!include_self) return std::nullopt;
    for (const auto& [i, j] : only_moving ? moving_pairs : self_pairs) {
      if (pair_hits(shapes[i].self(), shapes[i].self_half, shapes[j].self(), shapes[j].self_half,
                    shapes[i].self_margin + shapes[j].self_margin))
        return Contact{shapes[i].owner, shapes[j].owner,
                       describe(shapes[i].owner) + " touches " + describe(shapes[j].owner)};
    }
    return std::nullopt;
  }

  void build(const WorldState& state);
};

void CollisionWorld::Impl::build(const WorldState& state) {
  const SceneModel& s = *scene;
  assert(agent >= 0 && agent < static_cast<int>(s.agents.size()));
  robot = s.agents[agent].robot.get();
  assert(robot && "collision worlds are built for robots");
  auto add_world = [&](const Shape& shape, const Pose& pose, const ShapeOwner& owner) {
    if (owner_listed(options.ignored, owner)) return;
    WorldEntry entry;
    entry.object = std::make_unique<fcl::CollisionObjectd>(make_geometry(shape, 0), pose);
    // User data: index + 1, so that query objects (null) are told apart.
    entry.object->setUserData(
        reinterpret_cast<void*>(static_cast<std::intptr_t>(world.size()) + 1));
    entry.object->computeAABB();
    entry.fcl_box = Aabb{entry.object->getAABB().min_, entry.object->getAABB().max_};
    entry.owner = owner;
    entry.half = bounding_half_extents(shape, 0);
    entry.pose = pose;
    entry.box = box_around(pose, entry.half);
    clearance.add_world(PlacedBox{pose, entry.half});
    world.push_back(std::move(entry));
  };
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    if (body_present(s, state, static_cast<int>(i)))
      add_world(s.bodies[i].shape, s.bodies[i].pose,
                ShapeOwner{ShapeOwner::Kind::kStatic, static_cast<int>(i), 0});
  const AgentState& me = state.agents[agent];
  for (std::size_t i = 0; i < s.objects.size() && i < state.objects.size(); ++i) {
    const ObjectState& o = state.objects[i];
    const bool in_my_hand =
        std::find(me.held.begin(), me.held.end(), static_cast<int>(i)) != me.held.end();
    if (!o.present || o.holder == agent || in_my_hand) continue;
    add_world(s.objects[i].shape, o.pose,
              ShapeOwner{ShapeOwner::Kind::kObject, static_cast<int>(i), 0});
  }
  for (std::size_t a = 0; a < s.agents.size() && a < state.agents.size(); ++a) {
    if (static_cast<int>(a) == agent || !state.agents[a].present) continue;
    std::vector<PlacedShape> body;
    append_agent_shapes(s, state, static_cast<int>(a), body);
    for (const PlacedShape& p : body) add_world(p.shape, p.pose, p.owner);
  }
  std::vector<fcl::CollisionObjectd*> objects;
  for (WorldEntry& e : world) objects.push_back(e.object.get());
  manager.registerObjects(objects);
  manager.setup();

  // The robot's own shapes, then the objects its hands hold.
  for (std::size_t l = 0; l < robot->links().size(); ++l) {
    for (const LinkShape& ls : robot->links()[l].shapes) {
      RobotShape r;
      r.object = std::make_unique<fcl::CollisionObjectd>(make_geometry(ls.shape, options.padding));
      if (options.self_padding != options.padding)
        r.self_object =
            std::make_unique<fcl::CollisionObjectd>(make_geometry(ls.shape, options.self_padding));
      r.link = static_cast<int>(l);
      if (ls.shape.kind == ShapeKind::kMesh) {
        r.margin = options.padding;
        r.self_margin = options.self_padding;
        const Vec3 side = 2 * bounding_half_extents(ls.shape, options.padding);
        if (r.margin > 0) {
          r.proxy = std::make_unique<fcl::CollisionObjectd>(
              std::make_shared<fcl::Boxd>(side.x(), side.y(), side.z()));
          r.proxy->setUserData(nullptr);
        }
      }
      r.origin = ls.origin;
      r.owner = ShapeOwner{ShapeOwner::Kind::kAgent, agent, static_cast<int>(l)};
      r.radius = bounding_radius(ls.shape) + options.padding;
      r.reach = padded_bounding_radius(ls.shape, options.padding);
      r.round = is_round(ls.shape);
      r.half = bounding_half_extents(ls.shape, options.padding);
      r.self_half = bounding_half_extents(ls.shape, options.self_padding);
      shapes.push_back(std::move(r));
    }
  }
  std::vector<int> held_hand_link(shapes.size(), -1);
  if (options.check_held_objects) {
    // Held objects: ObjectState::holder and ::hand (as apply_holding reads them), and the
    // agent's per-hand list.
    std::vector<int> held(robot->hands().size(), -1);
    for (std::size_t i = 0; i < state.objects.size() && i < s.objects.size(); ++i) {
      const ObjectState& o = state.objects[i];
      if (o.holder == agent && o.hand >= 0 && o.hand < static_cast<int>(held.size()))
        held[o.hand] = static_cast<int>(i);
    }
    for (std::size_t h = 0; h < held.size() && h < me.held.size(); ++h)
      if (held[h] < 0) held[h] = me.held[h];
    for (std::size_t h = 0; h < held.size(); ++h) {
      const int object = held[h];
      if (object < 0 || object >= static_cast<int>(s.objects.size())) continue;
      const RobotHand& hand = robot->hands()[h];
      RobotShape r;
      r.object = std::make_unique<fcl::CollisionObjectd>(
          make_geometry(s.objects[object].shape, options.padding));
      if (options.self_padding != options.padding)
        r.self_object = std::make_unique<fcl::CollisionObjectd>(
            make_geometry(s.objects[object].shape, options.self_padding));
      r.link = hand.link;
      r.origin = hand.grasp;
      r.owner = ShapeOwner{ShapeOwner::Kind::kObject, object, 0};
      r.radius = bounding_radius(s.objects[object].shape) + options.padding;
      r.reach = padded_bounding_radius(s.objects[object].shape, options.padding);
      r.round = is_round(s.objects[object].shape);
      r.half = bounding_half_extents(s.objects[object].shape, options.padding);
      r.self_half = bounding_half_extents(s.objects[object].shape, options.self_padding);
      shapes.push_back(std::move(r));
      held_hand_link.push_back(hand.link);
    }
  }

  std::vector<SelfShape> self_shapes;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    self_shapes.push_back(SelfShape{shapes[i].link, held_hand_link[i]});
  self_pairs = self_collision_pairs(*robot, self_shapes);
  moving_pairs = self_pairs;
}

CollisionWorld::CollisionWorld(std::shared_ptr<const SceneModel> scene, const WorldState& world,
                               int agent, const CollisionOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->scene = std::move(scene);
  impl_->agent = agent;
  impl_->options = options;
  impl_->build(world);
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

bool CollisionWorld::is_valid(const Pose2& base, const Eigen::VectorXd& q) const {
  return !first_contact(base, q).has_value();
}

std::optional<Contact> CollisionWorld::first_contact(const Pose2& base,
                                                     const Eigen::VectorXd& q) const {
  impl_->place_shapes(base, q);
  return impl_->contact(false, true);
}

double CollisionWorld::min_distance(const Pose2& base, const Eigen::VectorXd& q) const {
  impl_->place_shapes(base, q);
  double best = std::numeric_limits<double>::infinity();
  fcl::DistanceRequestd request;
  auto measure = [&](const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b,
                     double margin) {
    fcl::DistanceResultd result;
    best = std::min(best, fcl::distance(a, b, request, result) - margin);
  };
  for (const auto& s : impl_->shapes)
    for (const auto& w : impl_->world) measure(s.object.get(), w.object.get(), s.margin);
  for (const auto& [i, j] : impl_->self_pairs) {
    const auto& a = impl_->shapes[i];
    const auto& b = impl_->shapes[j];
    measure(a.self(), b.self(), a.self_margin + b.self_margin);
  }
  return best;
}

void CollisionWorld::fix_joints(const Eigen::VectorXd& q) {
  Impl& m = *impl_;
  forward_kinematics(*m.robot, Pose2{}, q, m.link_world);
  m.placed_for_arm = false;
  m.fixed_radius = 0;
  m.clearance.clear_robot();
  for (auto& s : m.shapes) {
    s.in_base = m.link_world[s.link] * s.origin;
    s.moving = true;
    s.ball = s.half.norm() + 1e-3;
    const double across = s.in_base.translation().head<2>().norm();
    m.fixed_radius = std::max(m.fixed_radius, across + s.radius);
    m.clearance.add_robot(PlacedBox{s.in_base, s.half}, s.reach, s.round);
  }
}

bool CollisionWorld::is_valid_base(const Pose2& base) const {
  Impl& m = *impl_;
  assert(m.clearance.bound(base).max.z() > m.clearance.bound(base).min.z() && "fix_joints first");
  m.placed_for_arm = false;
  // The entries FCL's broadphase finds (its boxes overlap an upright box around the robot's
  // padded shapes), by a scan of the world's few dozen: cheaper than its tree.
  const Aabb bound = m.clearance.bound(base);
  m.candidates.clear();
  for (std::size_t c = 0; c < m.world.size(); ++c)
    if (overlaps(bound, m.world[c].fcl_box)) m.candidates.push_back(static_cast<int>(c));
  if (m.candidates.empty()) return true;
  // Each shape's ball first (its centre is cheap), placed only when a candidate is near.
  const Pose lift = to_pose(base);
  for (const auto& s : m.shapes) {
    const Vec3 centre = lift.linear() * s.in_base.translation() + lift.translation();
    const Vec3 reach = Vec3::Constant(s.ball);
    bool placed = false;
    for (int c : m.candidates) {
      if (!overlaps(Aabb{centre - reach, centre + reach}, m.world[c].box)) continue;
      if (!std::exchange(placed, true)) s.place(lift * s.in_base);
      if (m.placed_touches(s, m.world[c])) return false;
    }
  }
  return true;
}

double CollisionWorld::fixed_radius() const { return impl_->fixed_radius; }

void CollisionWorld::begin_base_edge(const Vec3& step) const { impl_->clearance.begin_edge(step); }

double CollisionWorld::base_free_steps(const Pose2& base, int index, double enough) const {
  return impl_->clearance.free_steps(base, index, enough);
}

void CollisionWorld::fix_base_for_arm(const Pose2& base, const Eigen::VectorXd& q, int hand) {
  Impl& m = *impl_;
  const RobotModel& robot = *m.robot;
  const RobotHand& h = robot.hands()[hand];
  std::vector<bool> moving_link(robot.links().size(), false);
  m.arm_chain.clear();
  int first_joint = -1;
  for (std::size_t j = 0; j < robot.joints().size(); ++j) {
    const RobotJoint& joint = robot.joints()[j];
    const int by = joint.moved_by();  // an arm joint, or a mimic of one
    const bool arm_joint = by >= 0 && std::find(h.arm_q_indices.begin(), h.arm_q_indices.end(),
                                                by) != h.arm_q_indices.end();
    if (arm_joint && first_joint < 0) first_joint = static_cast<int>(j);
    if (arm_joint || moving_link[joint.parent_link]) {
      moving_link[joint.child_link] = true;
      m.arm_chain.push_back(static_cast<int>(j));
    }
  }
  m.place_shapes(base, q);
  const Vec3 pivot = first_joint >= 0 ? Vec3(m.link_world[robot.joints()[first_joint].parent_link] *
                                             robot.joints()[first_joint].origin.translation())
                                      : m.link_world[0].translation();
  m.lever = 0;
  for (auto& s : m.shapes) {
    s.moving = moving_link[s.link];
    if (s.moving)
      m.lever = std::max(m.lever, (s.object->getTranslation() - pivot).norm() + s.radius);
  }
  m.moving_pairs.clear();
  for (const auto& [i, k] : m.self_pairs)
    if (m.shapes[i].moving || m.shapes[k].moving) m.moving_pairs.emplace_back(i, k);
  m.base_for_arm = base;
  m.q_for_arm = q;
  m.placed_for_arm = true;
}

bool CollisionWorld::is_valid_arm(const Eigen::VectorXd& q) const {
  Impl& m = *impl_;
  // Forward kinematics of the arm's chain only: the other links stay where fix_base_for_arm put
  // them (same joint model as engine::forward_kinematics; the tests compare the two).
  if (!m.placed_for_arm) {
    m.place_shapes(m.base_for_arm, m.q_for_arm);
    m.placed_for_arm = true;
  }
  // parent * origin * motion, written out (the same products, inlined).
  for (int j : m.arm_chain) {
    const RobotJoint& joint = m.robot->joints()[j];
    const Pose& parent = m.link_world[joint.parent_link];
    Pose& child = m.link_world[joint.child_link];
    const Eigen::Matrix3d r = parent.linear() * joint.origin.linear();
    child.translation() = parent.linear() * joint.origin.translation() + parent.translation();
    child.linear() = r;
    if (!joint.moves()) continue;
    const double value = joint.value(q);
    if (joint.type == RobotJoint::Type::kPrismatic)
      child.translation() = r * (joint.axis * value) + child.translation();
    else
      child.linear() = r * Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
  }
  for (const auto& s : m.shapes) {
    if (s.moving) s.place(m.link_world[s.link] * s.origin);
  }
  return m.moving_shapes_free();
}

double CollisionWorld::arm_lever() const { return impl_->lever; }

}  // namespace selfsim
