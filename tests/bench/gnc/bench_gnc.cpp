// In-process closed-loop throughput (issue 3): agent steps per second on one
// core, one agent step = 0.3 s = 30 control ticks (Eq. 8 controller + RK4
// plant) plus sensing, reward and success monitor; with and without the DLS
// guidance. Also the pieces: one controller tick, one plant tick, one DLS step.
// Figures only; nothing asserts on time (STYLE §13).

#include <benchmark/benchmark.h>

#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"

namespace {

using namespace syncarm;

const sim::ScenarioConfig& scenario() {
  static const sim::ScenarioConfig cfg =
      sim::loadScenarioConfig(SYNCARM_SOURCE_DIR "/sim/models/scenario.json");
  return cfg;
}

const sim::EpisodeConfig& episodeConfig() {
  static const sim::EpisodeConfig ec = [] {
    model::RobotModel m;
    if (!model::loadUrdfFile(scenario().urdfPath.c_str(), m).ok()) std::abort();
    return sim::makeEpisodeConfig(scenario(), m, sim::Campaign::kNominal);
  }();
  return ec;
}

/// Agent steps with a constant joint-rate command (the training env's cost
/// without the policy); episodes restart when done.
void BM_AgentStep(benchmark::State& state) {
  sim::EpisodeRunner runner(episodeConfig());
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
BENCHMARK(BM_AgentStep)->Unit(benchmark::kMicrosecond);

/// Agent steps with the DLS guidance in the loop (the Monte Carlo cost).
void BM_AgentStepWithDls(benchmark::State& state) {
  sim::EpisodeRunner runner(episodeConfig());
  gnc::DlsGuidance dls;
  if (dls.configure(episodeConfig().model, gnc::DlsParams{}) != gnc::Status::kOk) std::abort();
  const sim::ScenarioSample s = sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 1, 0);
  const sim::StepRecord* rec = &runner.reset(s);
  gnc::ArmVector cmd;
  for (auto _ : state) {
    const gnc::GuidanceInput in{rec->observation, runner.measuredState(), runner.desiredEe(),
                                runner.measuredEe(), rec->t};
    if (dls.step(in, cmd) != gnc::Status::kOk) cmd.setZero();
    rec = &runner.step(cmd);
    if (rec->done) rec = &runner.reset(s);
  }
  state.counters["agent_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AgentStepWithDls)->Unit(benchmark::kMicrosecond);

// The Eq. 8 controller tick: tests/bench/env (BM_ControllerTick, generic and
// specialized joints side by side).

/// One plant tick (RK4, 4 ABA evaluations).
void BM_PlantTick(benchmark::State& state) {
  const sim::EpisodeConfig& ec = episodeConfig();
  sim::Plant plant;
  plant.configure(ec.model, ec.targetInertia);
  sim::EpisodeRunner runner(ec);
  runner.reset(sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 1, 0));
  plant.reset(runner.plantState());
  const model::VectorU tau = model::VectorU::Zero(ec.model.dof());
  for (auto _ : state) {
    plant.step(tau, 1e-5);
    benchmark::DoNotOptimize(plant.state().u(0));
  }
}
BENCHMARK(BM_PlantTick);

}  // namespace

BENCHMARK_MAIN();
