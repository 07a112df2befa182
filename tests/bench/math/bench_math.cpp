// ns per call of syncarm::det against glibc's libm (issue 16): each
// benchmark runs one function over 1024 seeded arguments of the range the
// flight code uses (joint and scenario angles in [-2pi, 2pi]; atan2 over
// every quadrant; log of manipulabilities, log-uniform 1e-12..1) and reports
// the time of one call (docs/determinism.md has the medians); the Chained
// ones time one call's latency.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "fsw/core/det_math.hpp"

namespace {

constexpr int kArgs = 1024;

std::vector<double> seeded(double lo, double hi, std::uint64_t seed, bool logScale = false) {
  std::vector<double> v(kArgs);
  std::uint64_t x = seed;
  for (double& a : v) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(x >> 11) * 0x1.0p-53;
    a = logScale ? std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * u) : lo + (hi - lo) * u;
  }
  return v;
}

const std::vector<double>& angles() {
  static const std::vector<double> v = seeded(-2.0 * std::numbers::pi, 2.0 * std::numbers::pi, 1);
  return v;
}

template <class F>
void unary(benchmark::State& state, const std::vector<double>& args, F f) {
  for (auto _ : state) {
    double sum = 0.0;
    for (double a : args) sum += f(a);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(args.size()));
  state.counters["ns_per_call"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(args.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_DetSin(benchmark::State& s) {
  unary(s, angles(), [](double x) { return syncarm::det::sin(x); });
}
void BM_LibmSin(benchmark::State& s) {
  unary(s, angles(), [](double x) { return std::sin(x); });
}
void BM_DetCos(benchmark::State& s) {
  unary(s, angles(), [](double x) { return syncarm::det::cos(x); });
}
void BM_LibmCos(benchmark::State& s) {
  unary(s, angles(), [](double x) { return std::cos(x); });
}
void BM_DetSinCos(benchmark::State& s) {
  unary(s, angles(), [](double x) {
    double sn = 0.0;
    double cs = 0.0;
    syncarm::det::sincos(x, sn, cs);
    return sn + cs;
  });
}
void BM_LibmSinCos(benchmark::State& s) {  // glibc's sincos is sin + cos with one reduction
  unary(s, angles(), [](double x) { return std::sin(x) + std::cos(x); });
}
void BM_DetAtan2(benchmark::State& s) {
  static const std::vector<double> y = seeded(-1.0, 1.0, 2);
  static const std::vector<double> x = seeded(-1.0, 1.0, 3);
  for (auto _ : s) {
    double sum = 0.0;
    for (int i = 0; i < kArgs; ++i) sum += syncarm::det::atan2(y[i], x[i]);
    benchmark::DoNotOptimize(sum);
  }
  s.counters["ns_per_call"] =
      benchmark::Counter(static_cast<double>(s.iterations()) * kArgs,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void BM_LibmAtan2(benchmark::State& s) {
  static const std::vector<double> y = seeded(-1.0, 1.0, 2);
  static const std::vector<double> x = seeded(-1.0, 1.0, 3);
  for (auto _ : s) {
    double sum = 0.0;
    for (int i = 0; i < kArgs; ++i) sum += std::atan2(y[i], x[i]);
    benchmark::DoNotOptimize(sum);
  }
  s.counters["ns_per_call"] =
      benchmark::Counter(static_cast<double>(s.iterations()) * kArgs,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
const std::vector<double>& logArgs() {
  static const std::vector<double> v = seeded(1e-12, 1.0, 4, true);
  return v;
}
void BM_DetLog(benchmark::State& s) {
  unary(s, logArgs(), [](double x) { return syncarm::det::log(x); });
}
void BM_LibmLog(benchmark::State& s) {
  unary(s, logArgs(), [](double x) { return std::log(x); });
}

// Latency: each call's argument depends on the last result (as in the
// kinematic recursion), so calls cannot overlap.
template <class F>
void chained(benchmark::State& state, F f) {
  const std::vector<double>& args = angles();
  for (auto _ : state) {
    double s = 0.1;
    for (double a : args) s = f(a + s * 1e-30);
    benchmark::DoNotOptimize(s);
  }
  state.counters["ns_per_call"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(args.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void BM_DetSinChained(benchmark::State& s) {
  chained(s, [](double x) { return syncarm::det::sin(x); });
}
void BM_LibmSinChained(benchmark::State& s) {
  chained(s, [](double x) { return std::sin(x); });
}

BENCHMARK(BM_DetSin);
BENCHMARK(BM_LibmSin);
BENCHMARK(BM_DetCos);
BENCHMARK(BM_LibmCos);
BENCHMARK(BM_DetSinCos);
BENCHMARK(BM_LibmSinCos);
BENCHMARK(BM_DetAtan2);
BENCHMARK(BM_LibmAtan2);
BENCHMARK(BM_DetLog);
BENCHMARK(BM_LibmLog);
BENCHMARK(BM_DetSinChained);
BENCHMARK(BM_LibmSinChained);

}  // namespace

BENCHMARK_MAIN();
