#pragma once
// The composition of syncarm-fsw, the SIL flight process (SPEC §7-§8), in
// the spirit of F Prime's topologies: the flight core (flight_core.hpp:
// executive, GNC components, table service, telemetry task) and the
// components at its DDS and joint-bus edge. Nothing here computes anything.
//
//   NavInput (NavState + joint bus) --NavFrame--> core --ActuatorFrame--> CommandOutput
//   TelecommandInput --> core.tables, core.exec (modes)
//   core.telemetry --> TelemetryOutput
// FlightLoop (flight_loop.hpp) is the I/O thread that drives it. Big: give
// it static storage.
#include "fsw/app/command_output.hpp"
#include "fsw/app/flight_core.hpp"
#include "fsw/app/nav_input.hpp"
#include "fsw/app/telecommand_input.hpp"
#include "fsw/app/telemetry_task.hpp"
#include "fsw/io/dds_joint_bus.hpp"

namespace syncarm::app {

struct FlightTopology {
  FlightTopology() noexcept;
  /// Configures the core, creates the DDS entities and starts the executive.
  /// Returns 0, or an exit code with one line on stderr (2 configuration, 3 DDS).
  int init(const FlightOptions& o) noexcept;

  FlightCore core;
  io::DdsDomain dds;
  io::Topics topics;
  io::DdsJointBus ddsBus;
  io::JointBus* bus = &ddsBus;
  NavInput navInput;
  CommandOutput commandOutput;
  TelemetryOutput telemetryOutput;
  TelecommandInput telecommands;

 private:
  bool prepareDds(const FlightOptions& o) noexcept;
};

}  // namespace syncarm::app
