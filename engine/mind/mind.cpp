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

void Mind::update(const SceneModel& scene, const WorldState& source,
                  const SightIndex& source_index) {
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
    // The truth's own shapes are already indexed: the models imagine it as it is.
    update_models_from(scene, source_index);
    return;
  }
  believe_from(scene, source, source_index);
  update_models(scene);
}

void Mind::update_models(const SceneModel& scene) {
  if (models_.empty()) return;
  scratch_.imagined_index = SightIndex(world_shapes(scene, believed_));
  update_models_from(scene, scratch_.imagined_index);
}

void Mind::update_models_from(const SceneModel& scene, const SightIndex& index) {
  for (Mind& model : models_) model.update(scene, believed_, index);
}

void Mind::believe_from(const SceneModel& scene, const WorldState& source,
                        const SightIndex& source_index) {
  believed_.frame = source.frame;
  const AgentState& self = source.agents[owner_];
  if (self.present) {
    // Proprioception: an agent knows where its body is and what its hands hold.
    believed_.agents[owner_] = self;
    agent_meta_[owner_] = {Knowledge::kSeen, source.frame};
    percepts_ = perceive(scene, source, source_index, owner_);
  } else {
    percepts_.objects.clear();
    percepts_.agents.clear();
    percepts_.holdings.clear();
  }
  percepts_.observer = owner_;
  update_agents(scene, source, source_index);
  update_objects(scene, source, source_index);
  sync_held_lists();
}

void Mind::update_agents(const SceneModel& scene, const WorldState& source,
                         const SightIndex& source_index) {
  const bool embodied = source.agents[owner_].present;
  for (int agent = 0; agent < static_cast<int>(believed_.agents.size()); ++agent) {
    if (agent == owner_) continue;
    AgentState& belief = believed_.agents[agent];
    BeliefMeta& meta = agent_meta_[agent];
    if (percepts_.sees_agent(agent)) {
      const AgentState& seen = source.agents[agent];
      belief.base = seen.base;
      belief.joints = seen.joints;
      belief.gaze_yaw = seen.gaze_yaw;
      belief.present = true;
      meta = {Knowledge::kSeen, source.frame};
      continue;  // what its hands hold follows from the objects seen (sync_held_lists)
    }
    if (!belief.present) continue;
    const Vec3 believed_eye = eye_pose(scene, believed_, agent).translation();
    if (embodied && point_in_view(scene, source, source_index, owner_, believed_eye)) {
      belief.present = false;  // where it was believed to stand is in view, and it is not there
      meta.how = Knowledge::kUnknown;
    } else {
      meta.how = Knowledge::kMaintained;
    }
  }
}

void Mind::update_objects(const SceneModel& scene, const WorldState& source,
                          const SightIndex& source_index) {
  const bool embodied = source.agents[owner_].present;
  for (int object = 0; object < static_cast<int>(believed_.objects.size()); ++object) {
    ObjectState& belief = believed_.objects[object];
    BeliefMeta& meta = object_meta_[object];
    const ObjectState& truth = source.objects[object];
    const SeenObject* seen = nullptr;
    for (const SeenObject& candidate : percepts_.objects) {
      if (candidate.object == object) seen = &candidate;
    }
    if (seen != nullptr) {
      belief.pose = seen->pose;
      belief.present = true;
      const bool holding_seen = truth.holder >= 0 && percepts_.sees_holding(truth.holder, object) &&
                                believed_.agents[truth.holder].present;
      belief.holder = holding_seen ? truth.holder : -1;
      belief.hand = holding_seen ? truth.hand : -1;
      meta = {Knowledge::kSeen, source.frame};
      continue;
    }
    if (embodied && truth.holder == owner_) {
      belief.present = true;  // held in its own hand, seen or not
      belief.holder = owner_;
      belief.hand = truth.hand;
      meta.how = Knowledge::kExpected;
      continue;
    }
    if (!belief.present) {
      meta.how = Knowledge::kUnknown;
      continue;
    }
    if (belief.holder == owner_) {
      // Its own hand let go of it: it knows where it put it down, seen or not (the put is its
      // own action), so the belief takes the place it was released to.
      belief.holder = -1;
      belief.hand = -1;
      if (embodied && truth.present && truth.holder < 0) belief.pose = truth.pose;
    }
    meta.how = belief.holder >= 0 ? Knowledge::kExpected : Knowledge::kMaintained;
  }
  follow_hands(scene);
  if (!embodied) return;
  // Contradiction by seen evidence: the place an unseen object is believed to be is in view.
  for (int object = 0; object < static_cast<int>(believed_.objects.size()); ++object) {
    ObjectState& belief = believed_.objects[object];
    BeliefMeta& meta = object_meta_[object];
    if (!belief.present || meta.how == Knowledge::kSeen || belief.holder == owner_) continue;
    if (point_in_view(scene, source, source_index, owner_, belief.pose.translation())) {
      belief.present = false;
      belief.holder = -1;
      belief.hand = -1;
      meta.how = Knowledge::kUnknown;
    }
  }
}

void Mind::follow_hands(const SceneModel& scene) {
  // Expectation: an object believed held moves with its holder's believed hand.
  for (int object = 0; object < static_cast<int>(believed_.objects.size()); ++object) {
    ObjectState& belief = believed_.objects[object];
    if (!belief.present || belief.holder < 0 || object_meta_[object].how == Knowledge::kSeen) {
      continue;
    }
    if (!believed_.agents[belief.holder].present) continue;
    belief.pose = hand_pose(scene, believed_, belief.holder, belief.hand);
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
