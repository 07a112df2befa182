#pragma once
// The topology of syncarm-fsw, the SIL flight process (SPEC §7-§8), in the
// spirit of F Prime's topologies: every instance of the process is declared
// here, and every connection between them is made in flight_topology.cpp,
// nowhere else. The components know only their own ports. Nothing here
// computes anything. Big (~4 MB of slots, ports, health): static storage.
//
// FlightCore, the executive side (no DDS: the unit tests drive it, playing
// the I/O thread), on withPolicy(flightRateGroups(D), kLog), one thread:
//   nav (external input) --> ControlTask  (control group, every tick)
//                        --> GuidanceTask (guidance group, 30n; DLS, or
//                            PolicyGuidance on the table service's active slot,
//                            inside RtaGuidance (DLS the recovery) with rta_enabled)
//   GuidanceTask -- rates: RateCommand (visible at release + D) --> ControlTask
//   ControlTask  -- actuators: ActuatorFrame --> (lockstep egress)
//   ControlTask, GuidanceTask -- *.status, executive health --> TelemetryTask
// FlightTopology, the core plus its edge:
//   NavInput (NavState + joint bus) --> CoreLink --> nav
//   actuators, telemetry --> CoreLink --> FlightLoop --> CommandOutput, TelemetryOutput
//   TelecommandInput --> tableService, executive (modes)
//   joint bus: DdsJointBus, or CanJointBus over a CANopen Master on a
//   UdpCanPort / SocketCanPort (JointBusOptions)
// FlightLoop (flight_loop.hpp), the I/O thread, reaches the core only
// through CoreLink's port (core_port.hpp).
#include <array>
#include <cstdint>
#include <optional>

#include "fsw/app/command_output.hpp"
#include "fsw/app/control_task.hpp"
#include "fsw/app/core_link.hpp"
#include "fsw/app/flight_loop.hpp"
#include "fsw/app/flight_options.hpp"
#include "fsw/app/gnc_wiring.hpp"
#include "fsw/app/guidance_task.hpp"
#include "fsw/app/nav_input.hpp"
#include "fsw/app/table_events.hpp"
#include "fsw/app/table_model_source.hpp"
#include "fsw/app/telecommand_input.hpp"
#include "fsw/app/telemetry_task.hpp"
#include "fsw/can/socketcan_port.hpp"
#include "fsw/can/udp_port.hpp"
#include "fsw/canopen/can_joint_bus.hpp"
#include "fsw/exec/event_log.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/lockstep_clock.hpp"
#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/gnc/rta_guidance.hpp"
#include "fsw/io/dds_joint_bus.hpp"
#include "fsw/tables/table_service.hpp"

namespace syncarm::app {

/// The executive side of syncarm-fsw: its instances and, in configure(),
/// their connections (rate groups, inputs, outputs).
struct FlightCore {
  FlightCore() noexcept;
  /// Configures the table service (and boots it) and the GNC components and
  /// connects the rate groups. Returns 0, or 2 with one line on stderr.
  int configure(const FlightOptions& o) noexcept;

  FlightOptions options;
  std::array<exec::RateGroupSpec, 4> rateGroups{};  ///< withPolicy(flightRateGroups(D), kLog)
  exec::EventLog eventLog;                          ///< every component's events
  exec::LockstepClock lockstepClock;                ///< ticks released by the I/O thread
  exec::Executive executive;
  TableEventBridge tableEvents;  ///< table-service events into the event log
  tables::TableService tableService;
  TableModelSource activeImage;  ///< the table service's active slot, for the network
  gnc::DlsGuidance dlsLaw;
  gnc::PolicyGuidance policyLaw;
  /// The policy inside the run-time assurance guard, DLS the recovery: the
  /// law when the flight table's rta_enabled is 1 (else the policy alone).
  /// Built at configure (its primary: the network, or a test's lawOverride).
  std::optional<gnc::RtaGuidance> rtaLaw;
  exec::Port<NavFrame> nav{"nav"};
  exec::Port<RateCommand> rates{"rates"};
  exec::Port<ActuatorFrame> actuators{"actuators"};
  exec::Port<ControlStatus> controlStatus{"control.status"};
  exec::Port<GuidanceStatus> guidanceStatus{"guidance.status"};
  exec::Port<syncarm_msg_Telemetry> telemetry{"telemetry"};
  ControlTask controlTask;
  GuidanceTask guidanceTask;
  TelemetryTask telemetryTask;

 private:
  int configureGnc(const FlightOptions& o) noexcept;
  exec::Status connectRateGroups(int cpu) noexcept;
};

/// syncarm-fsw: the core, its DDS and joint-bus edge, the core's link to the
/// I/O thread and the I/O thread itself.
struct FlightTopology {
  FlightTopology() noexcept;
  /// Opens the joint bus (CAN), configures the core, creates the DDS
  /// entities and starts the executive. Returns 0, or an exit code with one
  /// line on stderr (2 configuration, 3 CAN or DDS).
  int init(const FlightOptions& o) noexcept;
  /// The I/O thread (FlightLoop::run) on this thread. After init(). Returns its exit code.
  int run() noexcept;

  FlightCore core;
  io::DdsDomain dds;
  io::Topics topics;
  io::DdsJointBus ddsJointBus;                      ///< --joint-bus dds: JointState / JointTorques
  can::UdpCanPort canUdp;                           ///< --joint-bus can, CAN-over-UDP
  can::SocketCanPort canSocket;                     ///< --joint-bus can, SocketCAN
  std::optional<canopen::Master> canMaster;         ///< on the CAN port opened (init)
  std::optional<canopen::CanJointBus> canJointBus;  ///< over canMaster (init)
  io::JointBus* jointBus = &ddsJointBus;            ///< the one in use (init)
  NavInput navInput;
  CommandOutput commandOutput;
  TelemetryOutput telemetryOutput;
  TelecommandInput telecommandInput;
  CoreLink coreLink;
  FlightLoop loop;

 private:
  int openCanBus(const JointBusOptions& b) noexcept;
  bool connectEdge(const FlightOptions& o) noexcept;
  bool reserveWhcNodes(std::uint32_t runId) noexcept;
};

}  // namespace syncarm::app
