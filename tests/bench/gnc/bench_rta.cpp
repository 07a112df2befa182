// The run-time assurance guard's added cost per guidance step (issue 28 item
// 4): RtaGuidance::step over two laws that cost nothing (a constant
// command), so the figure is the guard's own: the input checks, the error
// growth, and one envelope check per command it checks (the prediction, the
// 6 x 7 Jacobian and sigma_min at the predicted configuration, the
// clearance monitor's target and base pairs). PRIMARY: one check; RECOVERY:
// two (the primary's good command, with the return margins, and the
// recovery's); the envelope check alone, too. Each step is timed on its own with
// steady_clock (10 000 steps; the clock's own ~20-30 ns is in the figures):
// counters median_us, p99_us, max_us. Figures only (STYLE §13).
//   build/default/bin/bench_gnc --benchmark_filter=Rta
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "fsw/core/units.hpp"
#include "fsw/gnc/closed_loop.hpp"
#include "fsw/gnc/rta_guidance.hpp"
#include "fsw/model/algorithms.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "tests/bench/gnc/bench_servicer.hpp"

namespace {

using namespace syncarm;

constexpr int kSteps = 10000;

using bench::servicer;

/// A law that always commands the same rates (costs nothing).
class Constant final : public gnc::GuidanceLaw {
 public:
  explicit Constant(const gnc::ArmVector& c) : m_c(c) {}
  gnc::Status step(const gnc::GuidanceInput&, gnc::ArmVector& cmd) override {
    cmd = m_c;
    return gnc::Status::kOk;
  }

 private:
  gnc::ArmVector m_c;
};

/// A law commanding NaN at its first step after reset() (the guard switches
/// to RECOVERY), then good rates (a full check each step, with the return
/// margins; the dwell keeps the guard in RECOVERY).
class FirstBad final : public gnc::GuidanceLaw {
 public:
  void reset() override { m_steps = 0; }
  gnc::Status step(const gnc::GuidanceInput&, gnc::ArmVector& cmd) override {
    cmd = gnc::ArmVector::Constant(m_steps++ == 0 ? NAN : 0.5 * core::kRadPerDeg);
    return gnc::Status::kOk;
  }

 private:
  int m_steps = 0;
};

/// Eq. 15's tent, base 5 m from the target spinning at 2 deg/s, the EE
/// `gap` m from the face (the capture region).
struct Scene {
  gnc::RobotState x;
  gnc::EeState desired;
  model::TargetState target;
  gnc::Sensing s;
};

Scene scene(double gap) {
  Scene c;
  c.x.q = model::Configuration::zero(servicer());
  c.x.q.q0 = Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()));
  const double tent[7] = {0, 285, 0, 210, 0, 75, 0};
  for (int i = 0; i < 7; ++i) c.x.q.qm[i] = tent[i] * core::kRadPerDeg;
  c.x.u = model::VectorU::Zero(gnc::kDof);
  c.x.u(0) = 2.0 * core::kRadPerDeg;
  c.target.w = Eigen::Vector3d(0.0, 0.0, 2.0 * core::kRadPerDeg);
  model::RobotData d(servicer());
  c.x.q.r0 = Eigen::Vector3d(0.0, 0.0, -5.0);
  const double z = model::forwardKinematics(servicer(), d, c.x.q).p.z();
  c.x.q.r0.z() += (-0.4 - gap) - z;
  const model::Transform& ee = model::forwardKinematics(servicer(), d, c.x.q);
  c.desired.R = ee.R;
  c.desired.p = ee.p;
  c.s = gnc::sense(servicer(), d, c.x, c.desired);
  return c;
}

void report(benchmark::State& state, std::vector<double>& us, std::size_t n) {
  std::sort(us.begin(), us.begin() + static_cast<std::ptrdiff_t>(n));
  state.counters["median_us"] = us[n / 2];
  state.counters["p99_us"] = us[std::min(n - 1, n * 99 / 100)];
  state.counters["max_us"] = us[n - 1];
}

/// Times kSteps guard steps; `recovering` puts the guard in RECOVERY first
/// (a NaN primary command) and keeps it there (a dwell longer than the run).
/// gap: the EE's distance to the face (5 mm: below the recovery's floor, so
/// every step checks the zero command too, the guard's longest step).
void timeSteps(benchmark::State& state, bool recovering, double gap = 0.20) {
  const Scene c = scene(gap);
  Constant good(gnc::ArmVector::Constant(0.5 * core::kRadPerDeg));
  FirstBad firstBad;
  Constant recovery(gnc::ArmVector::Zero());
  gnc::RtaGuidance rta(recovering ? static_cast<gnc::GuidanceLaw&>(firstBad) : good, recovery);
  gnc::RtaSetup setup;
  setup.params.enabled = true;
  setup.params.dwellSteps = 1000;
  if (rta.configure(servicer(), setup) != gnc::Status::kOk) std::abort();
  std::vector<double> us(kSteps);
  gnc::ArmVector cmd;
  std::size_t k = 0;
  double sink = 0.0;
  for (auto _ : state) {
    if (k % 500 == 0) {  // the dwell never ends inside a run; the switching step is not timed
      rta.reset();
      if (gnc::guide(rta, c.s, c.x, c.desired, c.target, 0.0, cmd) != gnc::Status::kOk)
        std::abort();
    }
    const auto t0 = std::chrono::steady_clock::now();
    const gnc::Status s = gnc::guide(rta, c.s, c.x, c.desired, c.target, 0.0, cmd);
    const auto t1 = std::chrono::steady_clock::now();
    if (s != gnc::Status::kOk) std::abort();
    if (rta.mode() != (recovering ? gnc::RtaMode::kRecovery : gnc::RtaMode::kPrimary)) std::abort();
    if (gap < gnc::RtaParams{}.recoveryClearance && !rta.report().stopAsked) std::abort();
    sink += cmd(1) + rta.report().primary.clearance;
    us[k % kSteps] = std::chrono::duration<double, std::micro>(t1 - t0).count();
    ++k;
  }
  benchmark::DoNotOptimize(sink);
  report(state, us, std::min<std::size_t>(k, kSteps));
}

void BM_RtaStepPrimary(benchmark::State& state) {
  timeSteps(state, false);
}
BENCHMARK(BM_RtaStepPrimary)->Iterations(kSteps)->Unit(benchmark::kMicrosecond);

void BM_RtaStepRecovery(benchmark::State& state) {
  timeSteps(state, true);
}
BENCHMARK(BM_RtaStepRecovery)->Iterations(kSteps)->Unit(benchmark::kMicrosecond);

void BM_RtaStepRecoveryBelowItsFloor(benchmark::State& state) {
  timeSteps(state, true, 0.005);
}
BENCHMARK(BM_RtaStepRecoveryBelowItsFloor)->Iterations(kSteps)->Unit(benchmark::kMicrosecond);

/// One envelope check (prediction, Jacobian, sigma_min, monitor, limits).
void BM_RtaEnvelopeCheck(benchmark::State& state) {
  const Scene c = scene(0.20);
  gnc::RtaEnvelope env;
  if (env.configure(servicer(), gnc::RtaSetup{}) != gnc::Status::kOk) std::abort();
  std::vector<double> us(kSteps);
  const gnc::ArmVector cmd = gnc::ArmVector::Constant(0.5 * core::kRadPerDeg);
  gnc::RtaMargins m;
  std::size_t k = 0;
  double sink = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint32_t fired = env.check(c.x, c.target, cmd, gnc::RtaExtra{}, m);
    const auto t1 = std::chrono::steady_clock::now();
    sink += m.clearance + fired;
    us[k % kSteps] = std::chrono::duration<double, std::micro>(t1 - t0).count();
    ++k;
  }
  benchmark::DoNotOptimize(sink);
  report(state, us, std::min<std::size_t>(k, kSteps));
}
BENCHMARK(BM_RtaEnvelopeCheck)->Iterations(kSteps)->Unit(benchmark::kMicrosecond);

}  // namespace
