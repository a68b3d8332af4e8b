// The motion cache and its keys.
#include "planners/motion_cache.hpp"

#include <cmath>
#include <cstring>

#include "engine/model/seeds.hpp"

namespace selfsim {

void MotionKey::add_exact(double value) {
  std::int64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  values_.push_back(bits);
}

void MotionKey::add_cell(double value, double quantum) {
  values_.push_back(static_cast<std::int64_t>(std::llround(value / quantum)));
}

std::uint64_t MotionKey::mix(std::uint64_t seed) const {
  std::uint64_t h = seed;
  auto step = [&h](std::uint64_t v) { h = splitmix64(h + v); };
  for (std::int64_t v : values_) step(static_cast<std::uint64_t>(v));
  step(values_.size());
  return h;
}

double snap(double value, double quantum) { return std::llround(value / quantum) * quantum; }

std::optional<CachedMotion> MotionCache::find(const MotionKey& key, long long budget) {
  const auto it = entries_.find(key);
  if (it == entries_.end() || it->second.budget_needed > budget) {
    ++misses_;
    return std::nullopt;
  }
  ++hits_;
  return it->second;
}

void MotionCache::store(const MotionKey& key, CachedMotion motion) {
  // Results never depend on what the cache holds, so emptying it whole is harmless.
  if (entries_.size() >= capacity_) entries_.clear();
  entries_[key] = std::move(motion);
}

}  // namespace selfsim
