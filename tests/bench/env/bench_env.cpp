// The training env's cost (issue 14), before and after from the same run:
//   - ABA, one plant tick (RK4 = 4 ABA + the target) and one controller tick
//     (Eq. 8, one RNEA), each with the joints specialized to their axis
//     (/specialized, what every layer runs) and on the reference path
//     (/generic: specializeJoints(model, false), the code before issue 14);
//   - BatchEnv agent steps (30 ticks each) of n = 16 envs on 1, 2, ... threads
//     (up to the cores), the env-only throughput the trainer sees.
// Figures only; nothing asserts on time (STYLE §13). On a shared machine run
// it interleaved with repetitions and read the medians (and the "min" row):
//   build/default/bin/bench_env --benchmark_repetitions=9
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
// (one command line).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <thread>
#include <vector>

#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"
#include "sim/python/batch_env.hpp"

namespace {

using namespace syncarm;

constexpr const char* kConfig = SYNCARM_SOURCE_DIR "/sim/models/scenario.json";

const sim::ScenarioConfig& scenario() {
  static const sim::ScenarioConfig cfg = sim::loadScenarioConfig(kConfig);
  return cfg;
}

/// The nominal episode config, its model specialized (range(0) = 1) or not.
const sim::EpisodeConfig& episodeConfig(bool specialized) {
  static const sim::EpisodeConfig base = [] {
    model::RobotModel m;
    if (!model::loadUrdfFile(scenario().urdfPath.c_str(), m).ok()) std::abort();
    return sim::makeEpisodeConfig(scenario(), m, sim::Campaign::kNominal);
  }();
  static const sim::EpisodeConfig generic = [] {
    sim::EpisodeConfig ec = base;
    model::specializeJoints(ec.model, false);
    return ec;
  }();
  return specialized ? base : generic;
}

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

void BM_Aba(benchmark::State& state) {
  const sim::EpisodeConfig& ec = episodeConfig(state.range(0) != 0);
  sim::EpisodeRunner runner(ec);
  runner.reset(sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 1, 0));
  const sim::PlantState& x = runner.plantState();
  model::RobotData d(ec.model);
  model::VectorU u = x.u;
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> U(-0.1, 0.1);
  for (int i = 0; i < u.size(); ++i) u[i] += U(gen);  // not at rest
  const model::VectorU tau = model::VectorU::Constant(ec.model.dof(), 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(model::aba(ec.model, d, x.q, u, tau));
}
BENCHMARK(BM_Aba)->ArgName("specialized")->Arg(0)->Arg(1)->ComputeStatistics("min", minimum);

/// One plant tick: RK4 over 10 ms (4 ABA) and the target's rotation.
void BM_PlantTick(benchmark::State& state) {
  const sim::EpisodeConfig& ec = episodeConfig(state.range(0) != 0);
  sim::EpisodeRunner runner(ec);
  runner.reset(sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 1, 0));
  sim::Plant plant;
  plant.configure(ec.model, ec.targetInertia);
  plant.reset(runner.plantState());
  const model::VectorU tau = model::VectorU::Constant(ec.model.dof(), 0.1);
  for (auto _ : state) {
    plant.step(tau, ec.controlPeriod);
    benchmark::DoNotOptimize(plant.state().u(0));
  }
}
BENCHMARK(BM_PlantTick)->ArgName("specialized")->Arg(0)->Arg(1)->ComputeStatistics("min", minimum);

/// One Eq. 8 controller tick (one RNEA).
void BM_ControllerTick(benchmark::State& state) {
  const sim::EpisodeConfig& ec = episodeConfig(state.range(0) != 0);
  gnc::FeedbackLinearizationController ctrl;
  if (ctrl.configure(ec.model, ec.gains, ec.limits) != gnc::Status::kOk) std::abort();
  sim::EpisodeRunner runner(ec);
  runner.reset(sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 1, 0));
  const gnc::RobotState x = runner.measuredState();
  const gnc::BaseReference ref = runner.baseReference();
  gnc::ControlOutput out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ctrl.step(x, ref, x.q.qm.head<7>(), gnc::ArmVector::Zero(), out));
  }
}
BENCHMARK(BM_ControllerTick)->ArgName("specialized")->Arg(0)->Arg(1)->ComputeStatistics("min", minimum);

/// One agent step (30 ticks + sensing and reward) of one EpisodeRunner.
void BM_AgentStep(benchmark::State& state) {
  const sim::EpisodeConfig& ec = episodeConfig(state.range(0) != 0);
  sim::EpisodeRunner runner(ec);
  const sim::ScenarioSample s = sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 1, 0);
  runner.reset(s);
  const gnc::ArmVector cmd = gnc::ArmVector::Constant(0.01);
  for (auto _ : state) {
    if (runner.step(cmd).done) runner.reset(s);
    benchmark::DoNotOptimize(runner.hash());
  }
  state.counters["agent_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AgentStep)->ArgName("specialized")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", minimum);

/// BatchEnv::step of n = 16 envs on range(0) threads; wall time (the pool's
/// threads are not this thread's CPU time). Counter: agent steps per second.
void BM_BatchEnvStep(benchmark::State& state) {
  constexpr int kN = 16;
  const int threads = static_cast<int>(state.range(0));
  sim::BatchEnv env(kConfig, "nominal", kN, threads, 1);
  std::vector<float> obs(kN * sim::BatchEnv::kObs), fin(obs.size()), rew(kN);
  std::vector<float> act(kN * sim::BatchEnv::kAct);
  std::mt19937 gen(1);
  std::uniform_real_distribution<float> U(-1.0f, 1.0f);
  for (float& a : act) a = U(gen);
  bool te[kN], tr[kN];
  env.reset(1, obs.data());
  for (auto _ : state) env.step(act.data(), obs.data(), rew.data(), te, tr, fin.data());
  state.counters["agent_steps_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kN, benchmark::Counter::kIsRate);
  state.counters["per_thread"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kN / threads, benchmark::Counter::kIsRate);
}

void batchEnvThreads(benchmark::internal::Benchmark* b) {
  const int most = sim::BatchEnv::maxThreads(16);
  for (int t = 1; t <= most; t = t < 2 ? t + 1 : t * 2) b->Arg(t);
}
BENCHMARK(BM_BatchEnvStep)->ArgName("threads")->Apply(batchEnvThreads)->UseRealTime()
    ->Unit(benchmark::kMillisecond)->ComputeStatistics("min", minimum);

}  // namespace

BENCHMARK_MAIN();
