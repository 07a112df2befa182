#pragma once
// The engine's run-time kernel: every layer of a packed model, b + W x then
// the activation. Header-only and always inlined so that each caller compiles
// it for its own instruction set: forward.cpp (one clone per ISA, picked at
// load time) and the test's forced-ISA copies (tests/unit/fsw/nn).
//
// Same bits on every CPU (docs/determinism.md, "NN engine bits"): each output
// is acc = bias; for j in input order: acc = acc + w * x, one rounded multiply
// then one rounded add (built with -ffp-contract=off: no fused multiply-add),
// vectorised across outputs only, so the order and the roundings do not
// depend on the vector width (scalar, SSE2, AVX2, AVX-512 or NEON).

#include <cstddef>

#include "fsw/nn/fast_tanh.hpp"
#include "fsw/nn/mlp.hpp"

#if defined(__ARM_NEON)
#include <arm_neon.h>
#endif

namespace syncarm::nn::kernel {

/// y[0, panels * P) = b + W x for one packed layer (layout: PackedLayer).
/// The P accumulators of a panel stay in registers while the panel's weights
/// stream by once, in order.
template <std::size_t P>
[[gnu::always_inline]] inline void denseLayer(const float* __restrict w,
                                              const float* __restrict bias, std::size_t in,
                                              std::size_t panels, const float* __restrict x,
                                              float* __restrict y) noexcept {
#if defined(__ARM_NEON)
  // Explicit NEON: separate multiply and add. Never vfmaq/vmlaq (they fuse);
  // GCC writes vmulq/vaddq as plain * and +, so -ffp-contract=off must stay.
  static_assert(P % 4 == 0);
  constexpr std::size_t kVecs = P / 4;
  // Fully unrolled so the accumulators live in registers (20 of the 32 for
  // the wide panel); GCC 12 -O3 leaves the 20-vector loop rolled otherwise.
  for (std::size_t p = 0; p < panels; ++p) {
    float32x4_t acc[kVecs];
#pragma GCC unroll 32
    for (std::size_t v = 0; v < kVecs; ++v) acc[v] = vld1q_f32(bias + p * P + 4 * v);
    const float* wp = w + p * in * P;
    for (std::size_t j = 0; j < in; ++j) {
      const float32x4_t xj = vdupq_n_f32(x[j]);
#pragma GCC unroll 32
      for (std::size_t v = 0; v < kVecs; ++v) {
        acc[v] = vaddq_f32(acc[v], vmulq_f32(vld1q_f32(wp + j * P + 4 * v), xj));
      }
    }
#pragma GCC unroll 32
    for (std::size_t v = 0; v < kVecs; ++v) vst1q_f32(y + p * P + 4 * v, acc[v]);
  }
#else
  // Portable: the compiler vectorises the k loop (across outputs) with no
  // reassociation, at whatever width the caller's ISA offers.
  for (std::size_t p = 0; p < panels; ++p) {
    float acc[P];
    for (std::size_t k = 0; k < P; ++k) acc[k] = bias[p * P + k];
    const float* wp = w + p * in * P;
    for (std::size_t j = 0; j < in; ++j) {
      const float xj = x[j];
      for (std::size_t k = 0; k < P; ++k) acc[k] = acc[k] + wp[j * P + k] * xj;
    }
    for (std::size_t k = 0; k < P; ++k) y[p * P + k] = acc[k];
  }
#endif
}

[[gnu::always_inline]] inline void tanhInPlace(float* __restrict y, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) y[i] = fastTanh(y[i]);
}

/// Runs every layer of `model` on the normalised input in `a` (kObsDim
/// floats), using `a` and `b` (kMaxWidthPadded floats each) as ping-pong
/// buffers. Returns the buffer holding the last layer's outputs.
[[gnu::always_inline]] inline const float* forwardLayers(const MlpModel& model, float* a,
                                                         float* b) noexcept {
  float* x = a;
  float* y = b;
  for (std::size_t l = 0; l < model.layerCount; ++l) {
    const PackedLayer& pl = model.layers[l];
    const float* w = model.params.data() + pl.weightOffset;
    const float* bias = model.params.data() + pl.biasOffset;
    const std::size_t panels = pl.outPadded / pl.panel;
    if (pl.panel == kPanelWide) {
      denseLayer<kPanelWide>(w, bias, pl.in, panels, x, y);
    } else {
      denseLayer<kPanelNarrow>(w, bias, pl.in, panels, x, y);
    }
    if (pl.activation == Activation::kTanh) tanhInPlace(y, pl.outPadded);
    float* t = x;  // this layer's output is the next one's input
    x = y;
    y = t;
  }
  return x;
}

/// forwardLayers compiled for the widest ISA of the running CPU (forward.cpp).
const float* runLayers(const MlpModel& model, float* a, float* b) noexcept;

}  // namespace syncarm::nn::kernel
