// Clearance proofs for base motions: the shape-box pairs at heights that meet, and for each the
// gaps that a step of a straight base edge eats into.
#include "planners/collision_clearance.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "planners/box_overlap.hpp"

namespace selfsim {
namespace {

constexpr double kEndless = std::numeric_limits<double>::infinity();

// How many steps that each eat `per_step` of a gap `gap` it takes to use it up (less kCertainty);
// below 0 when the gap proves nothing.
double steps_within(double gap, double per_step) {
  const double room = gap - BaseClearance::kCertainty;
  if (room <= 0) return -1;
  return per_step > 0 ? room / per_step : kEndless;
}

}  // namespace

void BaseClearance::add_world(const PlacedBox& box) {
  World w{box, box_around(box.pose, box.half), Vec3::Zero()};
  for (int j = 0; j < 3; ++j) w.flat[j] = box.pose.linear().col(j).head<2>().norm();
  world_.push_back(w);
  paired_ = false;
}

void BaseClearance::clear_robot() {
  shapes_.clear();
  bound_half_ = Vec3::Zero();
  bound_z_ = lever_ = 0;
  z_low_ = 1e300;
  z_high_ = -1e300;
  paired_ = false;
}

void BaseClearance::add_robot(const PlacedBox& box, double reach, bool round) {
  const Vec3& at = box.pose.translation();
  const double lever = at.head<2>().norm() + reach;
  shapes_.push_back(Shape{box, reach, lever, round});
  lever_ = std::max(lever_, lever);
  z_low_ = std::min(z_low_, at.z() - reach);
  z_high_ = std::max(z_high_, at.z() + reach);
  // An upright box holding every ball, whatever the heading.
  bound_half_ = Vec3(lever_, lever_, 0.5 * std::max(z_high_ - z_low_, 1e-6));
  bound_z_ = (z_low_ + z_high_) / 2;
  paired_ = false;
}

Aabb BaseClearance::bound(const Pose2& base) const {
  const Vec3 centre(base.x, base.y, bound_z_);
  return Aabb{centre - bound_half_, centre + bound_half_};
}

void BaseClearance::pair_up() const {
  pairs_.clear();
  first_pair_.assign(world_.size() + 1, 0);
  for (std::size_t w = 0; w < world_.size(); ++w) {
    first_pair_[w] = static_cast<int>(pairs_.size());
    const Aabb& around = world_[w].around;
    for (std::size_t i = 0; i < shapes_.size(); ++i) {
      // A base motion keeps every height: the shape's, from its ball or its box.
      const Shape& s = shapes_[i];
      const double z = s.box.pose.translation().z();
      const double up = std::min(s.reach, s.box.pose.linear().row(2).cwiseAbs().dot(s.box.half));
      if (z - up > around.max.z() + kCertainty || z + up < around.min.z() - kCertainty) continue;
      Pair pair;
      pair.shape = static_cast<int>(i);
      pair.world = static_cast<int>(w);
      pairs_.push_back(pair);
    }
  }
  first_pair_[world_.size()] = static_cast<int>(pairs_.size());
  placed_.assign(shapes_.size(), Eigen::Matrix3d::Identity());
  is_placed_.assign(shapes_.size(), 0);
  tightest_ = 0;
  paired_ = true;
}

double BaseClearance::pair_steps(const Pair& pair, const Pose& lift, double best) const {
  const Shape& s = shapes_[pair.shape];
  const World& w = world_[pair.world];
  const double turn = step_.z();
  const double any_way = step_.head<2>().norm() + s.lever * turn;  // a point's move in a step
  // The shape's ball against the box's axis-aligned box first: cheap, and often enough.
  const Vec3 centre = lift * s.box.pose.translation();
  const Vec3 ball = Vec3::Constant(s.reach);
  const double far = box_distance(Aabb{centre - ball, centre + ball}, w.around);
  double steps = steps_within(far, any_way);
  if (steps >= best) return steps;
  if (!is_placed_[pair.shape]) {
    placed_[pair.shape] = lift.linear() * s.box.pose.linear();
    is_placed_[pair.shape] = 1;
  }
  // Gaps along the box's face normals, which stay put (a step eats only its part along one),
  // and along the shape's own axes, which turn with it (a gap in every direction, as any gap).
  const Eigen::Matrix3d& a = placed_[pair.shape];
  const Eigen::Matrix3d& b = w.box.pose.linear();
  const Vec3& ha = s.box.half;
  const Vec3& hb = w.box.half;
  const Vec3 t = w.box.pose.translation() - centre;
  double gap = far;
  Vec3 support;  // the shape's reach along the box's normals
  if (s.round) {
    // About its axis, a shape of radius ha.x and half length ha.z reaches no farther than that.
    const Vec3 axis = a.col(2);
    const Vec3 c = b.transpose() * axis;
    gap = std::max(gap, std::abs(t.dot(axis)) - ha.z() - c.cwiseAbs().dot(hb));
    for (int j = 0; j < 3; ++j)
      support[j] = ha.z() * std::abs(c[j]) + ha.x() * std::sqrt(std::max(0.0, 1 - c[j] * c[j]));
  } else {
    const Eigen::Matrix3d m = (a.transpose() * b).cwiseAbs();
    for (int k = 0; k < 3; ++k)
      gap = std::max(gap, std::abs(t.dot(a.col(k))) - ha[k] - m.row(k).dot(hb));
    support = m.transpose() * ha;
  }
  const Vec3 along = (b.transpose() * t).cwiseAbs() - hb - support;
  for (int j = 0; j < 3; ++j) {
    const double eaten =
        std::abs(step_.x() * b(0, j) + step_.y() * b(1, j)) + s.lever * turn * w.flat[j];
    steps = std::max(steps, steps_within(along[j], eaten));
  }
  return std::max(steps, steps_within(std::max(gap, along.maxCoeff()), any_way));
}

void BaseClearance::begin_edge(const Vec3& step) const {
  if (!paired_) pair_up();
  step_ = Vec3(step.x(), step.y(), std::abs(step.z()));
  ++edge_;
}

double BaseClearance::free_steps(const Pose2& base, int index, double enough) const {
  assert(paired_ && "begin_edge first");
  std::fill(is_placed_.begin(), is_placed_.end(), 0);
  Pose lift = Pose::Identity();
  const double c = std::cos(base.yaw), s = std::sin(base.yaw);
  lift.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
  lift.translation() = Vec3(base.x, base.y, 0);
  double best = enough;
  bool failed = false;
  // Works out the pair's proof unless one made at another pose of the edge, for what is left of
  // it, already reaches as far as the best so far.
  const auto prove = [&](int k) {
    Pair& pair = pairs_[k];
    if (pair.edge == edge_ && pair.steps - std::abs(index - pair.index) >= best) return;
    const double steps = pair_steps(pair, lift, best);
    if (steps < best) tightest_ = k;
    if (steps < 0) {
      failed = true;  // this pair may touch: an exact test decides
      return;
    }
    pair.edge = edge_;
    pair.index = index;
    pair.steps = steps;
    best = std::min(best, steps);
  };
  // The pair that bounded the last answer first: it bounds most answers, and sets the bar that
  // the others mostly clear.
  if (!pairs_.empty()) prove(tightest_);
  const Aabb around = bound(base);
  const double any_way = step_.head<2>().norm() + lever_ * step_.z();
  for (std::size_t w = 0; w < world_.size() && !failed; ++w) {
    if (first_pair_[w] == first_pair_[w + 1]) continue;
    if (steps_within(box_distance(around, world_[w].around), any_way) >= best) continue;
    for (int k = first_pair_[w]; k < first_pair_[w + 1] && !failed; ++k) prove(k);
  }
  return failed ? -1 : best;
}

}  // namespace selfsim
