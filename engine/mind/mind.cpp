// The mind's update: perception, belief maintenance, expectations, and the recursion into models.
#include "engine/mind/mind.hpp"

#include <algorithm>

#include "engine/model/bodies.hpp"

namespace selfsim {

const char* knowledge_name(Knowledge knowledge) {
  switch (knowledge) {
    case Knowledge::kUnknown:
      return "unknown";
    case Knowledge::kSeen:
      return "seen";
    case Knowledge::kExpected:
      return "expected";
    case Knowledge::kMaintained:
      return "maintained";
  }
  return "unknown";
}

Mind::Mind(const SceneModel& scene, int owner, const WorldState& world, int levels,
           InitialBeliefs initial)
    : owner_(owner), levels_(std::max(0, levels)), believed_(world) {
  if (initial == InitialBeliefs::kOnlySelf && owner_ != kAllSeeing) {
    for (ObjectState& object : believed_.objects) {
      if (object.holder == owner_) continue;  // it knows what it holds
      object.present = false;
      object.holder = -1;
      object.hand = -1;
    }
    for (std::size_t a = 0; a < believed_.agents.size(); ++a) {
      if (static_cast<int>(a) != owner_) believed_.agents[a].present = false;
    }
    sync_held_lists();
  }
  object_meta_.resize(believed_.objects.size());
  agent_meta_.resize(believed_.agents.size());
  for (std::size_t o = 0; o < believed_.objects.size(); ++o) {
    if (believed_.objects[o].present) object_meta_[o].how = Knowledge::kMaintained;
  }
  for (std::size_t a = 0; a < believed_.agents.size(); ++a) {
    if (believed_.agents[a].present) agent_meta_[a].how = Knowledge::kMaintained;
  }
  percepts_.observer = owner_;
  if (levels_ == 0) return;
  models_.reserve(scene.agents.size());
  for (int agent = 0; agent < static_cast<int>(scene.agents.size()); ++agent) {
    if (agent == owner_) continue;
    models_.emplace_back(scene, agent, believed_, levels_ - 1, initial);
  }
}

const Mind* Mind::model_of(int agent) const {
  if (agent < 0 || agent == owner_ || models_.empty()) return nullptr;
  const int slot = (owner_ != kAllSeeing && agent > owner_) ? agent - 1 : agent;
  if (slot >= static_cast<int>(models_.size())) return nullptr;
  return &models_[slot];
}

Mind* Mind::model_of(int agent) {
  return const_cast<Mind*>(static_cast<const Mind&>(*this).model_of(agent));
}

struct Mind::Update {
  Update(const SceneModel& scene, Sharing sharing) : scene(scene), worlds(scene, sharing) {}
  const SceneModel& scene;
  SightWorlds worlds;     ///< every world perceived in this update, prepared once
  std::vector<int> held;  ///< scratch: the objects a mind believes in its owner's hands

  /// Where `agent`'s eye is in `world` (by the update's shared kinematics).
  Vec3 eye(const WorldState& world, int agent) {
    return worlds.body_frames().frames(scene, world, agent).eye.translation();
  }
  /// Where `agent`'s hand `hand` is in `world`.
  Pose hand(const WorldState& world, int agent, int hand) {
    if (scene.agents[agent].kind == AgentModel::Kind::kRobot) {
      return worlds.body_frames().frames(scene, world, agent).hands[hand];
    }
    return hand_pose(scene, world, agent, hand);  // any hand index, as hand_pose() allows
  }
};

void Mind::update(const SceneModel& scene, const WorldState& source, const SightIndex& source_index,
                  Sharing sharing) {
  Update update(scene, sharing);
  SightWorld& seen = update.worlds.prepare(source, nullptr, &source_index);
  update_from(update, source, seen);
}

void Mind::update_models(const SceneModel& scene, Sharing sharing) {
  if (models_.empty()) return;
  Update update(scene, sharing);
  update_models_from(update, nullptr);
}

void Mind::update_from(Update& update, const WorldState& source, SightWorld& seen) {
  if (owner_ == kAllSeeing) {
    believed_ = source;
    for (std::size_t o = 0; o < believed_.objects.size(); ++o) {
      object_meta_[o] = believed_.objects[o].present
                            ? BeliefMeta{Knowledge::kSeen, source.frame}
                            : BeliefMeta{Knowledge::kUnknown, object_meta_[o].last_seen_frame};
    }
    for (std::size_t a = 0; a < believed_.agents.size(); ++a) {
      agent_meta_[a] = believed_.agents[a].present
                           ? BeliefMeta{Knowledge::kSeen, source.frame}
                           : BeliefMeta{Knowledge::kUnknown, agent_meta_[a].last_seen_frame};
    }
    // It believes the truth as it is: its models imagine the very world already prepared.
    for (Mind& model : models_) model.update_from(update, believed_, seen);
    return;
  }
  // Its own hands are felt: of what it believes it holds, it learns where what it let go of lies.
  update.held.clear();
  for (int object = 0; object < static_cast<int>(believed_.objects.size()); ++object) {
    const ObjectState& belief = believed_.objects[object];
    if (belief.present && belief.holder == owner_) update.held.push_back(object);
  }
  perceive(seen, source, owner_, update.held, percepts_);
  learn(update, Eyes(seen, owner_));
  update_models_from(update, &seen);
}

void Mind::update_models_from(Update& update, SightWorld* source_seen) {
  if (models_.empty()) return;
  // Most often this mind believes a world that looks just like its source: then that one's
  // sight index and sightings serve its models too.
  SightWorld& mine = update.worlds.prepare(believed_, source_seen);
  for (Mind& model : models_) model.update_from(update, believed_, mine);
}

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
