// det_math's special values against C99 Annex F (F.9.1.4 atan2, F.9.1.3
// atan, F.9.1.6/7 cos/sin, F.9.3.7 log): exact results and signs of zero,
// checked on the bits. Part of the cheap binary the lead runs under qemu.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "fsw/core/det_math.hpp"

namespace syncarm::det {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The doubles nearest pi, pi/2, pi/4, 3pi/4 (round to nearest of the
// exact values; Annex F asks for these, correctly rounded).
constexpr double kPi = 0x1.921fb54442d18p+1;
constexpr double kPio2 = 0x1.921fb54442d18p+0;
constexpr double kPio4 = 0x1.921fb54442d18p-1;
constexpr double k3Pio4 = 0x1.2d97c7f3321d2p+1;

::testing::AssertionResult sameBits(double got, double want) {
  if (std::isnan(want) && std::isnan(got)) return ::testing::AssertionSuccess();
  if (std::bit_cast<std::uint64_t>(got) == std::bit_cast<std::uint64_t>(want)) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "got " << std::hexfloat << got << ", want " << want;
}

TEST(DetMathSpecial, SinCos) {
  for (double x : {kNaN, kInf, -kInf}) {
    EXPECT_TRUE(sameBits(det::sin(x), kNaN));
    EXPECT_TRUE(sameBits(det::cos(x), kNaN));
    double s = 0.0;
    double c = 0.0;
    det::sincos(x, s, c);
    EXPECT_TRUE(sameBits(s, kNaN));
    EXPECT_TRUE(sameBits(c, kNaN));
  }
  EXPECT_TRUE(sameBits(det::sin(0.0), 0.0));
  EXPECT_TRUE(sameBits(det::sin(-0.0), -0.0));
  EXPECT_TRUE(sameBits(det::cos(0.0), 1.0));
  EXPECT_TRUE(sameBits(det::cos(-0.0), 1.0));
  // Tiny and subnormal: sin x rounds to x below 2^-26, cos x to 1 below
  // 2^-27 (just below 2^-26 it is 1 - 2^-53, the double under 1).
  for (double x : {0x1p-1074, -0x1p-1074, 0x1p-1022, 0x1.fffffffffffffp-28}) {
    EXPECT_TRUE(sameBits(det::sin(x), x));
    EXPECT_TRUE(sameBits(det::cos(x), 1.0));
  }
  EXPECT_TRUE(sameBits(det::sin(0x1.fffffffffffffp-27), 0x1.fffffffffffffp-27));
  EXPECT_TRUE(sameBits(det::cos(0x1.fffffffffffffp-27), 0x1.fffffffffffffp-1));
  // Odd and even.
  for (double x : {0.5, 1.0, 3.0, 100.0, 1e6, 1e7, 1e300}) {
    EXPECT_TRUE(sameBits(det::sin(-x), -det::sin(x))) << x;
    EXPECT_TRUE(sameBits(det::cos(-x), det::cos(x))) << x;
  }
}

TEST(DetMathSpecial, Atan) {
  EXPECT_TRUE(sameBits(det::atan(kNaN), kNaN));
  EXPECT_TRUE(sameBits(det::atan(0.0), 0.0));
  EXPECT_TRUE(sameBits(det::atan(-0.0), -0.0));
  EXPECT_TRUE(sameBits(det::atan(kInf), kPio2));
  EXPECT_TRUE(sameBits(det::atan(-kInf), -kPio2));
  EXPECT_TRUE(sameBits(det::atan(1.0), kPio4));
  EXPECT_TRUE(sameBits(det::atan(0x1p-1074), 0x1p-1074));
  EXPECT_TRUE(sameBits(det::atan(0x1p1023), kPio2));
}

TEST(DetMathSpecial, Atan2AnnexF) {
  const double y = 1.5;
  const double x = 2.5;
  EXPECT_TRUE(sameBits(det::atan2(kNaN, x), kNaN));
  EXPECT_TRUE(sameBits(det::atan2(y, kNaN), kNaN));
  EXPECT_TRUE(sameBits(det::atan2(0.0, -0.0), kPi));
  EXPECT_TRUE(sameBits(det::atan2(-0.0, -0.0), -kPi));
  EXPECT_TRUE(sameBits(det::atan2(0.0, 0.0), 0.0));
  EXPECT_TRUE(sameBits(det::atan2(-0.0, 0.0), -0.0));
  EXPECT_TRUE(sameBits(det::atan2(0.0, -x), kPi));
  EXPECT_TRUE(sameBits(det::atan2(-0.0, -x), -kPi));
  EXPECT_TRUE(sameBits(det::atan2(0.0, x), 0.0));
  EXPECT_TRUE(sameBits(det::atan2(-0.0, x), -0.0));
  EXPECT_TRUE(sameBits(det::atan2(-y, 0.0), -kPio2));
  EXPECT_TRUE(sameBits(det::atan2(-y, -0.0), -kPio2));
  EXPECT_TRUE(sameBits(det::atan2(y, 0.0), kPio2));
  EXPECT_TRUE(sameBits(det::atan2(y, -0.0), kPio2));
  EXPECT_TRUE(sameBits(det::atan2(y, -kInf), kPi));
  EXPECT_TRUE(sameBits(det::atan2(-y, -kInf), -kPi));
  EXPECT_TRUE(sameBits(det::atan2(y, kInf), 0.0));
  EXPECT_TRUE(sameBits(det::atan2(-y, kInf), -0.0));
  EXPECT_TRUE(sameBits(det::atan2(kInf, x), kPio2));
  EXPECT_TRUE(sameBits(det::atan2(-kInf, -x), -kPio2));
  EXPECT_TRUE(sameBits(det::atan2(kInf, -kInf), k3Pio4));
  EXPECT_TRUE(sameBits(det::atan2(-kInf, -kInf), -k3Pio4));
  EXPECT_TRUE(sameBits(det::atan2(kInf, kInf), kPio4));
  EXPECT_TRUE(sameBits(det::atan2(-kInf, kInf), -kPio4));
  // Exact diagonals and axes.
  EXPECT_TRUE(sameBits(det::atan2(1.0, 1.0), kPio4));
  EXPECT_TRUE(sameBits(det::atan2(-1.0, -1.0), -k3Pio4));
  EXPECT_TRUE(sameBits(det::atan2(1e300, 1e-300), kPio2));
  EXPECT_TRUE(sameBits(det::atan2(1e-300, -1e300), kPi));
  EXPECT_TRUE(sameBits(det::atan2(0x1p-1074, 0x1p1023), 0.0));  // underflows
}

TEST(DetMathSpecial, Log) {
  EXPECT_TRUE(sameBits(det::log(kNaN), kNaN));
  EXPECT_TRUE(sameBits(det::log(-1.0), kNaN));
  EXPECT_TRUE(sameBits(det::log(-kInf), kNaN));
  EXPECT_TRUE(sameBits(det::log(-0x1p-1074), kNaN));
  EXPECT_TRUE(sameBits(det::log(0.0), -kInf));
  EXPECT_TRUE(sameBits(det::log(-0.0), -kInf));
  EXPECT_TRUE(sameBits(det::log(kInf), kInf));
  EXPECT_TRUE(sameBits(det::log(1.0), 0.0));
  // ln 2^k = k ln 2, k ln 2 correctly rounded for these k (mpmath).
  EXPECT_TRUE(sameBits(det::log(2.0), 0x1.62e42fefa39efp-1));
  EXPECT_TRUE(sameBits(det::log(0.5), -0x1.62e42fefa39efp-1));
  EXPECT_TRUE(sameBits(det::log(0x1p-1074), -0x1.74385446d71c3p+9));
  EXPECT_TRUE(sameBits(det::log(0x1p1023), 0x1.628b76e3a7b61p+9));
}

}  // namespace
}  // namespace syncarm::det
