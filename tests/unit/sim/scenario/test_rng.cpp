// xoshiro256** / splitmix64 against values from an independent Python
// implementation (tests/unit/sim/scenario/README.md has the script).

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/rng.hpp"

namespace syncarm::sim {
namespace {

TEST(Rng, MatchesTheIndependentReferenceImplementation) {
  Xoshiro256 r(42);
  EXPECT_EQ(r.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(r.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(r.next(), 0xae17533239e499a1ULL);
  EXPECT_EQ(episodeSeed(1, 0), 0xbeeb8da1658eec67ULL);
  EXPECT_EQ(episodeSeed(1, 7), 0xec0634b9e4112a4cULL);
}

TEST(Rng, UniformMapsTo53BitGridInTheHalfOpenInterval) {
  Xoshiro256 r(7);
  double sum = 0.0;
  constexpr int kN = 200000;
  for (int i = 0; i < kN; ++i) {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_EQ(u * 0x1.0p53, std::floor(u * 0x1.0p53));
    sum += u;
  }
  EXPECT_NEAR(sum / kN, 0.5, 0.005);                      // 7 sigma of the mean's 1/sqrt(12 N)
  EXPECT_EQ(Xoshiro256(0).next(), Xoshiro256(0).next());  // seed 0 is valid and deterministic
}

}  // namespace
}  // namespace syncarm::sim
