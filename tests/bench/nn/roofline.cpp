#include "tests/bench/nn/roofline.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <vector>

namespace syncarm::bench {
namespace {

// The widest vector the engine is built for (zmm with AVX-512, else ymm).
#ifdef __AVX512F__
constexpr int kLanes = 16;
#else
constexpr int kLanes = 8;
#endif
typedef float V8 __attribute__((vector_size(4 * kLanes)));

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

double measureFmaRate() {
  // Many short trials, best kept: on a shared machine a trial that ran
  // without preemption shows the core's rate.
  constexpr int kChains = 12;
  constexpr long kIters = 50'000;
  V8 acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = V8{} + static_cast<float>(c) * 1e-3f;
  V8 m = V8{} + 0.999999f, a = V8{} + 1e-7f;
  asm volatile("" : "+x"(m), "+x"(a));
  double best = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < kIters; ++i) {
      for (int c = 0; c < kChains; ++c) acc[c] = acc[c] * m + a;
    }
    const auto t1 = std::chrono::steady_clock::now();
    best = std::max(best, double(kIters) * kChains * kLanes / seconds(t0, t1));
  }
  float sink = 0.0f;
  for (int c = 0; c < kChains; ++c) sink += acc[c][0];
  asm volatile("" : : "x"(sink));
  return best;
}

double measureReadBandwidth(std::size_t bytes) {
  const std::size_t n = bytes / sizeof(V8) / 8 * 8;
  std::vector<V8> buf(n);
  for (std::size_t i = 0; i < n; ++i) buf[i] = V8{} + static_cast<float>(i % 7);
  constexpr int kPasses = 4;  // per trial; the first warms the cache, all are timed
  double best = 0.0;
  V8 s[8] = {};
  for (int trial = 0; trial < 400; ++trial) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < kPasses; ++r) {
      const V8* p = buf.data();
      asm volatile("" : "+r"(p));
      for (std::size_t i = 0; i < n; i += 8) {
        for (int k = 0; k < 8; ++k) s[k] += p[i + k];
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    best = std::max(best, double(kPasses) * double(n) * sizeof(V8) / seconds(t0, t1));
  }
  V8 t = s[0];
  for (int k = 1; k < 8; ++k) t += s[k];
  float sink = t[0];
  asm volatile("" : : "x"(sink));
  return best;
}

}  // namespace syncarm::bench
