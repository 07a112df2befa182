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
// depend on the vector width (SSE2, AVX2, AVX-512 or NEON: 4, 8 or 16 lanes).

#include <cstddef>

#include "fsw/nn/fast_tanh.hpp"
#include "fsw/nn/mlp.hpp"

namespace syncarm::nn::kernel {

/// L floats, lane by lane: one register of the caller's instruction set (4:
/// SSE2 or NEON, 8: AVX2, 16: AVX-512). A vector type, not the
/// auto-vectoriser: on plain float loops GCC 12 vectorised the 16-wide panel
/// over its inputs instead (an in-order reduction through shuffles, 20% of
/// the evaluation time). Its + and * are IEEE operations per lane, never
/// fused (-ffp-contract=off): any L gives the same bits.
template <std::size_t L>
struct Lanes {
  typedef float V __attribute__((vector_size(4 * L)));
};

/// Lanes of the instruction set the including file is compiled for
/// (forward.cpp names its own for each version).
#if defined(__AVX512F__)
inline constexpr std::size_t kLanes = 16;
#elif defined(__AVX__)
inline constexpr std::size_t kLanes = 8;
#else
inline constexpr std::size_t kLanes = 4;
#endif

/// acc = acc + w[0, L) * x (by reference: a vector wider than the baseline's
/// passed or returned by value would change the ABI).
template <std::size_t L>
[[gnu::always_inline]] inline void addProduct(typename Lanes<L>::V& acc, const float* w,
                                              float x) noexcept {
  typename Lanes<L>::V wv;
  __builtin_memcpy(&wv, w, sizeof wv);
  acc = acc + wv * x;
}

[[gnu::always_inline]] inline void tanhInPlace(float* __restrict y, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) y[i] = fastTanh(y[i]);
}

/// y[0, panels * P) = b + W x for one packed layer (layout: PackedLayer),
/// then tanh if `applyTanh`. A panel's P / L accumulators stay in registers
/// while its bias and weights stream by once, in order (the whole model is
/// one sequential stream); its tanh runs while the next panel's weights load.
template <std::size_t P, std::size_t L>
[[gnu::always_inline]] inline void denseLayer(const float* __restrict w, std::size_t in,
                                              std::size_t panels, bool applyTanh,
                                              const float* __restrict x,
                                              float* __restrict y) noexcept {
  static_assert(P % L == 0);
  constexpr std::size_t kVecs = P / L;
  for (std::size_t p = 0; p < panels; ++p) {
    const float* bp = w + p * (in + 1) * P;
    const float* wp = bp + P;
    typename Lanes<L>::V acc[kVecs];
    // Unrolled so the accumulators stay in registers (GCC 12 -O3 leaves a
    // 20-register loop rolled otherwise).
#pragma GCC unroll 32
    for (std::size_t v = 0; v < kVecs; ++v) __builtin_memcpy(&acc[v], bp + L * v, sizeof acc[v]);
    for (std::size_t j = 0; j < in; ++j) {
#pragma GCC unroll 32
      for (std::size_t v = 0; v < kVecs; ++v) addProduct<L>(acc[v], wp + j * P + L * v, x[j]);
    }
    float* yp = y + p * P;
#pragma GCC unroll 32
    for (std::size_t v = 0; v < kVecs; ++v) __builtin_memcpy(yp + L * v, &acc[v], sizeof acc[v]);
    if (applyTanh) tanhInPlace(yp, P);
  }
}

/// Runs every layer of `model` on the normalised input in `a` (kObsDim
/// floats), using `a` and `b` (kMaxWidthPadded floats each) as ping-pong
/// buffers, with L-float vectors. Returns the buffer holding the last
/// layer's outputs.
template <std::size_t L = kLanes>
[[gnu::always_inline]] inline const float* forwardLayers(const MlpModel& model, float* a,
                                                         float* b) noexcept {
  float* x = a;
  float* y = b;
  for (std::size_t l = 0; l < model.layerCount; ++l) {
    const PackedLayer& pl = model.layers[l];
    const float* w = model.params.data() + pl.offset;
    const std::size_t panels = pl.outPadded / pl.panel;
    const bool applyTanh = pl.activation == Activation::kTanh;
    if (pl.panel == kPanelWide) {
      denseLayer<kPanelWide, L>(w, pl.in, panels, applyTanh, x, y);
    } else {
      denseLayer<kPanelNarrow, L>(w, pl.in, panels, applyTanh, x, y);
    }
    float* t = x;  // this layer's output is the next one's input
    x = y;
    y = t;
  }
  return x;
}

/// forwardLayers compiled for the widest ISA of the running CPU (forward.cpp).
const float* runLayers(const MlpModel& model, float* a, float* b) noexcept;

}  // namespace syncarm::nn::kernel
