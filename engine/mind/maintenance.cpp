// Belief maintenance: what a mind learns from one frame's percepts, what it keeps as last seen,
// what seen evidence contradicts, and believed held objects following their holders' hands.
#include <algorithm>

#include "engine/mind/mind.hpp"
#include "engine/mind/update.hpp"
#include "engine/model/bodies.hpp"

namespace selfsim {

void Mind::learn(Update& update, const Eyes& eyes) {
  // What it learns comes from its percepts alone (eyes and body); `eyes` only answers whether
  // a place it believes something at is in view.
  believed_.frame = percepts_.frame;
  if (percepts_.self.embodied) {
    // Proprioception: an agent knows where its body is and what its hands hold.
    believed_.agents[owner_] = percepts_.self.body;
    agent_meta_[owner_] = {Knowledge::kSeen, percepts_.frame};
  }
  learn_agents(update, eyes);
  learn_objects(update, eyes);
  sync_held_lists();
  if (expects_attention_) expect_attention(update);
}

void Mind::learn_agents(Update& update, const Eyes& eyes) {
  const bool embodied = percepts_.self.embodied;
  for (int agent = 0; agent < static_cast<int>(believed_.agents.size()); ++agent) {
    if (agent == owner_) continue;
    AgentState& belief = believed_.agents[agent];
    BeliefMeta& meta = agent_meta_[agent];
    if (const SeenAgent* seen = percepts_.agent(agent)) {
      belief.base = seen->state.base;
      belief.joints = seen->state.joints;
      belief.gaze_yaw = seen->recorded_gaze_yaw;
      belief.present = true;
      meta = {Knowledge::kSeen, percepts_.frame};
      continue;  // what its hands hold follows from the objects seen (sync_held_lists)
    }
    if (!belief.present) continue;
    if (embodied && eyes.see_place(update.eye(believed_, agent))) {
      belief.present = false;  // where it was believed to stand is in view, and it is not there
      meta.how = Knowledge::kUnknown;
    } else {
      meta.how = Knowledge::kMaintained;
    }
  }
}

void Mind::learn_objects(Update& update, const Eyes& eyes) {
  const bool embodied = percepts_.self.embodied;
  for (int object = 0; object < static_cast<int>(believed_.objects.size()); ++object) {
    ObjectState& belief = believed_.objects[object];
    BeliefMeta& meta = object_meta_[object];
    if (const SeenObject* seen = percepts_.object(object)) {
      belief.pose = seen->pose;
      belief.present = true;
      const SeenHolding* holding = percepts_.holding_of(object);
      const bool holding_seen = holding != nullptr && believed_.agents[holding->agent].present;
      belief.holder = holding_seen ? holding->agent : -1;
      belief.hand = holding_seen ? holding->hand : -1;
      meta = {Knowledge::kSeen, percepts_.frame};
      continue;
    }
    if (const SeenHolding* own = percepts_.self.holding_of(object)) {
      belief.present = true;  // held in its own hand, seen or not
      belief.holder = owner_;
      belief.hand = own->hand;
      meta.how = Knowledge::kExpected;
      continue;
    }
    if (!belief.present) {
      meta.how = Knowledge::kUnknown;
      continue;
    }
    if (belief.holder == owner_) {
      // Its own hand let go of it: it knows where it put it down, seen or not (the put is its
      // own action), so the belief takes the place its body felt it come to rest.
      belief.holder = -1;
      belief.hand = -1;
      if (const SeenObject* put = percepts_.self.released_at(object)) belief.pose = put->pose;
    }
    meta.how = belief.holder >= 0 ? Knowledge::kExpected : Knowledge::kMaintained;
  }
  follow_hands(update);
  if (!embodied) return;
  // Contradiction by seen evidence: the place an unseen object is believed to be is in view.
  for (int object = 0; object < static_cast<int>(believed_.objects.size()); ++object) {
    ObjectState& belief = believed_.objects[object];
    BeliefMeta& meta = object_meta_[object];
    if (!belief.present || meta.how == Knowledge::kSeen || belief.holder == owner_) continue;
    if (eyes.see_place(belief.pose.translation())) {
      belief.present = false;
      belief.holder = -1;
      belief.hand = -1;
      meta.how = Knowledge::kUnknown;
    }
  }
}

void Mind::follow_hands(Update& update) {
  // Expectation: an object believed held moves with its holder's believed hand.
  for (int object = 0; object < static_cast<int>(believed_.objects.size()); ++object) {
    ObjectState& belief = believed_.objects[object];
    if (!belief.present || belief.holder < 0 || object_meta_[object].how == Knowledge::kSeen) {
      continue;
    }
    if (!believed_.agents[belief.holder].present) continue;
    belief.pose = update.hand(believed_, belief.holder, belief.hand);
  }
}

void Mind::sync_held_lists() {
  for (AgentState& agent : believed_.agents) std::fill(agent.held.begin(), agent.held.end(), -1);
  for (int object = 0; object < static_cast<int>(believed_.objects.size()); ++object) {
    const ObjectState& belief = believed_.objects[object];
    if (!belief.present || belief.holder < 0) continue;
    std::vector<int>& held = believed_.agents[belief.holder].held;
    if (belief.hand >= 0 && belief.hand < static_cast<int>(held.size())) held[belief.hand] = object;
  }
}

}  // namespace selfsim
