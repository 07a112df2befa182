#pragma once
// The flight core of syncarm-fsw: the executive on the lockstep clock, the
// GNC components, the table service and telemetry, wired on the flight rate
// table (fsw/exec/rate_group_table.hpp) with the configured guidance
// deadline D and overruns logged (lockstep on a ground host), in one thread.
// No DDS here: FlightTopology adds the edge; unit tests drive the core
// directly, playing the I/O thread. Big: give it static storage.
//
//   NavFrame (external input) --> ControlTask  (control group, every tick)
//                             --> GuidanceTask (guidance group, every 30 ticks;
//                                 DLS, or PolicyGuidance on the table service's slot)
//   GuidanceTask -- RateCommand (visible at release + D) --> ControlTask
//   ControlTask  -- ActuatorFrame --> (egress: CommandOutput)
//   ControlTask, GuidanceTask -- status --> TelemetryTask (telemetry group)
#include <array>
#include <cstdint>

#include "fsw/app/control_task.hpp"
#include "fsw/app/guidance_task.hpp"
#include "fsw/app/policy_guidance.hpp"
#include "fsw/app/table_events.hpp"
#include "fsw/app/telemetry_task.hpp"
#include "fsw/config/flight_keys.hpp"
#include "fsw/exec/event_log.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/lockstep_clock.hpp"
#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/gnc/singularity.hpp"
#include "fsw/io/joint_bus.hpp"
#include "fsw/tables/table_service.hpp"

namespace syncarm::app {

/// Everything the flight process is configured with (flight's own table).
struct FlightOptions {
  std::uint32_t domainId = 0;
  std::uint32_t runId = 1;
  bool policy = false;                       ///< guidance: the network (true) or DLS
  const model::RobotModel* model = nullptr;  ///< the controller's model (outlives the app)
  gnc::ControllerGains gains;
  gnc::ActuatorLimits limits;
  gnc::SuccessThresholds thresholds;
  double singularityThreshold = gnc::kDefaultSingularityThreshold;
  /// Ticks without fresh nav before HOLD.
  std::uint32_t staleLimit = config::defaultTicks(config::FlightKey::kNavStaleLimit);
  std::uint32_t guidanceDeadline = exec::kDefaultGuidanceDeadline;  ///< D, ticks (1..30)
  gnc::DlsParams dls;
  nn::TrustedKeys keys;
  const char* storePath = nullptr;            ///< last good image (persisted, loaded at boot)
  std::int64_t staleTimeoutNs = 250'000'000;  ///< lockstep: silence that counts as one missed tick
  io::JointBus* jointBus = nullptr;           ///< CAN (caller-owned); nullptr: DDS to the sim
  gnc::GuidanceLaw* lawOverride = nullptr;    ///< unit tests: a stub law instead of DLS / network
};

struct FlightCore {
  FlightCore() noexcept;
  /// Configures the table service (and boots it), the GNC components and the
  /// executive's wiring. Returns 0, or 2 with one line on stderr.
  int configure(const FlightOptions& o) noexcept;

  FlightOptions options;
  std::array<exec::RateGroupSpec, 4> table{};
  exec::EventLog log;
  exec::LockstepClock clock;
  exec::Executive exec;
  TableEventBridge tableEvents;
  tables::TableService tables;
  TableModelSource activeImage;
  gnc::DlsGuidance dls;
  PolicyGuidance policy;
  exec::Port<NavFrame> nav{"nav"};
  exec::Port<RateCommand> rates{"rates"};
  exec::Port<ActuatorFrame> actuators{"actuators"};
  exec::Port<ControlStatus> controlStatus{"control.status"};
  exec::Port<GuidanceStatus> guidanceStatus{"guidance.status"};
  exec::Port<syncarm_msg_Telemetry> telemetry{"telemetry"};
  ControlTask control;
  GuidanceTask guidance;
  TelemetryTask telemetryTask;

 private:
  int configureGnc(const FlightOptions& o) noexcept;
  bool wireExecutive() noexcept;
};

}  // namespace syncarm::app
