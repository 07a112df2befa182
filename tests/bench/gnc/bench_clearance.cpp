// The clearance monitor's cost (issue 28 item 3): one full check, all 50
// pairs of the servicer (arm links and tool against the target body and
// panels, the base box and each other), after forward kinematics. Each check
// is timed on its own with steady_clock (10 000 checks; the clock's own cost,
// ~20-30 ns, is in the figures): counters median_us, p99_us, max_us.
// Figures only; nothing asserts on time (STYLE §13).
//   build/default/bin/bench_gnc --benchmark_filter=Clearance
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "fsw/gnc/clearance.hpp"
#include "fsw/model/algorithms.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "tests/bench/gnc/bench_servicer.hpp"

namespace {

using namespace syncarm;

constexpr int kChecks = 10000;

using bench::servicer;

/// The target's -z_T face `standOff` m beyond the EE tip, z_T along x_EE.
model::Transform facing(const model::RobotData& d, double standOff) {
  const Eigen::Vector3d z = d.oMee.R.col(0);
  model::Transform t;
  t.R = d.oMee.R * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  t.p = d.oMee.p + (standOff + 0.4) * z;
  return t;
}

/// One case: the kinematics and the target pose.
struct Case {
  model::RobotData data;
  model::Transform oMt;
};

/// Times `kChecks` checks over the cases, one by one, and sets the counters.
void timeChecks(benchmark::State& state, const std::vector<Case>& cases) {
  gnc::ClearanceMonitor mon;
  if (mon.configure(servicer().n, gnc::ClearanceGeometry{}) != gnc::Status::kOk) std::abort();
  std::vector<double> us(kChecks);
  gnc::ClearanceResult r;
  std::size_t k = 0;
  double sink = 0.0;
  for (auto _ : state) {
    const Case& c = cases[k % cases.size()];
    const auto t0 = std::chrono::steady_clock::now();
    const gnc::Status s = mon.check(servicer(), c.data, c.oMt, r);
    const auto t1 = std::chrono::steady_clock::now();
    if (s != gnc::Status::kOk) std::abort();
    sink += r.clearance;
    us[k % kChecks] = std::chrono::duration<double, std::micro>(t1 - t0).count();
    ++k;
  }
  benchmark::DoNotOptimize(sink);
  const std::size_t n = std::min<std::size_t>(k, kChecks);
  std::sort(us.begin(), us.begin() + static_cast<std::ptrdiff_t>(n));
  state.counters["median_us"] = us[n / 2];
  state.counters["p99_us"] = us[std::min(n - 1, n * 99 / 100)];
  state.counters["max_us"] = us[n - 1];
  state.counters["pairs"] = static_cast<double>(mon.pairCount());
}

/// Eq. 15's tent with the target's face 0.10 m beyond the EE (the capture
/// stand-off): the nominal case.
void BM_ClearanceCheckCapture(benchmark::State& state) {
  std::vector<Case> cases;
  model::Configuration q = model::Configuration::zero(servicer());
  const double deg = M_PI / 180.0;
  const double tent[7] = {0, 285, 0, 210, 0, 75, 0};
  for (int i = 0; i < 7; ++i) q.qm[i] = tent[i] * deg;
  cases.push_back({model::RobotData(servicer()), {}});
  model::forwardKinematics(servicer(), cases[0].data, q);
  cases[0].oMt = facing(cases[0].data, 0.10);
  timeChecks(state, cases);
}
BENCHMARK(BM_ClearanceCheckCapture)->Iterations(kChecks)->Unit(benchmark::kMicrosecond);

/// 256 random cases like the FCL test's: joint angles in +-pi, the target's
/// face 0-0.5 m beyond the EE, tilted up to 10 deg (pairs near and far, many
/// self contacts): the spread of the cost.
void BM_ClearanceCheckRandom(benchmark::State& state) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-M_PI, M_PI), s(0.0, 0.5), t(-0.17, 0.17);
  std::vector<Case> cases;
  for (int c = 0; c < 256; ++c) {
    model::Configuration q = model::Configuration::zero(servicer());
    for (int i = 0; i < 7; ++i) q.qm[i] = u(rng);
    cases.push_back({model::RobotData(servicer()), {}});
    model::forwardKinematics(servicer(), cases.back().data, q);
    model::Transform f = facing(cases.back().data, s(rng));
    f.R = f.R * Eigen::AngleAxisd(t(rng), Eigen::Vector3d::UnitX()).toRotationMatrix();
    cases.back().oMt = f;
  }
  timeChecks(state, cases);
}
BENCHMARK(BM_ClearanceCheckRandom)->Iterations(kChecks)->Unit(benchmark::kMicrosecond);

}  // namespace
