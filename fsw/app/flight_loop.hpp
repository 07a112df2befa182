#pragma once
// The I/O thread of syncarm-fsw: the lockstep driver of the executive.
// Each pass: wait on the DDS waitset; execute telecommands; take nav and
// joint samples; then one of
//   - a new (episode, tick) pair: release the next executive tick on it,
//     send the control job's commands;
//   - the nav of the tick already answered again (our reply was lost): send
//     the same commands again;
//   - no fresh tick for staleTimeoutNs during an episode (silence, or only
//     resends of the tick answered: the sim lacks another reply, e.g. of a
//     dead CAN bridge): report a nav timeout (a tick on stale data: control
//     counts it and holds after its stale limit).
// An episode's first tick is released on an executive tick of the same
// phase in the guidance period (episode tick = executive tick mod 30): idle
// ticks are released before it when needed, so guidance runs at episode
// ticks 30n whatever came before. After every tick it sends the telemetry
// frame the core has for it, if any (CorePort::telemetry: at most one per
// tick). The core is reached only through its port (core_port.hpp); the
// loop owns no frame, flag or hold reason of the core's.
#include <cstdint>

#include "fsw/app/command_output.hpp"
#include "fsw/app/core_port.hpp"
#include "fsw/app/nav_input.hpp"
#include "fsw/app/telecommand_input.hpp"
#include "fsw/app/telemetry_task.hpp"
#include "fsw/io/dds_endpoint.hpp"

namespace syncarm::app {

class FlightLoop {
 public:
  /// What the loop drives; every reference outlives the loop (the topology's instances).
  struct Ports {
    CorePort& core;
    io::DdsDomain& dds;  ///< its waitset: nav, joint states (DDS bus), telecommands
    NavInput& navInput;
    CommandOutput& commandOutput;
    TelemetryOutput& telemetryOutput;
    TelecommandInput& telecommandInput;
  };
  explicit FlightLoop(const Ports& p) noexcept : m_p(p) {}
  /// Runs until a SHUTDOWN telecommand (0) or a DDS failure (3); then stops
  /// the executive. `staleTimeoutNs`: the silence in an episode that counts
  /// as one missed tick. I/O thread, after the topology's init.
  int run(std::int64_t staleTimeoutNs) noexcept;

 private:
  void handleTelecommands() noexcept;
  void onPair() noexcept;
  void alignEpisodeStart(std::uint32_t episodeTick) noexcept;
  void afterTick(const TickOutcome& t) noexcept;

  Ports m_p;
  bool m_answered = false;  ///< the last processed (episode, tick) is known
  std::uint32_t m_lastEpisode = 0, m_lastTick = 0;
  ActuatorFrame m_lastCommands{};
  bool m_lastWasLast = false;
  bool m_inEpisode = false;  ///< between a first tick and the last-tick flag
  std::int64_t m_lastActivityNs = 0;
  bool m_shutdown = false;
};

}  // namespace syncarm::app
