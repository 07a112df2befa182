// Deterministic sin, cos, atan, atan2, log (fsw/core/det_math.hpp). Each
// kernel is a Taylor polynomial (coefficients: the exact series terms
// rounded, det_math_constants.hpp) on an interval small enough that the
// first neglected term is below 2^-58 of the result, evaluated in a fixed
// order (Horner; Estrin for sin and cos: half the latency); the reductions
// keep the kernel's argument to about 2^-70.
#include "fsw/core/det_math.hpp"

#include <limits>

#include "fsw/core/det_math_constants.hpp"
#include "fsw/core/det_math_detail.hpp"

namespace syncarm::det {
namespace {

namespace k = constants;
using detail::absOf;
using detail::bitsOf;
using detail::DoubleDouble;
using detail::fastTwoSum;
using detail::fromBits;
using detail::signOf;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// sin(x + y), |x| <= pi/4, |y| <= ulp(x): x + x^3 S(x^2) + y (1 - x^2/2)
/// (the correction as in fdlibm's __kernel_sin; Taylor to x^17).
double sinKernel(double x, double y) {
  const double z = x * x;
  const double v = z * x;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  // r = S[1] + z S[2] + ... + z^6 S[7] by Estrin (pairs, then z^2, z^4).
  const double p12 = k::kSin[1] + z * k::kSin[2];
  const double p34 = k::kSin[3] + z * k::kSin[4];
  const double p56 = k::kSin[5] + z * k::kSin[6];
  const double r = (p12 + z2 * p34) + z4 * (p56 + z2 * k::kSin[7]);
  return x - ((z * (0.5 * y - v * r) - y) - v * k::kSin[0]);
}

/// cos(x + y), |x| <= pi/4: 1 - x^2/2 + x^4 C(x^2) - x y, with 1 - x^2/2
/// carried as w + ((1 - w) - x^2/2) (exact, musl's __cos). Taylor to x^18.
double cosKernel(double x, double y) {
  const double z = x * x;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  // C[0] + z C[1] + ... + z^7 C[7] by Estrin, times z.
  const double p01 = k::kCos[0] + z * k::kCos[1];
  const double p23 = k::kCos[2] + z * k::kCos[3];
  const double p45 = k::kCos[4] + z * k::kCos[5];
  const double p67 = k::kCos[6] + z * k::kCos[7];
  const double r = z * ((p01 + z2 * p23) + z4 * (p45 + z2 * p67));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + (z * r - x * y));
}

/// sin x for x = q pi/2 + y, from sin y and cos y (cos x is q + 1): odd q
/// takes cos y, q = 2, 3 (mod 4) the negative. The one quadrant rule.
double byQuadrant(int q, double sinY, double cosY) {
  const double v = (q & 1) != 0 ? cosY : sinY;
  return (q & 2) != 0 ? -v : v;
}

/// sin (which == 0) or cos (which == 1) of a finite x, |x| > pi/4: only the
/// kernel that the quadrant takes.
double reducedSinCos(const detail::Reduced& r, int which) {
  const int q = r.n + which;
  if ((q & 1) != 0) return byQuadrant(q, 0.0, cosKernel(r.hi, r.lo));
  return byQuadrant(q, sinKernel(r.hi, r.lo), 0.0);
}

constexpr double kPio4 = k::kPio4Hi;  // just below pi/4: kernels take |x| <= it directly
constexpr double kTinySin = 0x1p-26;  // sin x rounds to x below (x^2/6 < 2^-54)
constexpr double kTinyCos = 0x1p-27;  // cos x rounds to 1 below (x^2/2 < 2^-55)

/// atan(z) on [0, 7/32] for z = zh + zl: z + z^3 A(z^2) + zl (1 - z^2), to z^27.
DoubleDouble atanSmall(double zh, double zl) {
  const double z2 = zh * zh;
  double p = k::kAtan[12];
  for (int i = 11; i >= 0; --i) p = k::kAtan[i] + z2 * p;
  return {zh, (zh * z2) * p + (zl - zl * z2)};
}

constexpr double kAtanSmallEnd = 7.0 / 32.0;
constexpr double kAtanTableEnd = (k::kAtanLastK + 0.5) / 16.0;  // 149/32

/// atan(z) for z = zh + zl >= 0 (zh may be +inf), as hi + lo (|lo| <= 0.22):
///   z < 7/32:   the series;
///   z < 149/32: atan(c) + atan((z - c) / (1 + z c)), c = k/16 nearest z
///               (z - c exact; |t| <= 1/32 so t's error weighs <= 0.15 ulp);
///   beyond:     pi/2 - atan(1/z), 1/z as a double-double (Dekker).
DoubleDouble atanPositive(double zh, double zl) {
  if (zh < kAtanSmallEnd) return atanSmall(zh, zl);
  if (zh < kAtanTableEnd) {
    const int i = static_cast<int>(zh * 16.0 + 0.5);
    const double c = static_cast<double>(i) * 0.0625;
    const double t = ((zh - c) + zl) / (1.0 + zh * c);
    const double t2 = t * t;
    double p = k::kAtan[5];
    for (int j = 4; j >= 0; --j) p = k::kAtan[j] + t2 * p;
    const int row = i - k::kAtanFirstK;
    return {k::kAtanHi[row], k::kAtanLo[row] + (t + (t * t2) * p)};
  }
  const double wh = 1.0 / zh;
  double wl = 0.0;
  if (zh < 0x1p60) {
    const DoubleDouble p = detail::twoProd(zh, wh);
    wl = (((1.0 - p.hi) - p.lo) - zl * wh) / zh;
  }
  const DoubleDouble a = atanSmall(wh, wl);
  return {k::kPio2Hi, (k::kPio2Lo - a.lo) - a.hi};
}

/// ay / ax as a double-double (ax, ay finite, > 0). The low part is kept
/// where it matters (2^-60 < q < 2^60), computed on both scaled by the same
/// power of two into Dekker's safe range (exact, q unchanged).
DoubleDouble quotient(double ay, double ax) {
  const double q = ay / ax;
  if (!(q > 0x1p-60 && q < 0x1p60)) return {q, 0.0};
  double sy = ay;
  double sx = ax;
  const double big = ay > ax ? ay : ax;
  if (big > 0x1p500) {
    sy *= 0x1p-600;
    sx *= 0x1p-600;
  } else if (big < 0x1p-500) {
    sy *= 0x1p600;
    sx *= 0x1p600;
  }
  const DoubleDouble p = detail::twoProd(q, sx);
  return {q, ((sy - p.hi) - p.lo) / sx};
}

/// atan2(|y|, x) for finite nonzero x, y: in [0, pi].
double atan2Magnitude(double ay, double x) {
  const DoubleDouble z = quotient(ay, absOf(x));
  const DoubleDouble a = atanPositive(z.hi, z.lo);
  if (!signOf(x)) return a.hi + a.lo;
  const DoubleDouble s = fastTwoSum(k::kPiHi, -a.hi);  // pi - atan(|y/x|)
  return s.hi + ((s.lo + k::kPiLo) - a.lo);
}

}  // namespace

double sin(double x) noexcept {
  const double ax = absOf(x);
  if (ax <= kPio4) return ax < kTinySin ? x : sinKernel(x, 0.0);
  if (!(ax < kInf)) return x - x;  // NaN for +-inf and NaN
  return reducedSinCos(detail::reducePio2(x), 0);
}

double cos(double x) noexcept {
  const double ax = absOf(x);
  if (ax <= kPio4) return ax < kTinyCos ? 1.0 : cosKernel(x, 0.0);
  if (!(ax < kInf)) return x - x;
  return reducedSinCos(detail::reducePio2(x), 1);
}

void sincos(double x, double& s, double& c) noexcept {
  const double ax = absOf(x);
  if (ax <= kPio4) {
    s = ax < kTinySin ? x : sinKernel(x, 0.0);
    c = ax < kTinyCos ? 1.0 : cosKernel(x, 0.0);
    return;
  }
  if (!(ax < kInf)) {
    s = c = x - x;
    return;
  }
  // One reduction, both kernels once.
  const detail::Reduced r = detail::reducePio2(x);
  const double sinY = sinKernel(r.hi, r.lo);
  const double cosY = cosKernel(r.hi, r.lo);
  s = byQuadrant(r.n, sinY, cosY);
  c = byQuadrant(r.n + 1, sinY, cosY);
}

double atan(double x) noexcept {
  if (x != x) return x + x;
  const DoubleDouble a = atanPositive(absOf(x), 0.0);
  const double r = a.hi + a.lo;
  return signOf(x) ? -r : r;
}

double atan2(double y, double x) noexcept {
  if (x != x || y != y) return x + y;
  const double ay = absOf(y);
  const double ax = absOf(x);
  double mag;  // atan2(|y|, x), Annex F.9.1.4 for the special cases
  if (ay == 0.0) {
    mag = signOf(x) ? k::kPiHi : 0.0;  // (+-0, -0 or x < 0): +-pi; (+-0, +0 or x > 0): +-0
  } else if (ax == kInf) {
    if (ay == kInf) {
      mag = signOf(x) ? k::k3Pio4Hi : k::kPio4Hi;
    } else {
      mag = signOf(x) ? k::kPiHi : 0.0;
    }
  } else if (ax == 0.0 || ay == kInf) {
    mag = k::kPio2Hi;
  } else {
    mag = atan2Magnitude(ay, x);
  }
  return signOf(y) ? -mag : mag;
}

double log(double x) noexcept {
  if (x != x) return x + x;
  if (x < 0.0) return kNaN;
  if (x == 0.0) return -kInf;
  if (x == kInf) return x;
  std::uint64_t b = bitsOf(x);
  int e = 0;
  if (b < (std::uint64_t{1} << 52)) {  // subnormal: scale by 2^54 (exact)
    b = bitsOf(x * 0x1p54);
    e = -54;
  }
  e += static_cast<int>(b >> 52) - 1023;
  double m = fromBits((b & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1023} << 52));
  if (m > 2.0 * k::kSqrtHalf) {  // m in (sqrt(1/2), sqrt 2]
    m *= 0.5;
    e += 1;
  }
  // log(1 + f) = f - f^2/2 + s (f^2/2 + R), s = f / (2 + f), R = 2 s^2/3 + ...
  // (fdlibm's e_log.c arrangement, Taylor to s^22 in R).
  const double f = m - 1.0;  // exact
  const double s = f / (2.0 + f);
  const double z = s * s;
  double r = k::kLog[10];
  for (int i = 9; i >= 0; --i) r = k::kLog[i] + z * r;
  r = z * r;
  const double hfsq = 0.5 * f * f;
  const double dk = static_cast<double>(e);
  return dk * k::kLn2Hi - ((hfsq - (s * (hfsq + r) + dk * k::kLn2Lo)) - f);
}

}  // namespace syncarm::det
