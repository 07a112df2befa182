#pragma once
// The full in-process mission through the executive (issue 4 item 5): the
// control and guidance tasks on the flight rate groups, the plant (sim/plant)
// stepped by the lockstep clock's thread. Per tick k:
//   sim: nav(k) -> external input port; clock.release(k);
//        waitForJob(control); plant RK4 over [k, k+1) with the torque of tick k;
//   every 30 ticks the sim side senses (EE errors, success monitor,
//   singularity) and hashes the state exactly as sim/mc's EpisodeRunner does.
// LET: guidance released at 30n sees nav(30n); control uses its command from
// tick 30n + 30 on. One mission per object: construct, configure, start,
// runSteps (repeatable), finish.

#include <cstdint>
#include <memory>

#include "fsw/app/control_task.hpp"
#include "fsw/app/guidance_task.hpp"
#include "fsw/app/mission_ports.hpp"
#include "fsw/exec/event_log.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/lockstep_clock.hpp"
#include "fsw/gnc/success_monitor.hpp"
#include "sim/mc/episode.hpp"
#include "sim/plant/plant.hpp"

namespace syncarm::app {

/// What a mission produced.
struct MissionResult {
  int steps = 0;            ///< agent steps run
  std::uint64_t ticks = 0;  ///< executive ticks processed
  std::uint64_t hash = 0;   ///< FNV-1a of the plant state after every step (EpisodeRunner's)
  bool terminatedSingular = false;
  double minSigma = 1e300;
  gnc::SuccessReport success;
  gnc::SaturationCounters saturation;
  exec::Mode finalMode = exec::Mode::kStandby;
};

/// The lockstep mission. Large: allocate it (before start()).
class LockstepMission {
 public:
  /// `config` and `law` are kept by reference. Init time.
  LockstepMission(const sim::EpisodeConfig& config, gnc::GuidanceLaw& law);
  ~LockstepMission();

  /// Configures the executive and the tasks. Returns kOk or the first failing status.
  exec::Status configure(exec::Threading threading);
  /// Resets the plant to `sample`'s initial state, commands SYNC, starts the
  /// executive. Nothing allocates after it. Returns kOk or the executive's status.
  exec::Status start(const sim::ScenarioSample& sample);
  /// Runs up to `steps` agent steps (stops early at the episode's end or a
  /// singular configuration). Caller thread = the lockstep clock. No heap.
  void runSteps(int steps);
  /// Stops the executive; returns the result.
  MissionResult finish();

  /// Commands a mode (applied at the next tick; SPEC §7). Any thread. Returns kOk.
  exec::Status commandMode(exec::Mode m) { return m_exec.commandMode(m); }
  /// The event log (every component's events). Any thread.
  exec::EventLog& events() { return m_log; }
  /// The executive (health, mode). Between ticks / after finish().
  const exec::Executive& executive() const { return m_exec; }
  /// Current plant state. Between ticks.
  const sim::PlantState& plantState() const { return m_plant.state(); }

 private:
  void tick();
  void senseStep();

  const sim::EpisodeConfig& m_config;
  gnc::GuidanceLaw& m_law;
  exec::EventLog m_log;
  exec::LockstepClock m_clock{m_log};
  exec::Executive m_exec{m_log};
  exec::Port<NavSample> m_nav{"nav"};
  exec::Port<RateCommand> m_rates{"rates"};
  exec::Port<TorqueCommand> m_torque{"torque"};
  ControlTask m_control{m_nav, m_rates, m_torque, m_log};
  GuidanceTask m_guidance{m_nav, m_rates, m_log};
  sim::Plant m_plant;
  std::unique_ptr<model::RobotData> m_data;  ///< sim-side sensing workspace
  gnc::SuccessMonitor m_monitor;
  sim::ScenarioSample m_sample;
  model::VectorU m_tau;
  MissionResult m_result;
  std::uint64_t m_tick = 0;
  bool m_done = false;
};

}  // namespace syncarm::app
