#pragma once
// Arguments for the det_math tests (tests/unit/fsw/core): a seeded
// splitmix64 stream (fsw tests may not include sim/) mapped to the ranges
// that matter for each function, the edge cases, and the error in ulps.

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

namespace syncarm::det::test {

/// pi/2 in x87 long double (64 bits): n kPio2L rounded to double is the
/// double nearest n pi/2 for the n used here.
inline constexpr long double kPio2L = 1.570796326794896619231321691639751442L;

/// splitmix64 (Steele, Lea & Flood 2014): one 64-bit state, full period.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : m_x(seed) {}
  std::uint64_t next() {
    m_x += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = m_x;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1): the top 53 bits times 2^-53.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform01(); }
  /// Uniform integer in [lo, hi].
  int integer(int lo, int hi) {
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  /// A random sign times a random mantissa in [1, 2) times 2^e, e uniform in
  /// [eLo, eHi] (log-uniform magnitudes; eLo < -1022 gives subnormals).
  double logUniform(int eLo, int eHi) {
    const double m = 1.0 + uniform01();
    const double x = std::ldexp(m, integer(eLo, eHi));
    return (next() & 1) ? -x : x;
  }

 private:
  std::uint64_t m_x;
};

/// |got - ref| in ulps of the double nearest ref (ulp = 2^(exponent - 52),
/// at least 2^-1074). NaN where one is NaN and the other not; 0 where both.
inline double ulpError(double got, long double ref) {
  if (std::isnan(got) || std::isnan(ref))
    return std::isnan(got) == std::isnan(ref) ? 0.0 : INFINITY;
  if (std::isinf(ref) || std::isinf(got)) return got == ref ? 0.0 : INFINITY;
  const double r = static_cast<double>(ref);
  int e = 0;
  (void)std::frexp(r == 0.0 ? 0x1p-1074 : r, &e);
  const long double ulp = std::ldexp(1.0L, std::max(e - 53, -1074));
  return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / ulp);
}

/// sin/cos arguments: 35% uniform on [-2pi, 2pi], 15% on [-pi/4, pi/4], 30%
/// log-uniform up to 1.6e6 (the Cody-Waite range), 10% log-uniform beyond
/// (Payne-Hanek, up to the largest double), 10% within 3 ulps of the double
/// nearest a multiple n pi/2, |n| < 10^6. Only exact library calls (ldexp,
/// nextafter, fabs) and IEEE arithmetic: the same stream on every CPU.
inline double trigArgument(SplitMix& g) {
  const double u = g.uniform01();
  constexpr double kPi = std::numbers::pi;
  if (u < 0.35) return g.uniform(-2.0 * kPi, 2.0 * kPi);
  if (u < 0.50) return g.uniform(-kPi / 4, kPi / 4);
  if (u < 0.80) return g.logUniform(-30, 20) * (1.6e6 / 0x1p21);
  if (u < 0.90) return g.logUniform(21, 1023);
  // Plain double arithmetic (n times pi/2 rounded, within 2 ulps of the double
  // nearest n pi/2): the same arguments on every CPU, for the golden hashes too.
  double x = static_cast<double>(g.integer(-1000000, 1000000)) * 0x1.921fb54442d18p0;
  for (int k = g.integer(-3, 3); k != 0; k += (k > 0 ? -1 : 1)) {
    x = std::nextafter(x, k > 0 ? INFINITY : -INFINITY);
  }
  return x;
}

/// atan arguments: 30% uniform on [-1, 1], 55% log-uniform 2^-40..2^70,
/// 10% within 2 ulps of a break point k/16 (k = 3..75), 5% log-uniform tiny/huge.
inline double atanArgument(SplitMix& g) {
  const double u = g.uniform01();
  if (u < 0.30) return g.uniform(-1.0, 1.0);
  if (u < 0.85) return g.logUniform(-40, 70);
  if (u < 0.95) {
    double x = g.integer(3, 75) / 16.0 + g.integer(-2, 2) * 0x1p-52;
    return (g.next() & 1) ? -x : x;
  }
  return g.logUniform(-1074, 1023);
}

/// atan2 points (y, x): 40% uniform in the square [-1, 1]^2 (every
/// quadrant), 35% independent log-uniform magnitudes 2^-60..2^60 (huge and
/// tiny ratios), 15% over all exponents (subnormal to huge), 10% near the
/// axes and the diagonals.
inline void atan2Point(SplitMix& g, double& y, double& x) {
  const double u = g.uniform01();
  if (u < 0.40) {
    y = g.uniform(-1.0, 1.0);
    x = g.uniform(-1.0, 1.0);
  } else if (u < 0.75) {
    y = g.logUniform(-60, 60);
    x = g.logUniform(-60, 60);
  } else if (u < 0.90) {
    y = g.logUniform(-1074, 1023);
    x = g.logUniform(-1074, 1023);
  } else {
    x = g.logUniform(-10, 10);
    const double t = g.logUniform(-60, -1);
    y = (g.next() & 1) ? x * t : x * (1.0 + t);  // near the x axis or a diagonal
    if (g.next() & 1) std::swap(x, y);
  }
}

/// log arguments: 45% log-uniform over every binade incl. subnormals, 25%
/// uniform on [0.5, 2], 20% within 2^-20 of 1, 10% subnormal.
inline double logArgument(SplitMix& g) {
  const double u = g.uniform01();
  if (u < 0.45) return std::fabs(g.logUniform(-1074, 1023));
  if (u < 0.70) return g.uniform(0.5, 2.0);
  if (u < 0.90) return 1.0 + g.uniform(-0x1p-20, 0x1p-20);
  return std::fabs(g.logUniform(-1074, -1023));
}

/// Edge cases of every function (each is run through sin, cos, atan, log;
/// pairs of them through atan2).
inline std::vector<double> edgeCases() {
  std::vector<double> v = {0.0,
                           -0.0,
                           INFINITY,
                           -INFINITY,
                           NAN,
                           0x1p-1074,
                           0x1p-1022,
                           0x1.fffffffffffffp-1023,
                           0x1.fffffffffffffp1023,
                           1.0,
                           2.0,
                           0.5,
                           0x1p-26,
                           0x1p-27,
                           0x1p-28,
                           0x1.921fb54442d18p-1,
                           0x1.921fb54442d19p-1,
                           1.6e6,
                           1.6e6 - 0.25,
                           6381956970095103.0 * 0x1p797,
                           1e22,
                           1e300,
                           7.0 / 32,
                           149.0 / 32};
  for (int n = 1; n <= 64; ++n) v.push_back(static_cast<double>(n * kPio2L));
  for (int n : {1000, 100000, 1000000, 1018592}) v.push_back(static_cast<double>(n * kPio2L));
  for (int e = -1074; e <= 1023; e += 7) v.push_back(std::ldexp(1.0, e));  // exact powers of two
  for (int k = 1; k <= 8; ++k) {
    v.push_back(1.0 + k * 0x1p-52);
    v.push_back(1.0 - k * 0x1p-53);
  }
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::signbit(v[i])) v.push_back(-v[i]);
  }
  return v;
}

}  // namespace syncarm::det::test
