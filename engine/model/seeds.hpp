// The one seed mixer (SplitMix64) from which the simulator and the planners derive their seeds.
#pragma once

#include <cstdint>

namespace selfsim {

/// The SplitMix64 step's increment (the golden ratio as a 64-bit fraction).
inline constexpr std::uint64_t kSplitMix64Increment = 0x9e3779b97f4a7c15ULL;

/// One SplitMix64 output for `state`: well spread even for neighbouring states, so that seeds
/// derived from a seed and a counter are independent.
inline std::uint64_t splitmix64(std::uint64_t state) {
  std::uint64_t z = state + kSplitMix64Increment;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace selfsim
