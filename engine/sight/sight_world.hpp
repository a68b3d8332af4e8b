// One world prepared for perception and shared by all who look at it, and the pool of such
// worlds that one update of a tree of minds perceives.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"
#include "engine/sight/sight.hpp"

namespace selfsim {

/// Whether one update shares perception between the minds it updates (the default) or lets
/// each compute its own. Both give the same answers, bit for bit: tests and a benchmark compare.
enum class Sharing { kShared, kNone };

/// Surface points sampled on each object, and on each shape of an agent's body.
constexpr int kObjectSurfacePoints = 14;
constexpr int kBodySurfacePoints = 6;

/// Sample point `k` of a placed shape, in world coordinates: its centre for k = -1, else the
/// point just inside its surface in direction k from the centre (the six local axes, then the
/// eight diagonals of a cube).
Vec3 sample_point(const PlacedShape& shape, int k);

/// Sample points 0 to kObjectSurfacePoints - 1 of `shape` in its own frame (sample_point is
/// its pose times them, bit for bit), computed once per thread for each distinct shape. Valid
/// until this thread's next call.
const Vec3* local_samples(const Shape& shape);

/// What one observer's eyes tell of one world: the objects and agents it sees (at least the
/// scene's visibility threshold of their sample points in clear sight), and how much of each.
struct Sighting {
  struct Seen {
    int index = -1;  ///< object or agent index
    double visible_fraction = 0;
  };
  std::vector<Seen> objects;  ///< in object order
  std::vector<Seen> agents;   ///< in agent order
};

/// Where an observer looks from and what it can see: its eye, field of view, range, and its
/// own head (which never blocks its view).
struct Viewpoint {
  Vec3 eye = Vec3::Zero();
  Pose eye_from_world = Pose::Identity();
  double half_horizontal = 0;  ///< radians
  double half_vertical = 0;
  double tan_half_horizontal = 0;
  double tan_half_vertical = 0;
  double range = 0;
  double sin_half_horizontal = 0;  ///< of min(half_horizontal, 90 degrees)
  double cos_half_horizontal = 1;
  ShapeOwner head;

  /// Where the ball of `radius` about `centre` lies: wholly outside the horizontal field of
  /// view (in_view holds for none of its points: -1), wholly in view (range and both fields of
  /// view: in_view holds for all of them: 1), or across a border (0). With a slack far above
  /// rounding, so that the answer never differs from asking in_view of each point.
  int ball_in_view(const Vec3& centre, double radius) const {
    if (!(half_horizontal < M_PI / 2)) return 0;
    const Vec3 q = eye_from_world * centre;
    const double scale = std::abs(q.x()) + std::abs(q.y()) + std::abs(q.z()) + radius;
    const double slack = 1e-9 * scale + 1e-12;
    // Signed distances from the two planes through the eye that bound the horizontal view.
    const double left = q.x() * sin_half_horizontal - q.y() * cos_half_horizontal;
    const double right = q.x() * sin_half_horizontal + q.y() * cos_half_horizontal;
    if (left < -radius - slack || right < -radius - slack) return -1;
    if (left < radius + slack || right < radius + slack) return 0;
    if (q.norm() + radius + slack > range) return 0;
    if (half_vertical < M_PI / 2) {
      // Every point has |z| at most |q.z| + radius and a distance from the eye's vertical axis
      // at least that of the centre less radius.
      const double across = std::sqrt(q.x() * q.x() + q.y() * q.y()) - radius;
      if (!(across > 0) ||
          std::abs(q.z()) + radius + slack > tan_half_vertical * across * (1 - 1e-9)) {
        return 0;
      }
    }
    return 1;
  }

  /// Within range and the field of view (not asking whether the line is clear).
  bool in_view(const Vec3& point) const {
    const Vec3 q = eye_from_world * point;
    if (q.squaredNorm() > range * range) return false;
    // The tangent forms avoid atan2 on the common case of half-angles under 90 degrees.
    if (half_horizontal < M_PI / 2) {
      if (!(q.x() > 0 && std::abs(q.y()) <= tan_half_horizontal * q.x())) return false;
    } else if (half_horizontal < M_PI && std::abs(std::atan2(q.y(), q.x())) > half_horizontal) {
      return false;
    }
    if (half_vertical < M_PI / 2) {
      return q.z() * q.z() <=
             tan_half_vertical * tan_half_vertical * (q.x() * q.x() + q.y() * q.y());
    }
    return true;
  }
};

/// The viewpoint of `observer` whose eye frame is `eye`.
Viewpoint make_viewpoint(const SceneModel& scene, int observer, const Pose& eye);

/// Scratch space for computing sightings (one eye's fan, the points in view, the bundles),
/// shared by the worlds of one update, which compute one sighting at a time. Its contents never
/// outlive one sighting, so one per thread serves every update (thread_scratch()).
struct SightScratch {
  struct InView {
    int shape;
    const Vec3* points;     ///< the shape's sample points (SightWorld::sample_points)
    std::uint32_t in_view;  ///< bit p: point p is in view
    int count;              ///< how many are
  };
  SightFan fan;
  std::vector<InView> shapes;
  SightBundle coarse;
  SightBundle bundle;
};

/// This thread's sight scratch: reused by every update on the thread, so that a frame's
/// sightings allocate nothing once the first frames have sized it. Holds no answer.
SightScratch& thread_scratch();

/// One world prepared for perception: its kinematics, shapes and sight index, each target's
/// sample points, and each observer's viewpoint and sighting, each computed once (on first use)
/// and then shared by everyone who looks at this world or at one that looks the same. Not a
/// value: it lives for one update, and refers to the world it was prepared from.
class SightWorld {
 public:
  /// Prepares `world` (which must outlive this) by its `kinematics`; `index`, when given, must
  /// hold world_shapes(scene, world) and outlive this, otherwise the index is built here.
  /// `scratch`, when given, is shared with other worlds (and must outlive this); by default
  /// this thread's (thread_scratch()).
  SightWorld(const SceneModel& scene, const WorldState& world, Kinematics kinematics,
             const SightIndex* index = nullptr, SightScratch* scratch = nullptr);
  SightWorld(const SightWorld&) = delete;
  SightWorld& operator=(const SightWorld&) = delete;

  const SceneModel& scene() const { return *scene_; }
  const Kinematics& kinematics() const { return kinematics_; }
  const SightIndex& index() const { return *index_; }
  /// Whether `observer` is an agent this world places (otherwise it perceives nothing).
  bool places(int observer) const;
  /// The viewpoint of `observer`, which this world must place.
  const Viewpoint& viewpoint(int observer);
  /// What `observer` sees here (empty when this world does not place it).
  const Sighting& sighting(int observer);
  /// The exact fraction of `target`'s sample points that `observer` sees (0 when either is
  /// absent, or the target is the observer).
  double visible_fraction(int observer, const ShapeOwner& target);
  /// Whether `point` is in `observer`'s view with a clear line of sight, only its own head
  /// ignored (false when this world does not place it).
  bool place_in_view(int observer, const Vec3& point);
  /// Whether `other` looks the same to perception as this world: the same present objects at
  /// the same poses, the same present agents with the same bases, joints and gazes (gaze_yaw()),
  /// bit for bit. Every sighting is then the same in both; what percepts read off a world
  /// beyond its look (who holds what, recorded gazes) is read from the world itself.
  bool looks_same(const WorldState& other) const;
  /// Records that `observer`'s sighting here will be asked for in this update (a mind that
  /// perceives this world from that observer's eye is to be updated): a world prepared beside
  /// this one may then have it computed early, to take from it what still holds there.
  void will_be_asked(int observer);
  /// How many sightings were computed here (each observer's at most once).
  int sightings_computed() const { return sightings_computed_; }
  /// Of the targets those sightings asked about, how many took the answer of the world this
  /// one was prepared beside (SightWorlds::prepare's `likely`) instead of casting lines.
  int targets_reused() const { return targets_reused_; }

 private:
  /// The fraction of `target`'s sample points seen by `observer` (whose eye the scratch fan
  /// holds), or -1 once it is sure to be under `threshold` (then the exact value does not matter).
  double target_fraction(int observer, const ShapeOwner& target, int surface_points,
                         double threshold);
  /// The sample points of shape `shape` (an index into index().shapes()), computed once.
  const Vec3* sample_points(int shape, int surface_points);
  /// The shapes of `target`, as a range of `by_owner_`.
  std::pair<int, int> shapes_of(const ShapeOwner& target) const;
  /// Prepares `world` by the kinematics already in kinematics_, forgetting every answer of the
  /// world prepared before (the storage is kept: SightWorlds reuses spent worlds). With
  /// `keep_same`, what was prepared of a shape that is the same, bit for bit, at the same place
  /// in the world before (its index entry, its sample points) is kept instead of made again.
  void reset(const WorldState& world, const SightIndex* index, SightScratch* scratch,
             bool keep_same);
  /// Compares this world, just prepared, with `reference`, prepared before it in the same pool
  /// (which must outlive this): from then on, what `reference` saw of a target from an eye
  /// placed the same in both is this world's answer too, where no shape that differs between
  /// the two may block a line to that target (sight_reuse.cpp).
  void compare_with(SightWorld& reference);
  /// The reference's sighting of `observer` (computed now if it will be asked for there
  /// anyway), when the observer's eye is the same in both worlds; else null.
  const Sighting* reference_sighting(int observer);
  /// Whether the reference's answer for the target in owner slot `slot` seen from `eye` is
  /// this world's too: the target's shapes are the same in both, and no shape of an owner
  /// whose shapes differ (in either world) may block a line from `eye` to them.
  bool reuses_target(const Vec3& eye, int slot) const;
  friend class SightWorlds;

  const SceneModel* scene_;
  const WorldState* world_;
  Kinematics kinematics_;
  std::unique_ptr<SightIndex> own_index_;
  bool own_index_current_ = false;          ///< the last reset built own_index_
  std::vector<PlacedShape> shape_storage_;  ///< the shapes before the last, for their storage
  const SightIndex* index_ = nullptr;
  std::vector<int> by_owner_;     ///< shape indices grouped by owner: objects, then agents
  std::vector<int> owner_first_;  ///< objects, then agents: start of each owner's group; + end
  static constexpr int kPointStride = 1 + kObjectSurfacePoints;
  std::vector<int> point_count_;  ///< per shape: its sample points computed (at shape * stride)
  std::vector<double> radii_;     ///< per shape: its bounding radius
  std::vector<Vec3> points_;
  std::vector<Viewpoint> viewpoints_;
  std::vector<char> viewpoint_ready_;
  std::vector<Sighting> sightings_;
  struct PlaceSeen {
    Vec3 point;
    bool clear;
  };
  std::vector<std::vector<PlaceSeen>> places_seen_;  ///< per observer: the places asked about
  std::vector<char> sighting_ready_;
  int sightings_computed_ = 0;
  int targets_reused_ = 0;
  std::vector<char> will_be_asked_;  ///< per observer: see will_be_asked
  SightWorld* reference_ = nullptr;  ///< see compare_with
  std::vector<char> owner_changed_;  ///< per owner slot: its shapes differ from the reference's
  std::vector<int> changed_here_;    ///< the shapes of changed owners, here
  std::vector<int> changed_there_;   ///< and in the reference
  SightScratch* scratch_ = nullptr;
};

/// The worlds that one update of a tree of minds perceives, each prepared once: a world that
/// looks the same as one already prepared (SightWorld::looks_same, an exact comparison) is
/// given that one, with its kinematics, sight index and every sighting already computed. Robot
/// kinematics are shared by state across worlds too. Lives for one update, outside every value.
class SightWorlds {
 public:
  explicit SightWorlds(const SceneModel& scene, Sharing sharing = Sharing::kShared);
  /// Hands its worlds' storage on to the next pool of this thread (no answer is kept).
  ~SightWorlds();
  SightWorlds(const SightWorlds&) = delete;
  SightWorlds& operator=(const SightWorlds&) = delete;

  /// `world` prepared: `likely` (a world of this pool) when it looks the same, else another
  /// prepared world that does, else a new one (by `index` when given: it must hold
  /// world_shapes(scene, world)), which then takes from `likely`'s sightings what nothing that
  /// differs between the two may change (SightWorld::targets_reused). `world` must stay
  /// unchanged while this pool lives. With Sharing::kNone, always a new one, taking nothing.
  SightWorld& prepare(const WorldState& world, SightWorld* likely = nullptr,
                      const SightIndex* index = nullptr);
  /// Body frames by state, shared by every world of this update.
  BodyFramesCache& body_frames() { return bodies_; }
  const SceneModel& scene() const { return scene_; }
  /// How many distinct worlds were prepared, and how many sightings computed in all.
  int worlds_prepared() const { return static_cast<int>(worlds_.size()); }
  int sightings_computed() const;

 private:
  const SceneModel& scene_;
  Sharing sharing_;
  BodyFramesCache bodies_;
  std::vector<std::unique_ptr<SightWorld>> worlds_;
};

}  // namespace selfsim
