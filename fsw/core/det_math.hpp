#pragma once
// Deterministic elementary functions (issue 16, STYLE 7c): the same bits on
// every CPU and compiler that implements IEEE 754 binary64 with round to
// nearest. Built only from + - * / (correctly rounded), integer operations
// on the bits and a fixed evaluation order; no libm call, no FMA (this
// library is compiled with -ffp-contract=off whatever the global flags), no
// table filled at run time. Every constant is in det_math_constants.hpp,
// generated at 500 digits by gen_det_math_constants.py (mpmath).
//
// Error bounds (ulps of the exact result, round to nearest), checked by
// tests/unit/fsw/core/test_det_math_accuracy.cpp over >= 10^7 arguments
// each against x87 long double (and a subset against __float128); the
// measured worst cases are in docs/determinism.md:
//   sin, cos, sincos  <= 1 ulp, every finite x (|x| < 1.6e6: Cody-Waite
//                     reduction with pi/2 in 4 pieces; beyond: exact
//                     Payne-Hanek reduction with 1216 bits of 2/pi)
//   atan              <= 1 ulp
//   atan2             <= 1 ulp (atan of a double-double quotient)
//   log               <= 1 ulp, subnormals included
// Special values follow C99 Annex F (IEC 60559): sin/cos(+-inf or NaN) and
// log(x < 0) are NaN; NaN in, NaN out; sin(+-0) = +-0, atan(+-0) = +-0,
// atan(+-inf) = +-pi/2; log(+-0) = -inf, log(+inf) = +inf, log(1) = +0;
// atan2 signs, zeros and infinities as Annex F.9.1.4 lists them.
// sincos(x, s, c) gives the same bits as sin(x) and cos(x).
// Thread-safe (no state), never allocates, never throws.

namespace syncarm::det {

/// sin x (x in rad).
double sin(double x) noexcept;
/// cos x (x in rad).
double cos(double x) noexcept;
/// s = sin x, c = cos x with one argument reduction; the bits of sin and cos.
void sincos(double x, double& s, double& c) noexcept;
/// atan x in [-pi/2, pi/2].
double atan(double x) noexcept;
/// The angle of the point (x, y) from the +x axis, in [-pi, pi].
double atan2(double y, double x) noexcept;
/// Natural logarithm.
double log(double x) noexcept;

}  // namespace syncarm::det
