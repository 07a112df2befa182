#include "tests/bench/nn/roofline.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>

namespace syncarm::bench {
namespace {

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

typedef float V4 __attribute__((vector_size(16)));
typedef float V8 __attribute__((vector_size(32)));
typedef float V16 __attribute__((vector_size(64)));

// Each measurement is a template on the vector type, instantiated in a
// function built for the ISA of that width: the bench measures the widest
// vectors the engine's run-time clone uses on this CPU (fsw/nn/forward.cpp).
template <class V>
[[gnu::always_inline]] inline double mulAddRate() {
  constexpr int kLanes = sizeof(V) / sizeof(float);
  // Many short trials, best kept: on a shared machine a trial that ran
  // without preemption shows the core's rate. A multiply then an add, not
  // fused (-ffp-contract=off), as the engine computes.
  constexpr int kChains = 12;
  constexpr long kIters = 50'000;
  V acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = V{} + static_cast<float>(c) * 1e-3f;
  V m = V{} + 0.999999f, a = V{} + 1e-7f;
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

template <class V>
[[gnu::always_inline]] inline double readBandwidth(std::size_t bytes) {
  const std::size_t n = bytes / sizeof(V) / 8 * 8;
  // Aligned by hand: std::vector<V> drops the vector type's alignment (a
  // template argument loses its attributes), and 64-byte loads would fault.
  const std::unique_ptr<V[], void (*)(void*)> buf(
      static_cast<V*>(std::aligned_alloc(64, n * sizeof(V))), std::free);
  if (!buf) return 0.0;
  for (std::size_t i = 0; i < n; ++i) buf[i] = V{} + static_cast<float>(i % 7);
  constexpr int kPasses = 4;  // per trial; the first warms the cache, all are timed
  double best = 0.0;
  V s[8] = {};
  for (int trial = 0; trial < 400; ++trial) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < kPasses; ++r) {
      const V* p = buf.get();
      asm volatile("" : "+r"(p));
      for (std::size_t i = 0; i < n; i += 8) {
        for (int k = 0; k < 8; ++k) s[k] += p[i + k];
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    best = std::max(best, double(kPasses) * double(n) * sizeof(V) / seconds(t0, t1));
  }
  V t = s[0];
  for (int k = 1; k < 8; ++k) t += s[k];
  float sink = t[0];
  asm volatile("" : : "x"(sink));
  return best;
}

template <class V>
[[gnu::always_inline]] inline float sumOnce(const float* p, std::size_t n) {
  constexpr std::size_t kLanes = sizeof(V) / sizeof(float);
  V s[8] = {};
  for (std::size_t i = 0; i + 8 * kLanes <= n; i += 8 * kLanes) {
    for (std::size_t k = 0; k < 8; ++k) {
      V v;
      __builtin_memcpy(&v, p + i + k * kLanes, sizeof v);
      s[k] += v;
    }
  }
  V t = s[0];
  for (int k = 1; k < 8; ++k) t += s[k];
  return t[0];
}

#if defined(__x86_64__)
__attribute__((target("avx512f"))) float sumOnce16(const float* p, std::size_t n) {
  return sumOnce<V16>(p, n);
}
__attribute__((target("avx2"))) float sumOnce8(const float* p, std::size_t n) {
  return sumOnce<V8>(p, n);
}
__attribute__((target("avx512f"))) double mulAddRate16() {
  return mulAddRate<V16>();
}
__attribute__((target("avx2"))) double mulAddRate8() {
  return mulAddRate<V8>();
}
__attribute__((target("avx512f"))) double readBandwidth16(std::size_t b) {
  return readBandwidth<V16>(b);
}
__attribute__((target("avx2"))) double readBandwidth8(std::size_t b) {
  return readBandwidth<V8>(b);
}
#endif

}  // namespace

double measureFmaRate() {
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx512f")) return mulAddRate16();
  if (__builtin_cpu_supports("avx2")) return mulAddRate8();
#endif
  return mulAddRate<V4>();
}

double measureReadBandwidth(std::size_t bytes) {
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx512f")) return readBandwidth16(bytes);
  if (__builtin_cpu_supports("avx2")) return readBandwidth8(bytes);
#endif
  return readBandwidth<V4>(bytes);
}

float readOnce(const float* p, std::size_t n) {
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx512f")) return sumOnce16(p, n);
  if (__builtin_cpu_supports("avx2")) return sumOnce8(p, n);
#endif
  return sumOnce<V4>(p, n);
}

}  // namespace syncarm::bench
