#pragma once
// What syncarm-fsw is configured with: the command line (fsw_cli.hpp) and
// the flight table (fsw/config) as fsw_main.cpp reads them. The topology
// (flight_topology.hpp) builds and connects its instances from these.
#include <cstdint>

#include "fsw/config/flight_config.hpp"
#include "fsw/exec/rate_group_table.hpp"
#include "fsw/exec/rt_thread.hpp"
#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/gnc/gnc_config.hpp"
#include "fsw/gnc/guidance.hpp"
#include "fsw/model/robot_model.hpp"
#include "fsw/nn/policy_image.hpp"

namespace syncarm::app {

/// The joint bus: DDS to the simulator (`can` false), or CANopen over a CAN
/// port the topology opens at init (docs/icd/can.md).
struct JointBusOptions {
  bool can = false;             ///< CAN (true) or DDS
  bool canUdp = true;           ///< CAN transport: CAN-over-UDP on 127.0.0.1 (true) or SocketCAN
  const char* canIf = "vcan0";  ///< SocketCAN interface
  std::uint16_t canLocalPort = 0, canRemotePort = 0;  ///< CAN-over-UDP ports
  std::int64_t tpdoWaitUs = 2'000'000;  ///< lockstep: the sim steps before the drives answer
  std::int64_t rxSpinUs = 0;  ///< CAN-over-UDP: a receive reads again this long before it blocks
};

/// Everything the flight process is configured with (flight's own table).
struct FlightOptions {
  std::uint32_t domainId = 0;
  std::uint32_t runId = 1;
  bool policy = false;                       ///< guidance: the network (true) or DLS
  const model::RobotModel* model = nullptr;  ///< the controller's model (outlives the app)
  /// The flight table (fsw/config/flight_keys.hpp): gains, limits, success
  /// thresholds, singularity threshold, nav stale limit, guidance deadline D.
  config::FlightConfig table;
  gnc::DlsParams dls;
  nn::TrustedKeys keys;
  const char* storePath = nullptr;            ///< last good image (persisted, loaded at boot)
  std::int64_t staleTimeoutNs = 250'000'000;  ///< lockstep: silence that counts as one missed tick
  std::int64_t ioSpinNs = 0;  ///< the I/O thread's DDS wait polls this long before blocking (0: none)
  /// Every thread of the process on this CPU (the I/O thread, the threads
  /// Cyclone creates after it, the executive's); exec::kAnyCpu: none pinned.
  int cpu = exec::kAnyCpu;
  JointBusOptions jointBus;                   ///< DDS (default) or CAN
  /// Unit tests: a stub law instead of DLS / the network; with `policy` and
  /// the table's rta_enabled, inside the guard in the network's place.
  gnc::GuidanceLaw* lawOverride = nullptr;
};

}  // namespace syncarm::app
