#include "fsw/app/lockstep_mission.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "fsw/core/assert.hpp"
#include "fsw/gnc/singularity.hpp"
#include "sim/plant/state_hash.hpp"

namespace syncarm::app {
namespace {

constexpr std::int64_t kJobWaitNs = 5'000'000'000;  // a control job never takes this long

/// The flight table's divisors, offsets, priorities and budgets with overruns
/// counted and logged only (kLog), as in the SIL: on a shared ground host a
/// budget overrun is the host's, not the flight computer's, and a HOLD on it
/// would make a lockstep mission's result depend on the machine's load.
constexpr std::array<exec::RateGroupSpec, 4> kLockstepRateGroups{{
    {"control", 1, 0, 80, 2'000, exec::OverrunPolicy::kLog},
    {"guidance", 30, 0, 60, 20'000, exec::OverrunPolicy::kLog},
    {"health", 10, 3, 70, 1'000, exec::OverrunPolicy::kLog},
    {"telemetry", 100, 7, 50, 5'000, exec::OverrunPolicy::kLog},
}};
static_assert(exec::isValidTable(kLockstepRateGroups));

}  // namespace

LockstepMission::LockstepMission(const sim::EpisodeConfig& config, gnc::GuidanceLaw& law)
    : m_config(config), m_law(law) {}

LockstepMission::~LockstepMission() = default;

exec::Status LockstepMission::configure(exec::Threading threading) {
  exec::ExecConfig cfg;
  cfg.table = kLockstepRateGroups;
  cfg.threading = threading;
  const double dt = m_config.controlPeriod;
  SYNCARM_ASSERT(m_config.ticksPerStep ==
                 static_cast<int>(exec::kFlightRateGroups[exec::kGuidance].divisor));
  if (m_control.configure(m_config.model, m_config.gains, m_config.limits, dt) !=
      gnc::Status::kOk) {
    return exec::Status::kBadConfig;
  }
  m_guidance.configure(m_config.model, m_law, dt);
  m_plant.configure(m_config.model, m_config.targetInertia, m_config.plantSubsteps);
  m_data = std::make_unique<model::RobotData>(m_config.model);
  if (m_monitor.configure(m_config.thresholds, dt * m_config.ticksPerStep) != gnc::Status::kOk) {
    return exec::Status::kBadConfig;
  }
  m_tau = model::VectorU::Zero(kDof);
  const exec::Status all[] = {
      m_exec.configure(cfg, m_clock),
      m_exec.addExternalInput(m_nav),
      m_exec.addTask(exec::kControl, m_control),
      m_exec.addInput(exec::kControl, m_control.navIn),
      m_exec.addInput(exec::kControl, m_control.ratesIn),
      m_exec.addOutput(exec::kControl, m_torque),
      m_exec.addTask(exec::kGuidance, m_guidance),
      m_exec.addInput(exec::kGuidance, m_guidance.navIn),
      m_exec.addOutput(exec::kGuidance, m_rates),
  };
  for (exec::Status s : all) {
    if (s != exec::Status::kOk) return s;
  }
  return exec::Status::kOk;
}

exec::Status LockstepMission::start(const sim::ScenarioSample& sample) {
  m_sample = sample;
  // The initial state exactly as the reference runner builds it.
  sim::EpisodeRunner init(m_config);
  (void)init.reset(sample);  // the record is not needed, only the state
  m_plant.configure(m_config.model, m_config.targetInertia, m_config.plantSubsteps);
  if (m_config.mismatch)
    sim::perturbInertias(m_plant.model(), sample.massFactor, sample.inertiaFactor);
  m_plant.reset(init.plantState());
  m_monitor.reset();
  m_result = MissionResult{};
  m_result.hash = sim::kStateHashSeed;
  m_tick = 0;
  m_done = false;
  senseStep();  // sigma_min of the initial state, as the runner's reset does
  m_result.steps = 0;
  const exec::Status s = m_exec.start();
  if (s != exec::Status::kOk) return s;
  return m_exec.commandMode(exec::Mode::kSync);  // applied at tick 0
}

void LockstepMission::tick() {
  const sim::PlantState& s = m_plant.state();
  m_nav.write(toNav(gnc::RobotState{s.q, s.u}, sim::desiredEeState(m_sample, s.target)));
  SYNCARM_ASSERT(m_clock.release(m_tick) == exec::Status::kOk);  // our own clock, in sequence
  SYNCARM_ASSERT(m_exec.waitForJob(exec::kControl, kJobWaitNs) == exec::Status::kOk);
  const TorqueCommand& t = m_torque.pending();
  for (int i = 0; i < kDof; ++i) m_tau(i) = t.tau[i];
  m_plant.step(m_tau, m_config.controlPeriod);
  ++m_tick;
}

void LockstepMission::senseStep() {
  const sim::PlantState& s = m_plant.state();
  const gnc::RobotState x{s.q, s.u};
  const gnc::EeState measured = gnc::measureEe(m_config.model, *m_data, x);
  const gnc::EeState desired = sim::desiredEeState(m_sample, s.target);
  const double sigma = gnc::sigmaMin(gnc::armJacobian(m_data->Jee));
  m_result.minSigma = std::min(m_result.minSigma, sigma);
  if (m_tick == 0) return;  // reset: no monitor sample, no hash
  const gnc::EeErrors e = gnc::eeErrors(s.q.q0, measured, desired);
  (void)m_monitor.update(static_cast<double>(m_tick) * m_config.controlPeriod,
                         e);  // report() keeps it
  ++m_result.steps;
  m_result.terminatedSingular = sigma < m_config.singularityThreshold;
  m_done = m_result.steps >= m_config.stepsPerEpisode || m_result.terminatedSingular;
  sim::hashState(m_result.hash, s);
}

void LockstepMission::runSteps(int steps) {
  for (int n = 0; n < steps && !m_done; ++n) {
    for (int j = 0; j < m_config.ticksPerStep; ++j) tick();
    senseStep();
  }
}

MissionResult LockstepMission::finish() {
  (void)m_exec.stop();  // kWrongState only if never started: nothing to stop
  m_result.ticks = m_exec.ticks();
  m_result.success = m_monitor.report();
  m_result.saturation = m_control.counters();
  m_result.finalMode = m_exec.mode();
  return m_result;
}

}  // namespace syncarm::app
