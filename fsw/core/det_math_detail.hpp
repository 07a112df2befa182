#pragma once
// Internal to fsw/core/det_math*.cpp: error-free transformations (Knuth's
// TwoSum, Dekker's product with Veltkamp's split: exact without FMA) and the
// argument reduction by pi/2. Correct only with -ffp-contract=off and no
// excess precision (SSE2 / AArch64 doubles), which fsw/core/CMakeLists.txt sets.

#include <bit>
#include <cstdint>

#include "fsw/core/det_math_constants.hpp"

namespace syncarm::det::detail {

/// hi + lo, |lo| <= ulp(hi) / 2 unless stated otherwise.
struct DoubleDouble {
  double hi;
  double lo;
};

inline std::uint64_t bitsOf(double x) {
  return std::bit_cast<std::uint64_t>(x);
}
inline double fromBits(std::uint64_t b) {
  return std::bit_cast<double>(b);
}
inline double absOf(double x) {
  return fromBits(bitsOf(x) & ~(std::uint64_t{1} << 63));
}
inline bool signOf(double x) {
  return (bitsOf(x) >> 63) != 0;
}
/// 2^e for a normal exponent e in [-1022, 1023] (exact).
inline double pow2(int e) {
  return fromBits(static_cast<std::uint64_t>(1023 + e) << 52);
}

/// a + b = s + err exactly (Knuth), any a, b.
inline DoubleDouble twoSum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

/// a + b = s + err exactly when |a| >= |b| (Dekker).
inline DoubleDouble fastTwoSum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

/// a * b = p + err exactly (Dekker, Veltkamp split by 2^27 + 1); needs
/// |a|, |b| < 2^995 and no underflow in the partial products.
inline DoubleDouble twoProd(double a, double b) {
  constexpr double kSplitter = 134217729.0;
  const double ta = kSplitter * a;
  const double ah = ta - (ta - a);
  const double al = a - ah;
  const double tb = kSplitter * b;
  const double bh = tb - (tb - b);
  const double bl = b - bh;
  const double p = a * b;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

/// x = n pi/2 + (hi + lo) with |hi + lo| <= pi/4 (to rounding).
struct Reduced {
  int n;
  double hi;
  double lo;
};

/// Payne-Hanek reduction of a finite ax >= kCodyWaiteLimit (det_reduce.cpp).
Reduced reducePayneHanek(double ax);

constexpr double kCodyWaiteLimit = 1.6e6;  // |n| <= 1018592 < 2^20

/// Cody-Waite reduction of |x| < kCodyWaiteLimit: n = round(x 2/pi) < 2^20;
/// pi/2 in three 33-bit pieces (n * piece exact) and a rounded fourth: ~152
/// bits of pi/2, so the remainder keeps > 70 correct bits after any
/// cancellation there.
inline Reduced reduceCodyWaite(double x) {
  namespace k = constants;
  // Round to nearest integer by the 1.5 * 2^52 shift (exact, |x 2/pi| < 2^51).
  const double fn = (x * k::kInvPio2 + 0x1.8p52) - 0x1.8p52;
  const double r = x - fn * k::kPio2_1;  // exact: both products exact, |r| < 1
  const DoubleDouble a = twoSum(r, -(fn * k::kPio2_2));
  const DoubleDouble b = twoSum(a.hi, -(fn * k::kPio2_3));
  const double lo = (a.lo + b.lo) - fn * k::kPio2_3t;
  const DoubleDouble y = fastTwoSum(b.hi, lo);
  return {static_cast<int>(fn), y.hi, y.lo};
}

/// The reduction of a finite x (any size; |x| > pi/4 for it to be useful).
inline Reduced reducePio2(double x) {
  if (absOf(x) < kCodyWaiteLimit) return reduceCodyWaite(x);
  Reduced r = reducePayneHanek(absOf(x));
  if (signOf(x)) r = {-r.n, -r.hi, -r.lo};
  return r;
}

}  // namespace syncarm::det::detail
