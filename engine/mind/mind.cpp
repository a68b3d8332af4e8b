// Self as simulator: a mind and its models, every level updated by the same code from re-imagined
// percepts (belief maintenance itself is in maintenance.cpp).
#include "engine/mind/mind.hpp"

#include <algorithm>

#include "engine/mind/update.hpp"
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

void Mind::stop_perceiving() {
  percepts_ = Percepts{};
  percepts_.observer = owner_;
  percepts_.frame = believed_.frame;
  for (std::vector<BeliefMeta>* metas : {&object_meta_, &agent_meta_}) {
    for (BeliefMeta& meta : *metas) {
      if (meta.how == Knowledge::kSeen) meta.how = Knowledge::kMaintained;
    }
  }
}

void Mind::update(const SceneModel& scene, const WorldState& source, const SightIndex& source_index,
                  Sharing sharing) {
  Update update(scene, sharing);
  SightWorld& seen = update.worlds.prepare(source, nullptr, &source_index);
  update_from(update, source, seen);
}

void Mind::update_models(const SceneModel& scene, Sharing sharing) {
  const bool own_sight = imagines_own_sight_ && owner_ != kAllSeeing;
  if (models_.empty() && !own_sight) return;
  Update update(scene, sharing);
  if (own_sight) {
    // What its eyes will see of the world it imagines: percepts only, nothing learnt.
    believed_held(update.held);
    SightWorld& mine = update.worlds.prepare(believed_, nullptr);
    perceive(mine, believed_, owner_, update.held, percepts_);
    update_models_from(update, &mine);
    return;
  }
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
    for (const Mind& model : models_) seen.will_be_asked(model.owner());
    for (Mind& model : models_) model.update_from(update, believed_, seen);
    return;
  }
  // Doors are part of the building, as walls are: every mind has them as the world has them.
  believed_.doors_closed = source.doors_closed;
  // Its own hands are felt: of what it believes it holds, it learns where what it let go of lies.
  believed_held(update.held);
  perceive(seen, source, owner_, update.held, percepts_);
  learn(update, Eyes(seen, owner_));
  update_models_from(update, &seen);
}

void Mind::believed_held(std::vector<int>& out) const {
  out.clear();
  for (int object = 0; object < static_cast<int>(believed_.objects.size()); ++object) {
    const ObjectState& belief = believed_.objects[object];
    if (belief.present && belief.holder == owner_) out.push_back(object);
  }
}

void Mind::update_models_from(Update& update, SightWorld* source_seen) {
  if (models_.empty()) return;
  // Most often this mind believes a world that looks just like its source: then that one's
  // sight index and sightings serve its models too.
  SightWorld& mine = update.worlds.prepare(believed_, source_seen);
  // Every model perceives it: a world prepared beside it may take from their sightings early.
  for (const Mind& model : models_) mine.will_be_asked(model.owner());
  for (Mind& model : models_) model.update_from(update, believed_, mine);
}

}  // namespace selfsim
