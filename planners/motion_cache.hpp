// The motion cache: solved paths keyed by the quantised start and goal and the exact context.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace selfsim {

/// A cache key: a sequence of integers (kind, agent, hand, grid cells, bit patterns of doubles).
class MotionKey {
 public:
  void add(std::int64_t value) { values_.push_back(value); }
  /// Appends the exact bit pattern of a double (the context must match exactly).
  void add_exact(double value);
  /// Appends the grid cell of a value on a grid of step `quantum`.
  void add_cell(double value, double quantum);
  /// A 64-bit mix of the key and `seed` (splitmix64), for per-query seeds.
  std::uint64_t mix(std::uint64_t seed) const;
  const std::vector<std::int64_t>& values() const { return values_; }
  bool operator<(const MotionKey& other) const { return values_ < other.values_; }

 private:
  std::vector<std::int64_t> values_;
};

/// Snaps a value onto the grid of step `quantum` (the centre used for planning).
double snap(double value, double quantum);

/// A solved path (each waypoint a flat vector of planned coordinates) and the smallest budget of
/// validity checks with which the search finds it, so that a smaller budget is not served it.
struct CachedMotion {
  std::vector<std::vector<double>> path;
  long long budget_needed = 0;
};

/// Solved paths by key, with hit counters.
class MotionCache {
 public:
  explicit MotionCache(std::size_t capacity) : capacity_(capacity) {}
  /// The stored motion for `key` if its search fits within `budget` checks, counting a hit or a
  /// miss.
  std::optional<CachedMotion> find(const MotionKey& key, long long budget);
  void store(const MotionKey& key, CachedMotion motion);
  void clear() { entries_.clear(); }
  long long hits() const { return hits_; }
  long long misses() const { return misses_; }
  std::size_t size() const { return entries_.size(); }

 private:
  std::size_t capacity_;
  std::map<MotionKey, CachedMotion> entries_;
  long long hits_ = 0;
  long long misses_ = 0;
};

}  // namespace selfsim
