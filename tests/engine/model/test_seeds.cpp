// The seed mixer: SplitMix64 as published, so that seeds stay the same across versions.
#include <catch2/catch.hpp>

#include "engine/model/seeds.hpp"

using namespace selfsim;

TEST_CASE("splitmix64 gives the published outputs of a SplitMix64 generator seeded with 0") {
  // A generator seeded 0 outputs splitmix64(0), then splitmix64(increment), and so on.
  CHECK(splitmix64(0) == 0xe220a8397b1dcdafULL);
  CHECK(splitmix64(kSplitMix64Increment) == 0x6e789e6aa1b965f4ULL);
  CHECK(splitmix64(2 * kSplitMix64Increment) == 0x06c45d188009454fULL);
}
