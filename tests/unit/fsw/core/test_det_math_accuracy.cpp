// det_math against independent references (issue 16): x87 long double
// (glibc's sinl, cosl, atanl, atan2l, logl: ~2^-11 ulp of a double) over
// 10^7 seeded arguments per function plus the edge cases, every 64th of
// them also against __float128 (libquadmath, ~2^-60 ulp). Asserts the error
// bounds of fsw/core/det_math.hpp and prints one table row per function:
//   | function | bound | worst ulp | at | args | max diff vs libm (ulp) |
// The reference's own error (long double against __float128) is asserted
// below 0.01 ulp, so a reported worst case is right to that.
#include <gtest/gtest.h>
#include <quadmath.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fsw/core/det_math.hpp"
#include "tests/unit/fsw/core/det_math_cases.hpp"

namespace syncarm::det::test {
namespace {

constexpr long kRandomArgs = 10'000'000;
constexpr long kQuadEvery = 64;

struct Worst {
  double ulp = 0.0;
  double y = 0.0;  // the argument (atan2: y, x)
  double x = 0.0;
};

struct Sweep {
  Worst det;           // against long double
  Worst detQuad;       // against __float128, the subset
  double refQuad = 0;  // long double against __float128, the subset
  Worst libm;          // |det - libm| in ulps of libm's double
  long count = 0;

  void add(double got, long double ref, double libm, double y, double x) {
    const double e = ulpError(got, ref);
    if (!(e <= det.ulp)) det = {e, y, x};
    const double d = ulpError(got, libm);
    if (!(d <= this->libm.ulp)) this->libm = {d, y, x};
    ++count;
  }
  void addQuad(double got, long double ref, __float128 q, double y, double x) {
    const double e = quadUlpError(got, q);
    if (!(e <= detQuad.ulp)) detQuad = {e, y, x};
    const double r = quadUlpError(ref, q);
    if (!(r <= refQuad)) refQuad = r;
  }
  /// glibc's error at (y, x) against long double (x unused for one-argument functions).
  static double libmErrorAt(const char* name, double y, double x) {
    const std::string n = name;
    if (n == "sin") return ulpError(std::sin(y), sinl(y));
    if (n == "cos") return ulpError(std::cos(y), cosl(y));
    if (n == "atan") return ulpError(std::atan(y), atanl(y));
    if (n == "log") return ulpError(std::log(y), logl(y));
    return ulpError(std::atan2(y, x), atan2l(y, x));
  }
  /// |a - q| in ulps of the double nearest q (a double or long double).
  template <class T>
  static double quadUlpError(T a, __float128 q) {
    if (isnanq(q)) return std::isnan(a) ? 0.0 : INFINITY;
    if (isinfq(q)) return static_cast<__float128>(a) == q ? 0.0 : INFINITY;
    const double r = static_cast<double>(q);
    int e = 0;
    (void)std::frexp(r == 0.0 ? 0x1p-1074 : r, &e);
    const __float128 ulp = ldexpq(1, std::max(e - 53, -1074));
    return static_cast<double>(fabsq(static_cast<__float128>(a) - q) / ulp);
  }
  void report(const char* name, double bound, bool twoArgs) const {
    char at[96];
    if (twoArgs) {
      std::snprintf(at, sizeof at, "y=%a x=%a", det.y, det.x);
    } else {
      std::snprintf(at, sizeof at, "x=%a", det.y);
    }
    std::printf("| %s | %.0f | %.3f | %s | %ld | %.3f |\n", name, bound, det.ulp, at, count,
                libm.ulp);
    std::printf("  (largest difference from libm at y=%a x=%a: libm's own error there %.3f ulp)\n",
                libm.y, libm.x, libmErrorAt(name, libm.y, libm.x));
    std::printf("  (subset vs __float128: det worst %.3f ulp; long double's own error %.5f ulp)\n",
                detQuad.ulp, refQuad);
    EXPECT_LE(det.ulp, bound) << name;
    EXPECT_LE(detQuad.ulp, bound) << name;
    EXPECT_LT(refQuad, 0.01) << name << ": the long double reference is not good enough";
    EXPECT_GE(count, kRandomArgs);
  }
};

/// Runs f (det), ref (long double), lib (libm double) and quad over the
/// edge cases then kRandomArgs arguments of `gen`.
template <class Gen, class Det, class Ref, class Lib, class Quad>
Sweep sweepUnary(std::uint64_t seed, Gen gen, Det f, Ref ref, Lib lib, Quad quad) {
  Sweep s;
  const auto one = [&](double x, long i) {
    const double got = f(x);
    const long double r = ref(static_cast<long double>(x));
    s.add(got, r, lib(x), x, 0.0);
    if (i % kQuadEvery == 0) s.addQuad(got, r, quad(static_cast<__float128>(x)), x, 0.0);
  };
  long i = 0;
  for (double x : edgeCases()) one(x, kQuadEvery * i++);
  SplitMix g(seed);
  for (long n = 0; n < kRandomArgs; ++n) one(gen(g), n);
  return s;
}

constexpr double kTrigBound = 1.0;
constexpr double kAtanBound = 1.0;
constexpr double kAtan2Bound = 1.0;
constexpr double kLogBound = 1.0;

TEST(DetMathAccuracy, Sin) {
  const Sweep s = sweepUnary(
      0x5151, trigArgument, [](double x) { return det::sin(x); },
      [](long double x) { return sinl(x); }, [](double x) { return std::sin(x); },
      [](__float128 x) { return sinq(x); });
  s.report("sin", kTrigBound, false);
}

TEST(DetMathAccuracy, Cos) {
  const Sweep s = sweepUnary(
      0xC05, trigArgument, [](double x) { return det::cos(x); },
      [](long double x) { return cosl(x); }, [](double x) { return std::cos(x); },
      [](__float128 x) { return cosq(x); });
  s.report("cos", kTrigBound, false);
}

TEST(DetMathAccuracy, SinCosHasTheBitsOfSinAndCos) {
  SplitMix g(0x51C05);
  long mismatches = 0;
  std::vector<double> args = edgeCases();
  for (long n = 0; n < kRandomArgs; ++n) args.push_back(trigArgument(g));
  for (double x : args) {
    double s = 0.0;
    double c = 0.0;
    det::sincos(x, s, c);
    const double s1 = det::sin(x);
    const double c1 = det::cos(x);
    // Bit patterns (NaN == NaN, -0 != +0).
    mismatches += std::bit_cast<std::uint64_t>(s) != std::bit_cast<std::uint64_t>(s1);
    mismatches += std::bit_cast<std::uint64_t>(c) != std::bit_cast<std::uint64_t>(c1);
  }
  std::printf("| sincos | 1 | (bits of sin and cos) | | %zu | |\n", args.size());
  EXPECT_EQ(mismatches, 0);
}

TEST(DetMathAccuracy, Atan) {
  const Sweep s = sweepUnary(
      0xA7A, atanArgument, [](double x) { return det::atan(x); },
      [](long double x) { return atanl(x); }, [](double x) { return std::atan(x); },
      [](__float128 x) { return atanq(x); });
  s.report("atan", kAtanBound, false);
}

TEST(DetMathAccuracy, Log) {
  const Sweep s = sweepUnary(
      0x106, logArgument, [](double x) { return det::log(x); },
      [](long double x) { return logl(x); }, [](double x) { return std::log(x); },
      [](__float128 x) { return logq(x); });
  s.report("log", kLogBound, false);
}

TEST(DetMathAccuracy, Atan2) {
  Sweep s;
  const auto one = [&s](double y, double x, long i) {
    const double got = det::atan2(y, x);
    const long double r = atan2l(static_cast<long double>(y), static_cast<long double>(x));
    s.add(got, r, std::atan2(y, x), y, x);
    if (i % kQuadEvery == 0) {
      s.addQuad(got, r, atan2q(static_cast<__float128>(y), static_cast<__float128>(x)), y, x);
    }
  };
  const std::vector<double> edges = edgeCases();
  long i = 0;
  for (double y : edges) {
    for (double x : edges) one(y, x, i++);
  }
  SplitMix g(0xA7A2);
  for (long n = 0; n < kRandomArgs; ++n) {
    double y = 0.0;
    double x = 0.0;
    atan2Point(g, y, x);
    one(y, x, n);
  }
  s.report("atan2", kAtan2Bound, true);
}

}  // namespace
}  // namespace syncarm::det::test
