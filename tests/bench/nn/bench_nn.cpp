// bench_nn: latency of one policy evaluation (batch 1) of the default
// network 32-300-300-300-14, reported beside, in the same run:
//   ComputedBound  roofline from this CPU's measured FMA rate and read
//                  bandwidth at the engine's weight working-set size
//   StreamRead     one plain read of the engine's weights per call, timed
//                  as FlightEngine is (the bound under the same load)
//   EigenNaive     dynamic-size Eigen (MatrixXf/VectorXf, all 14 outputs)
//   PyTorch*       torch_mlp.py on /usr/bin/python3, torch.set_num_threads(1)
// The bound and PyTorch rows use manual time: their "Time" is the figure.
// FlightEngine and EigenNaive also report p50_us / min_us of single calls.
// Run: build/<preset>/bin/bench_nn [--benchmark_min_time=0.5]
#include <benchmark/benchmark.h>
#include <sodium.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "fsw/nn/mlp.hpp"
#include "tests/bench/nn/roofline.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace {

using namespace syncarm;

struct Fixture {
  image::PolicySpec spec = test::defaultSpec(42);
  std::unique_ptr<nn::MlpModel> model = std::make_unique<nn::MlpModel>();
  std::vector<std::array<float, nn::kObsDim>> obs;
  std::vector<std::uint8_t> image;
  double fmas = 0, bytes = 0;  // per evaluation, as the engine executes it
  Fixture() {
    if (sodium_init() < 0) std::abort();
    image = test::signedImage(spec);
    nn::ImageLayout l;
    if (nn::verifyImage(image.data(), image.size(), test::trustedKeys(), l) !=
        nn::ImageStatus::kOk) {
      std::abort();
    }
    nn::loadModel(image.data(), l, *model);
    std::mt19937 rng(1);
    for (int i = 0; i < 64; ++i) obs.push_back(test::randomObservation(rng));
    for (std::size_t i = 0; i < model->layerCount; ++i) {
      const nn::PackedLayer& p = model->layers[i];
      fmas += double(p.in) * p.outPadded;
      bytes += 4.0 * (double(p.in) + 1) * p.outPadded;
    }
  }
};

// Per-call wall times inside a benchmark loop: on a shared 2-core machine the
// mean is inflated by preemption; the median and minimum of single calls
// show the uncontended latency.
class CallTimes {
 public:
  CallTimes() { m_t.reserve(1 << 22); }
  template <class F>
  void time(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    if (m_t.size() < m_t.capacity())
      m_t.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  void report(benchmark::State& state) {
    if (m_t.empty()) return;
    std::sort(m_t.begin(), m_t.end());
    state.counters["p50_us"] = m_t[m_t.size() / 2];
    state.counters["min_us"] = m_t.front();
  }

 private:
  std::vector<double> m_t;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void FlightEngine(benchmark::State& state) {
  Fixture& f = fixture();
  nn::MlpData data;
  std::array<float, nn::kActionDim> a{};
  std::size_t i = 0;
  CallTimes times;
  for (auto _ : state) {
    times.time([&] {
      (void)nn::evaluate(*f.model, data, f.obs[i++ & 63], a);  // status checked in the tests
      benchmark::DoNotOptimize(a);
    });
  }
  times.report(state);
  state.counters["GFLOP/s"] = benchmark::Counter(
      2 * f.fmas, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
}

// The memory side of ComputedBound, but measured as FlightEngine is (CPU
// time of single calls in a loop, on the same load): one pass over the
// packed weights, the same bytes the engine streams per evaluation.
void StreamRead(benchmark::State& state) {
  Fixture& f = fixture();
  const std::size_t n = static_cast<std::size_t>(f.bytes) / 4 / 128 * 128;
  CallTimes times;
  for (auto _ : state) {
    times.time([&] {
      const float s = bench::readOnce(f.model->params.data(), n);
      benchmark::DoNotOptimize(s);
    });
  }
  times.report(state);
}

// Not real-time: what a commit costs (CRC + Ed25519 over the image, then packing).
void VerifyImage(benchmark::State& state) {
  Fixture& f = fixture();
  nn::ImageLayout l;
  for (auto _ : state) {
    if (nn::verifyImage(f.image.data(), f.image.size(), test::trustedKeys(), l) !=
        nn::ImageStatus::kOk) {
      state.SkipWithError("image rejected");
      return;
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * f.image.size()));
}

void LoadModel(benchmark::State& state) {
  Fixture& f = fixture();
  nn::ImageLayout l;
  if (nn::parseLayout(f.image.data(), f.image.size(), l) != nn::ImageStatus::kOk) std::abort();
  auto m = std::make_unique<nn::MlpModel>();
  for (auto _ : state) {
    nn::loadModel(f.image.data(), l, *m);
    benchmark::DoNotOptimize(m->params.data());
  }
}

struct EigenMlp {
  std::vector<Eigen::MatrixXf> w;
  std::vector<Eigen::VectorXf> b;
  Eigen::VectorXf off, scale;
  float actionScale = 0;
  explicit EigenMlp(const image::PolicySpec& s) {
    off = Eigen::Map<const Eigen::VectorXf>(s.obsOffset.data(), s.dims[0]);
    scale = Eigen::Map<const Eigen::VectorXf>(s.obsScale.data(), s.dims[0]);
    std::size_t at = 0;
    for (std::size_t l = 0; l + 1 < s.dims.size(); ++l) {
      const int in = s.dims[l], out = s.dims[l + 1];
      w.push_back(
          Eigen::Map<const Eigen::Matrix<float, -1, -1, Eigen::RowMajor>>(&s.params[at], out, in));
      b.push_back(Eigen::Map<const Eigen::VectorXf>(&s.params[at + out * in], out));
      at += out * in + out;
    }
    actionScale = s.actionScale;
  }
  Eigen::VectorXf operator()(const Eigen::VectorXf& obs) const {
    Eigen::VectorXf h = (obs - off).cwiseProduct(scale);
    for (std::size_t l = 0; l < w.size(); ++l) {
      h = w[l] * h + b[l];
      if (l + 1 < w.size()) h = h.array().tanh();
    }
    return h.head(nn::kActionDim).cwiseMax(-1.0f).cwiseMin(1.0f) * actionScale;
  }
};

void EigenNaive(benchmark::State& state) {
  Fixture& f = fixture();
  const EigenMlp mlp(f.spec);
  std::vector<Eigen::VectorXf> obs;
  for (const auto& o : f.obs)
    obs.emplace_back(Eigen::Map<const Eigen::VectorXf>(o.data(), nn::kObsDim));
  std::size_t i = 0;
  CallTimes times;
  for (auto _ : state) {
    times.time([&] {
      Eigen::VectorXf a = mlp(obs[i++ & 63]);
      benchmark::DoNotOptimize(a.data());
    });
  }
  times.report(state);
}

void ComputedBound(benchmark::State& state) {
  Fixture& f = fixture();
  static const double fmaRate = bench::measureFmaRate();
  static const double bandwidth = bench::measureReadBandwidth(static_cast<std::size_t>(f.bytes));
  const double tCompute = f.fmas / fmaRate, tMemory = f.bytes / bandwidth;
  for (auto _ : state) state.SetIterationTime(std::max(tCompute, tMemory));
  state.counters["FMA_G/s"] = fmaRate * 1e-9;
  state.counters["BW_GB/s"] = bandwidth * 1e-9;
  state.counters["t_fma_us"] = tCompute * 1e6;
  state.counters["t_mem_us"] = tMemory * 1e6;
  state.counters["MFMA"] = f.fmas * 1e-6;
  state.counters["KB"] = f.bytes / 1024;
}

// torch_mlp.py prints "eager <median> <min>" and "jit <median> <min>" (us per call).
double torchMicros(const char* mode, bool best = false) {
  static std::string out = [] {
    std::string cmd = std::string("/usr/bin/python3 ") + SYNCARM_TORCH_SCRIPT + " 2>&1";
    std::string s;
    if (FILE* p = ::popen(cmd.c_str(), "r")) {
      char buf[256];
      while (std::fgets(buf, sizeof buf, p) != nullptr) s += buf;
      ::pclose(p);
    }
    return s;
  }();
  const std::size_t at = out.find(std::string(mode) + " ");
  if (at == std::string::npos) return -1.0;
  char* end = nullptr;
  const double median = std::strtod(out.c_str() + at + std::string(mode).size() + 1, &end);
  return best ? std::strtod(end, nullptr) : median;
}

void PyTorch(benchmark::State& state, const char* mode) {
  const double us = torchMicros(mode);
  if (us <= 0) {
    state.SkipWithError(
        "torch_mlp.py failed (python3-torch installed? toolchain/bootstrap --python)");
    return;
  }
  for (auto _ : state) state.SetIterationTime(us * 1e-6);
  state.counters["min_us"] = torchMicros(mode, true);
}

}  // namespace

BENCHMARK(FlightEngine)->Unit(benchmark::kMicrosecond);
BENCHMARK(ComputedBound)->UseManualTime()->Iterations(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(StreamRead)->Unit(benchmark::kMicrosecond);
BENCHMARK(EigenNaive)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(PyTorch, eager, "eager")
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(PyTorch, jit, "jit")
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(VerifyImage)->Unit(benchmark::kMillisecond);
BENCHMARK(LoadModel)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
