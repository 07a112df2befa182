// Argument reduction by pi/2 for det::sin/cos (fsw/core/det_math.hpp) of
// |x| >= 1.6e6; below that, Cody-Waite (inline in det_math_detail.hpp: every
// flight angle takes it). Payne-Hanek with integers: x = m 2^e (m 53 bits);
// the bits of 2/pi that would put multiples of 4 into x 2/pi are skipped,
// the next 192 are multiplied by m (mod 2^192): quadrant and a 190-bit
// fraction, times pi/2 in 128-bit fixed point. Any double's remainder is
// > 2^-62 (its nearest approach to a multiple of pi/2), so >= 64 bits survive.
#include <bit>

#include "fsw/core/det_math_constants.hpp"
#include "fsw/core/det_math_detail.hpp"

namespace syncarm::det::detail {
namespace {

namespace k = constants;
using U64 = std::uint64_t;
__extension__ typedef unsigned __int128 U128;

/// 64 bits of 2/pi from bit `bit` of kTwoOverPi (bit 0: msb of word 0).
U64 twoOverPiWord(int bit) {
  const int j = bit >> 6;
  const int sh = bit & 63;
  if (sh == 0) return k::kTwoOverPi[j];
  return (k::kTwoOverPi[j] << sh) | (k::kTwoOverPi[j + 1] >> (64 - sh));
}

/// (f2:f1) 2^-(128 + shift) times pi/2 as a double-double (f2's msb set).
DoubleDouble fixedTimesPio2(U64 f2, U64 f1, int shift) {
  const U128 hh = static_cast<U128>(f2) * k::kPio2FixedHi;
  const U128 hl = static_cast<U128>(f2) * k::kPio2FixedLo;
  const U128 lh = static_cast<U128>(f1) * k::kPio2FixedHi;
  const U128 ll = static_cast<U128>(f1) * k::kPio2FixedLo;
  const U128 mid = static_cast<U128>(static_cast<U64>(hl)) + static_cast<U64>(lh) + (ll >> 64);
  U128 top = hh + (hl >> 64) + (lh >> 64) + (mid >> 64);  // product >> 128
  int e = 127 + shift;                                    // value = top 2^-e; top >= 2^126
  if ((top >> 127) == 0) {
    top <<= 1;
    e += 1;
  }
  const U64 t1 = static_cast<U64>(top >> 64);
  const U64 t0 = static_cast<U64>(top);
  const double hi = static_cast<double>(t1 & ~U64{0x7FF}) * pow2(64 - e);  // 53 bits, exact
  const double lo = static_cast<double>(((t1 & 0x7FF) << 53) | (t0 >> 11)) * pow2(11 - e);
  return fastTwoSum(hi, lo);
}

}  // namespace

Reduced reducePayneHanek(double ax) {  // finite, ax >= kCodyWaiteLimit
  const U64 b = bitsOf(ax);
  const int e = static_cast<int>(b >> 52) - 1075;  // ax = m 2^e
  const U64 m = (b & ((U64{1} << 52) - 1)) | (U64{1} << 52);
  // Bit p after the point weighs m 2^(e-p) in x 2/pi: p <= e - 2 gives
  // multiples of 4. Keep p = e - 1 onwards (word 0 holds p = -63..0).
  const int start = (e - 1) + 63;
  const U64 w0 = twoOverPiWord(start);
  const U64 w1 = twoOverPiWord(start + 64);
  const U64 w2 = twoOverPiWord(start + 128);
  const U128 p2 = static_cast<U128>(m) * w2;
  const U128 p1 = static_cast<U128>(m) * w1;
  const U128 t = (p2 >> 64) + static_cast<U64>(p1);
  const U64 r0 = static_cast<U64>(p2);
  const U64 r1 = static_cast<U64>(t);
  const U64 r2 = static_cast<U64>(p1 >> 64) + m * w0 + static_cast<U64>(t >> 64);
  // (r2:r1:r0) 2^-190 = x 2/pi mod 4: quadrant in r2's top 2 bits.
  int n = static_cast<int>(r2 >> 62);
  U64 f2 = (r2 << 2) | (r1 >> 62);
  U64 f1 = (r1 << 2) | (r0 >> 62);
  U64 f0 = r0 << 2;
  const bool negative = (f2 >> 63) != 0;  // fraction >= 1/2: next quadrant, minus
  if (negative) {
    n += 1;
    f2 = ~f2;
    f1 = ~f1;
    f0 = ~f0 + 1;
    if (f0 == 0 && ++f1 == 0) ++f2;
  }
  int shift = 0;
  if (f2 == 0) {
    f2 = f1;
    f1 = f0;
    f0 = 0;
    shift = 64;
  }
  if (f2 == 0) return {n & 3, 0.0, 0.0};  // not reached by any double
  const int lz = std::countl_zero(f2);
  if (lz != 0) {
    f2 = (f2 << lz) | (f1 >> (64 - lz));
    f1 = (f1 << lz) | (f0 >> (64 - lz));
  }
  DoubleDouble r = fixedTimesPio2(f2, f1, shift + lz);
  if (negative) r = {-r.hi, -r.lo};
  return {n & 3, r.hi, r.lo};
}

}  // namespace syncarm::det::detail
