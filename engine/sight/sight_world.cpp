// A world prepared once for everyone who perceives it: viewpoints, sample points, sightings.
#include "engine/sight/sight_world.hpp"

#include <algorithm>
#include <cassert>

namespace selfsim {

namespace {

// The kind of owner a target is, as an index into the owner groups: objects, then agents.
int owner_slot(const SceneModel& scene, const ShapeOwner& owner) {
  switch (owner.kind) {
    case ShapeOwner::Kind::kObject:
      return owner.index >= 0 && owner.index < int(scene.objects.size()) ? owner.index : -1;
    case ShapeOwner::Kind::kAgent:
      return owner.index >= 0 && owner.index < int(scene.agents.size())
                 ? int(scene.objects.size()) + owner.index
                 : -1;
    case ShapeOwner::Kind::kStatic:
      break;
  }
  return -1;
}

// Whether gaze_yaw() of human `agent` in `world` turns it to its tracked agent (computed from
// the two bases alone) rather than returning the heading its state records.
bool tracks_by_bases(const SceneModel& scene, const WorldState& world, int agent) {
  const Gaze& gaze = scene.agents[agent].gaze;
  if (gaze.mode != Gaze::Mode::kTrack || gaze.target < 0 ||
      gaze.target >= int(world.agents.size()) || !world.agents[gaze.target].present) {
    return false;
  }
  const Pose2& target = world.agents[gaze.target].base;
  const Pose2& base = world.agents[agent].base;
  const double dx = target.x - base.x, dy = target.y - base.y;
  return dx * dx + dy * dy > 1e-12;
}

ShapeOwner object_owner(int object) { return ShapeOwner{ShapeOwner::Kind::kObject, object, 0}; }
ShapeOwner agent_owner(int agent) { return ShapeOwner{ShapeOwner::Kind::kAgent, agent, 0}; }

}  // namespace

Viewpoint make_viewpoint(const SceneModel& scene, int observer, const Pose& eye) {
  const AgentModel& model = scene.agents[observer];
  Viewpoint view;
  view.eye = eye.translation();
  view.eye_from_world = eye.inverse();
  view.half_horizontal = model.fov_horizontal_deg * M_PI / 360;
  view.half_vertical = model.fov_vertical_deg * M_PI / 360;
  view.tan_half_horizontal = std::tan(std::min(view.half_horizontal, M_PI / 2 - 1e-9));
  view.tan_half_vertical = std::tan(std::min(view.half_vertical, M_PI / 2 - 1e-9));
  view.range = model.range;
  if (view.half_horizontal < M_PI / 2) {
    view.sin_half_horizontal = std::sin(view.half_horizontal);
    view.cos_half_horizontal = std::cos(view.half_horizontal);
  }
  const int head_part =
      model.kind == AgentModel::Kind::kRobot && model.robot ? model.robot->eyes().link : 1;
  view.head = ShapeOwner{ShapeOwner::Kind::kAgent, observer, head_part};
  return view;
}

SightWorld::SightWorld(const SceneModel& scene, const WorldState& world, Kinematics kinematics,
                       const SightIndex* index, SightScratch* scratch)
    : scene_(&scene), world_(&world), kinematics_(std::move(kinematics)) {
  reset(world, index, scratch, false);
}

void SightWorld::reset(const WorldState& world, const SightIndex* index, SightScratch* scratch,
                       bool keep_same) {
  const SceneModel& scene = *scene_;
  world_ = &world;
  index_ = index;
  scratch_ = scratch != nullptr ? scratch : &thread_scratch();
  // What this world prepared of a shape is kept only from its own index of the world before.
  const bool keep = keep_same && index == nullptr && own_index_current_;
  own_index_current_ = index == nullptr;
  if (index_ == nullptr) {
    world_shapes(scene, world, kinematics_, shape_storage_);
    if (!own_index_) own_index_ = std::make_unique<SightIndex>();
    own_index_->assign(shape_storage_, keep);
    index_ = own_index_.get();
  }
  // Each owner's shapes, grouped (a counting sort that keeps the index's order within one).
  const std::vector<PlacedShape>& shapes = index_->shapes();
  const int owners = int(scene.objects.size() + scene.agents.size());
  owner_first_.assign(owners + 1, 0);
  for (const PlacedShape& shape : shapes) {
    const int slot = owner_slot(scene, shape.owner);
    if (slot >= 0) ++owner_first_[slot + 1];
  }
  for (int slot = 0; slot < owners; ++slot) owner_first_[slot + 1] += owner_first_[slot];
  by_owner_.resize(owner_first_[owners]);
  std::vector<int> next(owner_first_.begin(), owner_first_.end() - 1);
  for (int i = 0; i < int(shapes.size()); ++i) {
    const int slot = owner_slot(scene, shapes[i].owner);
    if (slot >= 0) by_owner_[next[slot]++] = i;
  }
  // Each shape's sample points have their own place; a shape the same as the one at its place
  // in the world before keeps those computed then (the same bits: they follow from the shape).
  points_.resize(shapes.size() * kPointStride);
  point_count_.resize(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (!keep || !own_index_->kept(int(i))) point_count_[i] = 0;
  }
  radii_.resize(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) radii_[i] = bounding_radius(shapes[i].shape);
  const std::size_t agents = scene.agents.size();
  viewpoints_.resize(agents);
  viewpoint_ready_.assign(agents, 0);
  sightings_.resize(agents);
  for (Sighting& sighting : sightings_) {
    sighting.objects.clear();
    sighting.agents.clear();
  }
  places_seen_.resize(agents);
  for (std::vector<PlaceSeen>& asked : places_seen_) asked.clear();
  sighting_ready_.assign(agents, 0);
  will_be_asked_.assign(agents, 0);
  sightings_computed_ = 0;
  targets_reused_ = 0;
  reference_ = nullptr;
}

bool SightWorld::places(int observer) const {
  return observer >= 0 && observer < int(scene_->agents.size()) &&
         observer < int(world_->agents.size()) && world_->agents[observer].present;
}

const Viewpoint& SightWorld::viewpoint(int observer) {
  assert(places(observer));
  if (!viewpoint_ready_[observer]) {
    viewpoints_[observer] = make_viewpoint(*scene_, observer, kinematics_.agents[observer].eye);
    viewpoint_ready_[observer] = 1;
  }
  return viewpoints_[observer];
}

std::pair<int, int> SightWorld::shapes_of(const ShapeOwner& target) const {
  const int slot = owner_slot(*scene_, target);
  if (slot < 0) return {0, 0};
  return {owner_first_[slot], owner_first_[slot + 1]};
}

const Vec3* SightWorld::sample_points(int shape, int surface_points) {
  Vec3* points = points_.data() + std::size_t(shape) * kPointStride;
  if (point_count_[shape] == 0) {
    const PlacedShape& placed = index_->shapes()[shape];
    // As sample_point, with each shape's local samples computed once per thread.
    const Vec3* local = local_samples(placed.shape);
    points[0] = placed.pose.translation();
    for (int k = 0; k < surface_points; ++k) points[1 + k] = placed.pose * local[k];
    point_count_[shape] = 1 + surface_points;
  }
  assert(point_count_[shape] == 1 + surface_points);  // an owner's kind fixes how many
  return points;
}

double SightWorld::target_fraction(int observer, const ShapeOwner& target, int surface_points,
                                   double threshold) {
  const Viewpoint& view = viewpoint(observer);
  SightScratch& scratch = *scratch_;
  const SightFan& fan = scratch.fan;
  const auto [first, last] = shapes_of(target);
  const int per_shape = 1 + surface_points;
  const int total = (last - first) * per_shape;
  if (total == 0) return 0.0;
  const std::vector<PlacedShape>& shapes = index_->shapes();
  // First the points in view (cheap): a target with too few of them is not seen, whatever the
  // sight lines say, and needs no line at all.
  scratch.shapes.clear();
  int remaining = 0;  // points in view
  for (int k = first; k < last; ++k) {
    const int shape = by_owner_[k];
    const PlacedShape& placed = shapes[shape];
    const Vec3& centre = placed.pose.translation();
    // Wholly out of range: none of its points can be seen.
    if ((centre - view.eye).norm() - radii_[shape] > view.range) continue;
    const int where = view.ball_in_view(centre, radii_[shape]);
    if (where < 0) continue;
    const Vec3* points = sample_points(shape, surface_points);
    // Which of its points are in view, as bits (at most 15 points a shape).
    std::uint32_t in_view = (1u << per_shape) - 1;
    int count = per_shape;
    if (where == 0) {
      in_view = 0;
      count = 0;
      for (int p = 0; p < per_shape; ++p) {
        if (view.in_view(points[p])) {
          in_view |= 1u << p;
          ++count;
        }
      }
    }
    remaining += count;
    if (count > 0) scratch.shapes.push_back(SightScratch::InView{shape, points, in_view, count});
  }
  // The fewest points seen that reach `threshold` (double(n) / total grows with n, so
  // `double(n) / total < threshold` is `n < needed`): no division per line.
  int needed = std::clamp(int(std::clamp(threshold, 0.0, 1.0) * total) - 1, 0, total + 1);
  while (needed > 0 && !(double(needed - 1) / total < threshold)) --needed;
  while (needed <= total && double(needed) / total < threshold) ++needed;
  if (remaining < needed) return -1;
  SightIgnore ignore;
  ignore.add(target, true);
  ignore.add(view.head, false);
  // One gather around all the target's shapes in view, then each shape's bundle from it: the
  // same bundles as gathering each from every shape of the world, found among fewer.
  const bool nested = scratch.shapes.size() > 1;
  if (nested) {
    Vec3 low = Vec3::Constant(1e300), high = Vec3::Constant(-1e300);
    for (const SightScratch::InView& entry : scratch.shapes) {
      low = low.cwiseMin(shapes[entry.shape].pose.translation());
      high = high.cwiseMax(shapes[entry.shape].pose.translation());
    }
    const Vec3 centre = (low + high) / 2;
    double radius = 0;
    for (const SightScratch::InView& entry : scratch.shapes) {
      const PlacedShape& placed = shapes[entry.shape];
      radius = std::max(radius, (placed.pose.translation() - centre).norm() + radii_[entry.shape]);
    }
    // Wider by far more than rounding, so that the outer gather never misses a shape an inner
    // one would take.
    index_->gather(fan, centre, radius * (1 + 1e-9) + 1e-6, ignore, scratch.coarse);
    // Nothing can block a line to any of them: every point in view is seen.
    if (scratch.coarse.size() == 0) return double(remaining) / total;
  }
  int visible = 0;
  for (const SightScratch::InView& entry : scratch.shapes) {
    const PlacedShape& placed = shapes[entry.shape];
    const Vec3& centre = placed.pose.translation();
    const double radius = radii_[entry.shape];
    if (nested) {
      index_->gather_within(fan, scratch.coarse, centre, radius, scratch.bundle);
    } else {
      index_->gather(fan, centre, radius, ignore, scratch.bundle);
    }
    if (scratch.bundle.size() == 0) {  // nothing can block: every point in view is seen
      visible += entry.count;
      remaining -= entry.count;
      continue;
    }
    for (int p = 0; p < per_shape; ++p) {
      if (!(entry.in_view >> p & 1u)) continue;
      if (index_->line_clear(scratch.bundle, entry.points[p])) ++visible;
      --remaining;
      if (visible + remaining < needed) return -1;
    }
  }
  return double(visible) / total;
}

const Sighting& SightWorld::sighting(int observer) {
  static const Sighting kNothing;
  if (!places(observer)) return kNothing;
  Sighting& sighting = sightings_[observer];
  if (sighting_ready_[observer]) return sighting;
  ++sightings_computed_;
  const Vec3& eye = viewpoint(observer).eye;
  // What the world this one was prepared beside saw from the same eye, where it still holds.
  const Sighting* known = reference_sighting(observer);
  bool fan_ready = false;
  const auto fraction_of = [&](const ShapeOwner& target, int surface_points) {
    if (!fan_ready) {
      index_->look_from(eye, scratch_->fan);
      fan_ready = true;
    }
    return target_fraction(observer, target, surface_points, scene_->visibility_threshold);
  };
  const auto seen_in = [](const std::vector<Sighting::Seen>& seen, int index) {
    for (const Sighting::Seen& entry : seen) {
      if (entry.index == index) return &entry;
    }
    return static_cast<const Sighting::Seen*>(nullptr);
  };
  sighting.objects.reserve(world_->objects.size());
  sighting.agents.reserve(world_->agents.size());
  const double threshold = scene_->visibility_threshold;
  for (int object = 0; object < int(world_->objects.size()); ++object) {
    if (!world_->objects[object].present) continue;
    if (known != nullptr && reuses_target(eye, object)) {
      ++targets_reused_;
      if (const Sighting::Seen* seen = seen_in(known->objects, object)) {
        sighting.objects.push_back(*seen);
      }
      continue;
    }
    const double fraction = fraction_of(object_owner(object), kObjectSurfacePoints);
    if (fraction < threshold) continue;
    sighting.objects.push_back(Sighting::Seen{object, fraction});
  }
  for (int agent = 0; agent < int(world_->agents.size()); ++agent) {
    if (agent == observer || !world_->agents[agent].present) continue;
    if (known != nullptr && reuses_target(eye, int(world_->objects.size()) + agent)) {
      ++targets_reused_;
      if (const Sighting::Seen* seen = seen_in(known->agents, agent)) {
        sighting.agents.push_back(*seen);
      }
      continue;
    }
    const double fraction = fraction_of(agent_owner(agent), kBodySurfacePoints);
    if (fraction < threshold) continue;
    sighting.agents.push_back(Sighting::Seen{agent, fraction});
  }
  sighting_ready_[observer] = 1;
  return sighting;
}

double SightWorld::visible_fraction(int observer, const ShapeOwner& target) {
  if (!places(observer)) return 0;
  index_->look_from(viewpoint(observer).eye, scratch_->fan);
  if (target.kind == ShapeOwner::Kind::kObject) {
    if (target.index < 0 || target.index >= int(world_->objects.size()) ||
        !world_->objects[target.index].present) {
      return 0;
    }
    return target_fraction(observer, target, kObjectSurfacePoints, -1);
  }
  if (target.kind == ShapeOwner::Kind::kAgent) {
    if (target.index == observer || target.index < 0 ||
        target.index >= int(world_->agents.size()) || !world_->agents[target.index].present) {
      return 0;
    }
    return target_fraction(observer, target, kBodySurfacePoints, -1);
  }
  return 0;
}

bool SightWorld::place_in_view(int observer, const Vec3& point) {
  if (!places(observer)) return false;
  const Viewpoint& view = viewpoint(observer);
  if (!view.in_view(point)) return false;
  // Minds that believe alike ask about the same places: each line is cast once.
  std::vector<PlaceSeen>& asked = places_seen_[observer];
  for (const PlaceSeen& place : asked) {
    if (same_bits(place.point.data(), point.data(), 3)) return place.clear;
  }
  SightIgnore ignore;
  ignore.add(view.head, false);
  const bool clear = index_->line_clear(view.eye, point, ignore);
  asked.push_back(PlaceSeen{point, clear});
  return clear;
}

bool SightWorld::looks_same(const WorldState& other) const {
  const WorldState& mine = *world_;
  if (other.agents.size() != mine.agents.size() || other.objects.size() != mine.objects.size() ||
      other.doors_closed != mine.doors_closed) {
    return false;
  }
  // Agents first: where worlds differ, it is most often in where somebody is believed to be.
  for (std::size_t a = 0; a < mine.agents.size(); ++a) {
    const AgentState& left = mine.agents[a];
    const AgentState& right = other.agents[a];
    if (left.present != right.present) return false;
    if (left.present &&
        (!same_bits(left.base, right.base) || !same_bits(left.joints, right.joints))) {
      return false;
    }
  }
  // With every base the same, a human tracking a present agent looks the same way in both
  // (gaze_yaw() computes it from the bases alone); any other looks where its state records.
  for (int a = 0; a < int(mine.agents.size()); ++a) {
    if (!mine.agents[a].present || scene_->agents[a].kind != AgentModel::Kind::kHuman) continue;
    if (tracks_by_bases(*scene_, mine, a)) continue;
    if (!same_bits(&mine.agents[a].gaze_yaw, &other.agents[a].gaze_yaw, 1)) return false;
  }
  for (std::size_t o = 0; o < mine.objects.size(); ++o) {
    const ObjectState& left = mine.objects[o];
    const ObjectState& right = other.objects[o];
    if (left.present != right.present) return false;
    if (left.present && !same_bits(left.pose, right.pose)) return false;
  }
  return true;
}

SightScratch& thread_scratch() {
  thread_local SightScratch scratch;
  return scratch;
}

namespace {

// Worlds spent by this thread's last pools, kept for their storage (their vectors keep their
// capacity): a frame's worlds then allocate little. Never read for an answer: reset first.
constexpr std::size_t kSpareWorlds = 64;
std::vector<std::unique_ptr<SightWorld>>& spare_worlds() {
  thread_local std::vector<std::unique_ptr<SightWorld>> spare;
  return spare;
}

}  // namespace

SightWorlds::SightWorlds(const SceneModel& scene, Sharing sharing)
    : scene_(scene), sharing_(sharing), bodies_(sharing == Sharing::kShared) {}

SightWorlds::~SightWorlds() {
  // Last first, so that the next pool's first world gets this one's first: worlds prepared in
  // the same order on the next frame then find the most shapes the same (SightIndex::kept).
  std::vector<std::unique_ptr<SightWorld>>& spare = spare_worlds();
  for (auto world = worlds_.rbegin(); world != worlds_.rend(); ++world) {
    if (spare.size() >= kSpareWorlds) break;
    spare.push_back(std::move(*world));
  }
}

SightWorld& SightWorlds::prepare(const WorldState& world, SightWorld* likely,
                                 const SightIndex* index) {
  if (sharing_ == Sharing::kShared) {
    if (likely != nullptr && likely->looks_same(world)) return *likely;
    for (const std::unique_ptr<SightWorld>& prepared : worlds_) {
      if (prepared.get() != likely && prepared->looks_same(world)) return *prepared;
    }
  }
  std::vector<std::unique_ptr<SightWorld>>& spare = spare_worlds();
  if (spare.empty()) {
    Kinematics kinematics;
    kinematics.agents.resize(world.agents.size());
    for (int agent = 0; agent < int(world.agents.size()); ++agent) {
      if (world.agents[agent].present) {
        kinematics.agents[agent] = bodies_.frames(scene_, world, agent);
      }
    }
    worlds_.push_back(std::make_unique<SightWorld>(scene_, world, std::move(kinematics), index,
                                                   &thread_scratch()));
    if (likely != nullptr && sharing_ == Sharing::kShared) worlds_.back()->compare_with(*likely);
    return *worlds_.back();
  }
  worlds_.push_back(std::move(spare.back()));
  spare.pop_back();
  SightWorld& prepared = *worlds_.back();
  // Every agent's frames written over the spent world's (its storage kept); an absent agent's
  // emptied, as a fresh world has them.
  std::vector<BodyFrames>& frames = prepared.kinematics_.agents;
  frames.resize(world.agents.size());
  for (int agent = 0; agent < int(world.agents.size()); ++agent) {
    if (world.agents[agent].present) {
      frames[agent] = bodies_.frames(scene_, world, agent);
    } else {
      frames[agent].links.clear();
      frames[agent].eye = Pose::Identity();
      frames[agent].gaze_yaw = 0;
      frames[agent].hands.clear();
    }
  }
  prepared.scene_ = &scene_;
  prepared.reset(world, index, &thread_scratch(), sharing_ == Sharing::kShared);
  if (likely != nullptr && sharing_ == Sharing::kShared) prepared.compare_with(*likely);
  return prepared;
}

int SightWorlds::sightings_computed() const {
  int count = 0;
  for (const std::unique_ptr<SightWorld>& world : worlds_) count += world->sightings_computed();
  return count;
}

}  // namespace selfsim
