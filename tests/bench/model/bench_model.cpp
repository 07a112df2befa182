// Model algorithms on the servicer (7 joints + floating base = 13 DoF).
// Figures only; nothing here asserts on time (STYLE §13).
//   build/release/bin/bench_model --benchmark_repetitions=10 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include "fsw/model/algorithms.hpp"
#include "fsw/model/urdf_loader.hpp"

namespace {

using namespace syncarm::model;

/// The servicer and a fixed, random-looking state (same every run).
struct Fixture {
  RobotModel model;
  RobotModel generic;  ///< the same model with every joint kGeneric (the reference path)
  Configuration q;
  VectorU u, udot, tau;

  Fixture() {
    const LoadResult r = loadUrdfFile("sim/models/servicer.urdf", model);
    if (!r.ok()) {
      std::fprintf(stderr, "bench_model: %s (run from the repository root)\n", r.message.data());
      std::exit(1);
    }
    generic = model;
    specializeJoints(generic, false);
    std::mt19937_64 gen(42);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    q = Configuration::zero(model);
    q.q0 = Eigen::Quaterniond(U(gen), U(gen), U(gen), U(gen)).normalized();
    q.r0 << U(gen), U(gen), U(gen);
    for (int i = 0; i < model.n; ++i) q.qm[i] = 3 * U(gen);
    u = VectorU(model.dof());
    udot = VectorU(model.dof());
    tau = VectorU(model.dof());
    for (int i = 0; i < model.dof(); ++i) {
      u[i] = U(gen);
      udot[i] = U(gen);
      tau[i] = 10 * U(gen);
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

/// The specialized model, or (state arg 0) the reference path of the same
/// passes (specializeJoints(model, false)): before/after from the same run.
const RobotModel& modelFor(const benchmark::State& state, const Fixture& f) {
  return state.range(0) != 0 ? f.model : f.generic;
}

void BM_fk(benchmark::State& state) {
  const Fixture& f = fixture();
  const RobotModel& m = modelFor(state, f);
  RobotData d(m);
  for (auto _ : state) benchmark::DoNotOptimize(forwardKinematics(m, d, f.q));
}

void BM_jacobian(benchmark::State& state) {
  const Fixture& f = fixture();
  RobotData d(f.model);
  for (auto _ : state) benchmark::DoNotOptimize(eeJacobian(f.model, d, f.q));
}

void BM_crba(benchmark::State& state) {
  const Fixture& f = fixture();
  RobotData d(f.model);
  for (auto _ : state) benchmark::DoNotOptimize(crba(f.model, d, f.q));
}

void BM_rnea(benchmark::State& state) {
  const Fixture& f = fixture();
  const RobotModel& m = modelFor(state, f);
  RobotData d(m);
  for (auto _ : state) benchmark::DoNotOptimize(rnea(m, d, f.q, f.u, f.udot));
}

void BM_aba(benchmark::State& state) {
  const Fixture& f = fixture();
  const RobotModel& m = modelFor(state, f);
  RobotData d(m);
  for (auto _ : state) benchmark::DoNotOptimize(aba(m, d, f.q, f.u, f.tau));
}

void BM_coriolis_matrix(benchmark::State& state) {
  const Fixture& f = fixture();
  RobotData d(f.model);
  for (auto _ : state) benchmark::DoNotOptimize(coriolisMatrix(f.model, d, f.q, f.u));
}

}  // namespace

BENCHMARK(BM_fk)->ArgName("specialized")->Arg(0)->Arg(1);
BENCHMARK(BM_jacobian);
BENCHMARK(BM_crba);
BENCHMARK(BM_rnea)->ArgName("specialized")->Arg(0)->Arg(1);
BENCHMARK(BM_aba)->ArgName("specialized")->Arg(0)->Arg(1);
BENCHMARK(BM_coriolis_matrix);
BENCHMARK_MAIN();
