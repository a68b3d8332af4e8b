// What a world prepared beside another (a model's belief beside its parent's) takes of the
// other's sightings: the answer for a target that nothing differing between the two may block.
#include <algorithm>

#include "engine/sight/sight_world.hpp"

namespace selfsim {

void SightWorld::compare_with(SightWorld& reference) {
  reference_ = nullptr;
  const WorldState& here = *world_;
  const WorldState& there = *reference.world_;
  // Static bodies are the scene's; only doors take some away: with the same doors, every
  // static shape is the same in both.
  if (reference.scene_ != scene_ || here.agents.size() != there.agents.size() ||
      here.objects.size() != there.objects.size() || here.doors_closed != there.doors_closed) {
    return;
  }
  const std::vector<PlacedShape>& mine = index_->shapes();
  const std::vector<PlacedShape>& theirs = reference.index_->shapes();
  const int owners = int(owner_first_.size()) - 1;
  owner_changed_.assign(owners, 0);
  changed_here_.clear();
  changed_there_.clear();
  for (int slot = 0; slot < owners; ++slot) {
    const int first = owner_first_[slot], count = owner_first_[slot + 1] - first;
    const int other = reference.owner_first_[slot];
    // An owner's shapes come from the scene in a fixed order (its links, its body parts).
    bool same = count == reference.owner_first_[slot + 1] - other;
    for (int k = 0; same && k < count; ++k) {
      same = same_bits(mine[by_owner_[first + k]], theirs[reference.by_owner_[other + k]]);
    }
    if (same) continue;
    owner_changed_[slot] = 1;
    for (int k = first; k < owner_first_[slot + 1]; ++k) changed_here_.push_back(by_owner_[k]);
    for (int k = other; k < reference.owner_first_[slot + 1]; ++k) {
      changed_there_.push_back(reference.by_owner_[k]);
    }
  }
  reference_ = &reference;
}

void SightWorld::will_be_asked(int observer) {
  if (observer >= 0 && observer < int(will_be_asked_.size())) will_be_asked_[observer] = 1;
}

const Sighting* SightWorld::reference_sighting(int observer) {
  if (reference_ == nullptr || !reference_->places(observer)) return nullptr;
  // Never computed only for this: a sighting the reference would not be asked for costs more
  // than what it could save here.
  if (!reference_->sighting_ready_[observer] && !reference_->will_be_asked_[observer]) {
    return nullptr;
  }
  // The whole eye frame: the field of view turns with it, not only the lines' origin.
  if (!same_bits(kinematics_.agents[observer].eye, reference_->kinematics_.agents[observer].eye)) {
    return nullptr;
  }
  return &reference_->sighting(observer);
}

bool SightWorld::reuses_target(const Vec3& eye, int slot) const {
  if (owner_changed_[slot]) return false;
  const int first = owner_first_[slot], last = owner_first_[slot + 1];
  if (first == last) return true;
  // A ball holding every shape of the target (so every sample point of it), and any line from
  // the eye to a point in it: a differing shape that may block none of those lines, in either
  // world, leaves every line to the target as it is in the other.
  const std::vector<PlacedShape>& shapes = index_->shapes();
  Vec3 low = Vec3::Constant(1e300), high = Vec3::Constant(-1e300);
  for (int k = first; k < last; ++k) {
    low = low.cwiseMin(shapes[by_owner_[k]].pose.translation());
    high = high.cwiseMax(shapes[by_owner_[k]].pose.translation());
  }
  const Vec3 centre = (low + high) / 2;
  double radius = 0;
  for (int k = first; k < last; ++k) {
    const int shape = by_owner_[k];
    radius = std::max(radius, (shapes[shape].pose.translation() - centre).norm() + radii_[shape]);
  }
  // Wider by far more than rounding, as the gathers' outer balls are.
  radius = radius * (1 + 1e-9) + 1e-6;
  for (const int shape : changed_here_) {
    if (index_->shape_may_block(shape, eye, centre, radius)) return false;
  }
  for (const int shape : changed_there_) {
    if (reference_->index_->shape_may_block(shape, eye, centre, radius)) return false;
  }
  return true;
}

}  // namespace selfsim
