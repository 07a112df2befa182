#pragma once
// Single-precision tanh as a 13/6-degree rational interpolant on [-c, c],
// +/-1 outside: the approximation of Eigen 3.4 (generic_fast_tanh_float,
// Eigen/src/Core/MathFunctionsImpl.h), written as a plain function so a loop
// over an array of them vectorizes. Max abs error vs. double tanh over
// [-10, 10]: see tests/unit/fsw/nn/test_mlp.cpp (< 5e-7).

#include <cmath>

namespace syncarm::nn {

/// tanh(x) for float x (NaN in gives NaN out). Selects only, no branches:
/// a loop over it vectorizes when built with -fno-trapping-math (fsw/nn is).
/// Built with -ffp-contract=off, each Horner step is a rounded multiply then
/// a rounded add on every CPU (no FMA), so the bits do not depend on the ISA.
inline float fastTanh(float x) noexcept {
  constexpr float kClamp = 7.90531110763549805f;
  float xc = x > kClamp ? kClamp : x;
  xc = xc < -kClamp ? -kClamp : xc;
  const float x2 = xc * xc;
  float p = x2 * -2.76076847742355e-16f + 2.00018790482477e-13f;
  p = x2 * p + -8.60467152213735e-11f;
  p = x2 * p + 5.12229709037114e-08f;
  p = x2 * p + 1.48572235717979e-05f;
  p = x2 * p + 6.37261928875436e-04f;
  p = x2 * p + 4.89352455891786e-03f;
  p = xc * p;
  float q = x2 * 1.19825839466702e-06f + 1.18534705686654e-04f;
  q = x2 * q + 2.26843463243900e-03f;
  q = x2 * q + 4.89352518554385e-03f;
  const float r = p / q;
  // Near 0 the interpolant loses relative accuracy; tanh(x) = x there.
  return std::fabs(x) < 0.0004f ? x : r;
}

}  // namespace syncarm::nn
