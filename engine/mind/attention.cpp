// Theory of mind for the attention rule: a mind expects the people it models to turn their eyes
// to whoever it sees moving an object in their room, as the observer mode's people do
// (docs/events.md, "Where people look"; docs/minds.md, "Expected attention").
#include <cmath>

#include "engine/mind/mind.hpp"
#include "engine/mind/update.hpp"
#include "engine/model/geometry.hpp"
#include "engine/model/regions.hpp"

namespace selfsim {
namespace {

constexpr char kActive = 1;   // perceived walking, turning or holding something this frame
constexpr char kWalked = 2;   // perceived at another place than on the frame before
constexpr int kWalking = -2;  // drawn_by_: last seen walking

double heading_between(const AgentState& from, const AgentState& to) {
  const double dx = to.base.x - from.base.x;
  const double dy = to.base.y - from.base.y;
  return dx * dx + dy * dy > 1e-24 ? std::atan2(dy, dx) : from.gaze_yaw;
}

// The size of the angle between two headings, in [0, pi].
double angle_between(double a, double b) { return std::abs(wrap_angle(a - b)); }

bool holds_something(const AgentState& agent) {
  for (const int object : agent.held) {
    if (object >= 0) return true;
  }
  return false;
}

}  // namespace

void Mind::expect_attention_rule(bool on) {
  expects_attention_ = on;
  for (Mind& model : models_) model.expect_attention_rule(on);
}

void Mind::expect_attention(Update& update) {
  // Runs after the percepts are learnt. A mover is someone this mind perceives (sees, or is)
  // with an object believed in its hands. People it models, believed to stand in a room that
  // holds the mover and not seen now, are expected to look at the nearest such mover; what the
  // expected eyes then see is for perception to decide (walls, closed doors, range). Seen, a
  // person's gaze is as seen, and one seen looking away from a mover is not turned back to it
  // until that mover's hands are empty. One last seen watching someone who walked, turned or
  // moved something is expected, once this mind perceives that one still, to look back at the
  // middle of its room, where people rest their eyes (not in a region nothing encloses, where
  // nobody walked to: there its rest is unknown, and the gaze last seen is kept).
  const SceneModel& scene = update.scene;
  const int agents = static_cast<int>(believed_.agents.size());
  if (static_cast<int>(not_watching_.size()) != agents) {
    not_watching_.assign(agents, -1);
    drawn_by_.assign(agents, -1);
    stances_.assign(agents, Stance{});
    active_.assign(agents, 0);
  }
  const auto perceived = [this](int agent) {
    return agent == owner_ ? percepts_.self.embodied : percepts_.sees_agent(agent);
  };
  bool any_mover = false;
  for (int a = 0; a < agents; ++a) {
    const AgentState& agent = believed_.agents[a];
    const int ignored = not_watching_[a];
    if (ignored >= 0 && !holds_something(believed_.agents[ignored])) not_watching_[a] = -1;
    Stance& stance = stances_[a];
    const bool now = agent.present && perceived(a);
    const bool walked = stance.known && (std::abs(stance.x - agent.base.x) > 1e-9 ||
                                         std::abs(stance.y - agent.base.y) > 1e-9);
    const bool moved = !stance.known || walked || std::abs(stance.gaze - agent.gaze_yaw) > 1e-9;
    const bool holds = now && holds_something(agent);
    active_[a] =
        static_cast<char>((now && (moved || holds) ? kActive : 0) | (now && walked ? kWalked : 0));
    any_mover = any_mover || holds;
    stance = now ? Stance{agent.base.x, agent.base.y, agent.gaze_yaw, true} : Stance{};
  }
  for (int b = 0; b < agents; ++b) {
    const AgentModel& model = scene.agents[b];
    AgentState& person = believed_.agents[b];
    if (b == owner_ || !person.present || model.kind != AgentModel::Kind::kHuman ||
        model.gaze.mode == Gaze::Mode::kTrack)
      continue;
    const bool seen = percepts_.sees_agent(b);
    if (!any_mover && !seen && drawn_by_[b] < 0) continue;
    const int room = floor_region(scene, person.base.x, person.base.y);
    if (room < 0) continue;
    int watched = -1;
    double nearest = 0;
    for (int m = 0; any_mover && m < agents; ++m) {
      const AgentState& mover = believed_.agents[m];
      if (m == b || !mover.present || !holds_something(mover) || !perceived(m)) continue;
      if (!seen && m == not_watching_[b]) continue;
      if (!region_within(scene, floor_region(scene, mover.base.x, mover.base.y), room)) continue;
      const double distance =
          std::hypot(mover.base.x - person.base.x, mover.base.y - person.base.y);
      if (watched < 0 || distance < nearest) {
        watched = m;
        nearest = distance;
      }
    }
    if (seen) {
      // Seen walking, its eyes are on its way (and where it stood is soon stale): no mover
      // draws its eyes until it is seen standing.
      drawn_by_[b] = (active_[b] & kWalked) ? kWalking : -1;
      for (int x = 0; x < agents && drawn_by_[b] != kWalking; ++x) {
        const AgentState& other = believed_.agents[x];
        if (x == b || !other.present || !active_[x]) continue;
        if (angle_between(person.gaze_yaw, heading_between(person, other)) < 0.01) drawn_by_[b] = x;
      }
      if (watched < 0) continue;
      // Seen doing otherwise: the mover is outside the person's view as seen.
      const double half_view = model.fov_horizontal_deg * M_PI / 360;
      const double toward = heading_between(person, believed_.agents[watched]);
      if (angle_between(person.gaze_yaw, toward) > half_view) {
        not_watching_[b] = watched;
      } else if (not_watching_[b] == watched) {
        not_watching_[b] = -1;  // seen watching it again
      }
      continue;
    }
    if (drawn_by_[b] == kWalking) continue;
    if (watched >= 0) {
      person.gaze_yaw = heading_between(person, believed_.agents[watched]);
      agent_meta_[b].how = Knowledge::kExpected;
      drawn_by_[b] = watched;
      continue;
    }
    const int drawn = drawn_by_[b];
    if (drawn < 0 || !perceived(drawn) || active_[drawn]) continue;
    drawn_by_[b] = -1;
    if (scene.regions[room].parent < 0) continue;
    const Vec3 middle = scene.regions[room].pose.translation();
    AgentState rest;
    rest.base = Pose2{middle.x(), middle.y(), 0};
    person.gaze_yaw = heading_between(person, rest);
    agent_meta_[b].how = Knowledge::kExpected;
  }
}

}  // namespace selfsim
