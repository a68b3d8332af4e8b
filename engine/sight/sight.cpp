// Sight lines: a bounding-box prefilter, then exact segment tests in each primitive's frame.
#include "engine/sight/sight.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "engine/model/bodies.hpp"
#include "engine/sight/mesh_sight.hpp"

namespace selfsim {

namespace {

// Shapes whose bounding boxes the prefilter tests at once (a multiple of the vector width).
constexpr int kBlock = 16;

// Where padding boxes sit: a point no segment of a scene of sane size reaches.
constexpr float kFarAway = 1e30f;

// How much a single-precision bounding box is widened so that rounding in the prefilter (float
// arithmetic on coordinates up to a few kilometres) never rejects a shape the exact test would
// accept. A false alarm only costs an exact test.
inline float margin(double coordinate) { return float(1e-4 + 1e-6 * std::abs(coordinate)); }

// Narrows [lo, hi] to the parameters t at which origin + t * delta lies strictly inside the
// slab |x| < half on one axis. Returns false when that leaves nothing.
inline bool clip_slab(double origin, double delta, double half, double& lo, double& hi) {
  if (delta == 0) return std::abs(origin) < half;
  const double inverse = 1.0 / delta;
  double t0 = (-half - origin) * inverse;
  double t1 = (half - origin) * inverse;
  if (t0 > t1) std::swap(t0, t1);
  lo = std::max(lo, t0);
  hi = std::min(hi, t1);
  return lo < hi;
}

// Narrows [lo, hi] to where the line is strictly inside the infinite cylinder x^2 + y^2 < r^2.
inline bool clip_cylinder_side(const Vec3& origin, const Vec3& delta, double radius, double& lo,
                               double& hi) {
  const double a = delta.x() * delta.x() + delta.y() * delta.y();
  const double b = origin.x() * delta.x() + origin.y() * delta.y();  // half the linear term
  const double c = origin.x() * origin.x() + origin.y() * origin.y() - radius * radius;
  if (a == 0) return c < 0;
  const double discriminant = b * b - a * c;
  if (discriminant <= 0) return false;
  const double root = std::sqrt(discriminant);
  lo = std::max(lo, (-b - root) / a);
  hi = std::min(hi, (-b + root) / a);
  return lo < hi;
}

// Does the segment origin + t * delta, t in [0, 1], come strictly closer than `radius` to
// `centre`? (Its intersection with the open ball then has positive length.)
inline bool segment_enters_ball(const Vec3& origin, const Vec3& delta, const Vec3& centre,
                                double radius) {
  const Vec3 offset = origin - centre;
  const double length_squared = delta.squaredNorm();
  double t = length_squared > 0 ? -offset.dot(delta) / length_squared : 0;
  t = std::clamp(t, 0.0, 1.0);
  return (offset + t * delta).squaredNorm() < radius * radius;
}

// 1 / d per axis, a tiny component replaced by a tiny stand-in of the same sign (as in
// line_clear's prefilter) so that the slab tests below need no branch and never meet 0 * inf.
inline Vec3 inverse_of(const Vec3& d) {
  auto inverse = [](double x) {
    constexpr double kTiny = 1e-20;
    return 1.0 / (std::abs(x) < kTiny ? std::copysign(kTiny, x) : x);
  };
  return Vec3(inverse(d.x()), inverse(d.y()), inverse(d.z()));
}

// Does the segment t * d, t in [0, 1], meet the box [low, high] (`inverse`: 1 / d by
// inverse_of)? Touching counts.
inline bool slab_interval_meets(const Vec3& inverse, const Vec3& low, const Vec3& high) {
  const double x0 = low.x() * inverse.x(), x1 = high.x() * inverse.x();
  const double y0 = low.y() * inverse.y(), y1 = high.y() * inverse.y();
  const double z0 = low.z() * inverse.z(), z1 = high.z() * inverse.z();
  const double lo =
      std::max(std::max(std::min(x0, x1), std::min(y0, y1)), std::max(std::min(z0, z1), 0.0));
  const double hi =
      std::min(std::min(std::max(x0, x1), std::max(y0, y1)), std::min(std::max(z0, z1), 1.0));
  return lo <= hi;
}

}  // namespace

SightIndex::SightIndex(std::vector<PlacedShape> shapes) { assign(shapes, false); }

void SightIndex::assign(std::vector<PlacedShape>& shapes, bool keep_same) {
  // The new shapes in, the old ones out to the caller (its storage to reuse), after telling
  // which shapes are the same as before at the same place in the list.
  shapes_.swap(shapes);
  const std::vector<PlacedShape>& old = shapes;
  old_prepared_.swap(prepared_);
  old_slot_of_.swap(slot_of_);
  const std::size_t count = shapes_.size();
  kept_.assign(count, 0);
  boxes_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (keep_same && i < old.size() && same_bits(shapes_[i], old[i])) {
      kept_[i] = 1;  // its box is still in boxes_[i], its prepared entry in old_prepared_
    } else {
      boxes_[i] = bounding_box(shapes_[i]);
    }
  }
  // Big shapes (walls, tables, torsos) block most lines; testing them first ends blocked
  // queries sooner. The order never changes an answer, only how fast it comes.
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), 0);
  volumes_.resize(count);
  for (std::size_t i = 0; i < count; ++i) volumes_[i] = (boxes_[i].max - boxes_[i].min).prod();
  std::sort(order_.begin(), order_.end(), [this](int a, int b) {
    const double va = volumes_[a], vb = volumes_[b];
    return va > vb || (va == vb && a < b);
  });
  padded_ = int((count + kBlock - 1) / kBlock * kBlock);
  // Padding boxes sit far away as points: no segment of a sane scene reaches them.
  bounds_.assign(6 * std::size_t(padded_), kFarAway);
  prepared_.clear();
  prepared_.reserve(count);
  slot_of_.resize(count);
  for (std::size_t slot = 0; slot < count; ++slot) {
    const int i = order_[slot];
    slot_of_[i] = int(slot);
    if (kept_[i]) {
      const Prepared& prepared = old_prepared_[old_slot_of_[i]];
      for (int axis = 0; axis < 3; ++axis) {
        bounds_[axis * padded_ + slot] = float(prepared.low[axis]);
        bounds_[(axis + 3) * padded_ + slot] = float(prepared.high[axis]);
      }
      prepared_.push_back(prepared);
      continue;
    }
    const PlacedShape& placed = shapes_[i];
    const Aabb& box = boxes_[i];
    Prepared prepared;
    for (int axis = 0; axis < 3; ++axis) {
      bounds_[axis * padded_ + slot] = float(box.min[axis]) - margin(box.min[axis]);
      bounds_[(axis + 3) * padded_ + slot] = float(box.max[axis]) + margin(box.max[axis]);
      prepared.low[axis] = bounds_[axis * padded_ + slot];
      prepared.high[axis] = bounds_[(axis + 3) * padded_ + slot];
    }
    prepared.shape_from_world_rotation = placed.pose.linear().transpose();
    prepared.centre = placed.pose.translation();
    prepared.kind = placed.shape.kind;
    prepared.owner = placed.owner;
    prepared.ball_radius = bounding_radius(placed.shape);
    prepared.mesh = placed.shape.mesh.get();
    prepared.half = placed.shape.kind == ShapeKind::kBox || placed.shape.kind == ShapeKind::kMesh
                        ? Vec3(placed.shape.size / 2)
                        : Vec3(placed.shape.radius, placed.shape.radius, placed.shape.length / 2);
    prepared_.push_back(prepared);
  }
}

bool SightIndex::blocks(const Prepared& shape, const Vec3& from, const Vec3& delta) const {
  if (shape.kind == ShapeKind::kSphere) {
    return segment_enters_ball(from, delta, shape.centre, shape.half.x());
  }
  return blocks(shape, from, shape.shape_from_world_rotation * (from - shape.centre), delta);
}

bool SightIndex::blocks(const Prepared& shape, const Vec3& from, const Vec3& origin,
                        const Vec3& delta) const {
  if (shape.kind == ShapeKind::kSphere) {
    return segment_enters_ball(from, delta, shape.centre, shape.half.x());
  }
  const Vec3 direction = shape.shape_from_world_rotation * delta;
  double lo = 0;
  double hi = 1;
  switch (shape.kind) {
    case ShapeKind::kBox:
      return clip_slab(origin.x(), direction.x(), shape.half.x(), lo, hi) &&
             clip_slab(origin.y(), direction.y(), shape.half.y(), lo, hi) &&
             clip_slab(origin.z(), direction.z(), shape.half.z(), lo, hi);
    case ShapeKind::kCylinder:
      return clip_slab(origin.z(), direction.z(), shape.half.z(), lo, hi) &&
             clip_cylinder_side(origin, direction, shape.half.x(), lo, hi);
    case ShapeKind::kCapsule: {
      // A capsule is a cylinder between two balls; its interior is covered by theirs.
      if (clip_slab(origin.z(), direction.z(), shape.half.z(), lo, hi) &&
          clip_cylinder_side(origin, direction, shape.half.x(), lo, hi)) {
        return true;
      }
      const Vec3 cap(0, 0, shape.half.z());
      return segment_enters_ball(origin, direction, cap, shape.half.x()) ||
             segment_enters_ball(origin, direction, -cap, shape.half.x());
    }
    case ShapeKind::kMesh:
      return segment_crosses_mesh(*shape.mesh, origin, direction);
    case ShapeKind::kSphere:
      break;
  }
  return false;
}

bool SightIndex::line_clear(const Vec3& from, const Vec3& to, const SightIgnore& ignore) const {
  assert(from.allFinite() && to.allFinite());
  const Vec3 delta = to - from;
  // Tiny components get a tiny stand-in of the same sign, so the box test needs no branch per
  // axis and never meets 0 * inf: an axis-parallel line gets huge slab parameters with the
  // right signs. The stand-in moves the line by far less than the boxes' margin.
  auto inverse = [](double d) {
    constexpr double kTiny = 1e-20;
    return float(1.0 / (std::abs(d) < kTiny ? std::copysign(kTiny, d) : d));
  };
  const float inv_x = inverse(delta.x());
  const float inv_y = inverse(delta.y());
  const float inv_z = inverse(delta.z());
  const float fx = float(from.x()), fy = float(from.y()), fz = float(from.z());
  const float* min_x = bounds_.data();
  const float* min_y = min_x + padded_;
  const float* min_z = min_y + padded_;
  const float* max_x = min_z + padded_;
  const float* max_y = max_x + padded_;
  const float* max_z = max_y + padded_;
  const int shape_count = int(prepared_.size());
  for (int base = 0; base < padded_; base += kBlock) {
    // A fixed-length loop without branches, which the compiler turns into vector code.
    unsigned char touched[kBlock];
    for (int j = 0; j < kBlock; ++j) {
      const int i = base + j;
      const float tx0 = (min_x[i] - fx) * inv_x, tx1 = (max_x[i] - fx) * inv_x;
      const float ty0 = (min_y[i] - fy) * inv_y, ty1 = (max_y[i] - fy) * inv_y;
      const float tz0 = (min_z[i] - fz) * inv_z, tz1 = (max_z[i] - fz) * inv_z;
      const float lo = std::max(std::max(std::min(tx0, tx1), std::min(ty0, ty1)),
                                std::max(std::min(tz0, tz1), 0.0f));
      const float hi = std::min(std::min(std::max(tx0, tx1), std::max(ty0, ty1)),
                                std::min(std::max(tz0, tz1), 1.0f));
      touched[j] = lo <= hi;
    }
    const int end = std::min(base + kBlock, shape_count);
    for (int i = base; i < end; ++i) {
      if (!touched[i - base]) continue;
      const Prepared& shape = prepared_[i];
      if (ignore.count > 0 && ignore.ignores(shape.owner)) continue;
      if (blocks(shape, from, delta)) return false;
    }
  }
  return true;
}

bool SightIndex::may_block(int i, const Vec3& from, const Vec3& axis, double axis_squared,
                           double radius) const {
  const Prepared& shape = prepared_[i];
  const Vec3 offset = shape.centre - from;
  const double t = axis_squared > 0 ? std::clamp(offset.dot(axis) / axis_squared, 0.0, 1.0) : 0.0;
  const double reach = shape.ball_radius + radius + 1e-9;
  if ((offset - t * axis).squaredNorm() >= reach * reach) return false;
  // Balls are loose around flat shapes (walls, table tops): also ask the shape's bounding box
  // grown by `radius`, which holds every point within `radius` of the box.
  return box_meets(i, from, inverse_of(axis), radius);
}

bool SightIndex::shape_may_block(int shape, const Vec3& from, const Vec3& centre,
                                 double radius) const {
  const Vec3 axis = centre - from;
  return may_block(slot_of_[shape], from, axis, axis.squaredNorm(), radius);
}

inline bool SightIndex::box_meets(int i, const Vec3& from, const Vec3& inverse_axis,
                                  double radius) const {
  const Prepared& shape = prepared_[i];
  return slab_interval_meets(inverse_axis, shape.low - Vec3::Constant(radius) - from,
                             shape.high + Vec3::Constant(radius) - from);
}

void SightIndex::look_from(const Vec3& eye, SightFan& fan) const {
  fan.eye_ = eye;
  fan.shapes_.resize(prepared_.size());
  for (std::size_t i = 0; i < prepared_.size(); ++i) {
    const Prepared& shape = prepared_[i];
    SightFan::Seen& seen = fan.shapes_[i];
    const Vec3 offset = shape.centre - eye;
    const double distance = offset.norm();
    if (distance <= shape.ball_radius) {
      seen = SightFan::Seen{0, 0, 0, -1, 0, -std::numeric_limits<double>::infinity()};
      continue;
    }
    const double sine = shape.ball_radius / distance;
    seen = SightFan::Seen{offset.x() / distance,
                          offset.y() / distance,
                          offset.z() / distance,
                          std::sqrt(std::max(0.0, 1 - sine * sine)),
                          sine,
                          distance - shape.ball_radius};
  }
}

void SightIndex::gather(const SightFan& fan, const Vec3& centre, double radius,
                        const SightIgnore& ignore, SightBundle& bundle) const {
  const Vec3& from = fan.eye_;
  const Vec3 axis = centre - from;
  const double distance = axis.norm();
  // An eye inside (or at) the target's ball: every direction is in the cone.
  if (!(distance > radius * (1 + 1e-9) + 1e-9)) {
    gather(from, centre, radius, ignore, bundle);
    return;
  }
  bundle.from_ = from;
  bundle.centre_ = centre;
  bundle.radius_ = radius;
  bundle.candidates_.clear();
  // Every segment from the eye to a point within `radius` of `centre` lies within the cone
  // tangent to that ball, and ends no farther than distance + radius: a shape whose ball lies
  // outside the cone, or wholly beyond that, blocks none of them. Slacks far above rounding.
  Cone cone;
  cone.direction = axis / distance;
  cone.sin_half = radius / distance;
  cone.cos_half = std::sqrt(std::max(0.0, 1 - cone.sin_half * cone.sin_half));
  cone.far = distance + radius + 1e-6 + 1e-9 * distance;
  const Vec3 inverse_axis = inverse_of(axis);
  for (int i = 0; i < int(prepared_.size()); ++i) {
    if (!fan_admits(fan, i, cone)) continue;
    if (ignore.count > 0 && ignore.ignores(prepared_[i].owner)) continue;
    if (box_meets(i, from, inverse_axis, radius)) add_candidate(i, bundle);
  }
}

void SightIndex::gather_within(const SightFan& fan, const SightBundle& within, const Vec3& centre,
                               double radius, SightBundle& bundle) const {
  const Vec3& from = fan.eye_;
  assert(from == within.from_);
  const Vec3 axis = centre - from;
  const double distance = axis.norm();
  if (!(distance > radius * (1 + 1e-9) + 1e-9)) {
    gather_within(within, centre, radius, bundle);
    return;
  }
  bundle.from_ = from;
  bundle.centre_ = centre;
  bundle.radius_ = radius;
  bundle.candidates_.clear();
  Cone cone;
  cone.direction = axis / distance;
  cone.sin_half = radius / distance;
  cone.cos_half = std::sqrt(std::max(0.0, 1 - cone.sin_half * cone.sin_half));
  cone.far = distance + radius + 1e-6 + 1e-9 * distance;
  const Vec3 inverse_axis = inverse_of(axis);
  for (const SightBundle::Candidate& candidate : within.candidates_) {
    const int i = candidate.shape;
    if (fan_admits(fan, i, cone) && box_meets(i, from, inverse_axis, radius)) {
      bundle.candidates_.push_back(candidate);
    }
  }
}

void SightIndex::add_candidate(int i, SightBundle& bundle) const {
  const Prepared& shape = prepared_[i];
  SightBundle::Candidate& candidate = bundle.candidates_.emplace_back();
  candidate.shape = i;
  candidate.sphere = shape.kind == ShapeKind::kSphere;
  // Spheres are tested in world coordinates; the others from `from` in their own frame.
  candidate.origin = shape.kind == ShapeKind::kSphere
                         ? Vec3(bundle.from_)
                         : Vec3(shape.shape_from_world_rotation * (bundle.from_ - shape.centre));
  candidate.low = shape.low - bundle.from_;
  candidate.high = shape.high - bundle.from_;
}

void SightIndex::gather(const Vec3& from, const Vec3& centre, double radius,
                        const SightIgnore& ignore, SightBundle& bundle) const {
  bundle.from_ = from;
  bundle.centre_ = centre;
  bundle.radius_ = radius;
  bundle.candidates_.clear();
  // Every segment from `from` to a point p within `radius` of `centre` stays within `radius`
  // of the segment from `from` to `centre` (its point at t is t * (p - centre) away), so a
  // shape whose ball is farther than that can block none of them.
  const Vec3 axis = centre - from;
  const double axis_squared = axis.squaredNorm();
  for (int i = 0; i < int(prepared_.size()); ++i) {
    if (ignore.count > 0 && ignore.ignores(prepared_[i].owner)) continue;
    if (may_block(i, from, axis, axis_squared, radius)) add_candidate(i, bundle);
  }
}

void SightIndex::gather_within(const SightBundle& within, const Vec3& centre, double radius,
                               SightBundle& bundle) const {
  assert((centre - within.centre_).norm() + radius <= within.radius_ * (1 + 1e-9) + 1e-9);
  bundle.from_ = within.from_;
  bundle.centre_ = centre;
  bundle.radius_ = radius;
  bundle.candidates_.clear();
  const Vec3& from = within.from_;
  const Vec3 axis = centre - from;
  const double axis_squared = axis.squaredNorm();
  for (const SightBundle::Candidate& candidate : within.candidates_) {
    if (may_block(candidate.shape, from, axis, axis_squared, radius)) {
      bundle.candidates_.push_back(candidate);
    }
  }
}

bool SightIndex::line_clear(const SightBundle& bundle, const Vec3& to) const {
  assert((to - bundle.centre_).norm() <= bundle.radius_ * (1 + 1e-9) + 1e-9);
  const Vec3& from = bundle.from_;
  const Vec3 delta = to - from;
  const Vec3 inverse = inverse_of(delta);
  for (const SightBundle::Candidate& candidate : bundle.candidates_) {
    // The widened bounding box first, as line_clear's prefilter does: it holds the shape with a
    // margin, so a segment that misses it misses the shape, and the exact test is not needed.
    if (!candidate.sphere && !slab_interval_meets(inverse, candidate.low, candidate.high)) {
      continue;
    }
    if (blocks(prepared_[candidate.shape], from, candidate.origin, delta)) return false;
  }
  return true;
}

namespace {

// The parameter at which origin + t * delta first lies strictly inside the open ball, t in
// [0, 1], when it does for a stretch of positive length.
std::optional<double> ball_entry(const Vec3& origin, const Vec3& delta, const Vec3& centre,
                                 double radius) {
  const Vec3 offset = origin - centre;
  const double a = delta.squaredNorm();
  const double b = offset.dot(delta);
  const double c = offset.squaredNorm() - radius * radius;
  if (a == 0) return c < 0 ? std::optional<double>(0.0) : std::nullopt;
  const double discriminant = b * b - a * c;
  if (discriminant <= 0) return std::nullopt;
  const double root = std::sqrt(discriminant);
  const double lo = std::max(0.0, (-b - root) / a);
  const double hi = std::min(1.0, (-b + root) / a);
  if (!(lo < hi)) return std::nullopt;
  return lo;
}

}  // namespace

std::optional<double> segment_entry(const PlacedShape& placed, const Vec3& from, const Vec3& to) {
  const Vec3 delta = to - from;
  if (placed.shape.kind == ShapeKind::kSphere) {
    return ball_entry(from, delta, placed.pose.translation(), placed.shape.radius);
  }
  const Eigen::Matrix3d inverse = placed.pose.linear().transpose();
  const Vec3 origin = inverse * (from - placed.pose.translation());
  const Vec3 direction = inverse * delta;
  const double radius = placed.shape.radius;
  const double half_length = placed.shape.length / 2;
  double lo = 0;
  double hi = 1;
  switch (placed.shape.kind) {
    case ShapeKind::kBox: {
      const Vec3 half = placed.shape.size / 2;
      if (clip_slab(origin.x(), direction.x(), half.x(), lo, hi) &&
          clip_slab(origin.y(), direction.y(), half.y(), lo, hi) &&
          clip_slab(origin.z(), direction.z(), half.z(), lo, hi)) {
        return lo;
      }
      return std::nullopt;
    }
    case ShapeKind::kCylinder:
      if (clip_slab(origin.z(), direction.z(), half_length, lo, hi) &&
          clip_cylinder_side(origin, direction, radius, lo, hi)) {
        return lo;
      }
      return std::nullopt;
    case ShapeKind::kCapsule: {
      std::optional<double> first;
      if (clip_slab(origin.z(), direction.z(), half_length, lo, hi) &&
          clip_cylinder_side(origin, direction, radius, lo, hi)) {
        first = lo;
      }
      const Vec3 cap(0, 0, half_length);
      for (const Vec3& centre : {cap, Vec3(-cap)}) {
        const std::optional<double> t = ball_entry(origin, direction, centre, radius);
        if (t && (!first || *t < *first)) first = t;
      }
      return first;
    }
    case ShapeKind::kMesh:
      return segment_mesh_entry(*placed.shape.mesh, origin, direction);
    case ShapeKind::kSphere:
      break;
  }
  return std::nullopt;
}

}  // namespace selfsim
