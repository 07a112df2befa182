#pragma once
// The I/O thread of syncarm-fsw: the lockstep driver of the executive.
// Each pass: wait on the DDS waitset; execute telecommands; take nav and
// joint samples; then one of
//   - a new (episode, tick) pair: write the NavFrame, release the next
//     executive tick, wait for the control job, send its commands;
//   - the nav of the tick already answered again (our reply was lost): send
//     the same commands again;
//   - no fresh tick for staleTimeoutNs during an episode (silence, or only
//     resends of the tick answered: the sim lacks another reply, e.g. of a
//     dead CAN bridge): release a tick on stale data (control counts it and
//     holds after its stale limit).
// An episode's first tick is released on an executive tick of the same
// phase in the guidance period (episode tick = executive tick mod 30): idle
// ticks are released before it when needed, so guidance runs at episode
// ticks 30n whatever came before. Telemetry frames go out at each telemetry
// release, at a mode change and at an episode's last tick, at most one per
// tick: on a mode change or a last tick the frame is filled from that tick's
// jobs, also when a telemetry release falls on it.
#include <cstdint>

#include "fsw/app/flight_topology.hpp"

namespace syncarm::app {

class FlightLoop {
 public:
  explicit FlightLoop(FlightTopology& t) noexcept : m_t(t) {}
  /// Runs until a SHUTDOWN telecommand (0) or a DDS failure (3). Stops the executive.
  int run() noexcept;

 private:
  enum class TickKind : std::uint8_t { kFresh, kStale, kIdle };
  void handleTelecommands() noexcept;
  void onPair() noexcept;
  void alignEpisodeStart(std::uint32_t episodeTick) noexcept;
  void releaseTick(TickKind kind) noexcept;
  void publishTelemetry(bool lastTick) noexcept;
  EdgeCounters edge() const noexcept;

  FlightTopology& m_t;
  std::uint64_t m_execTick = 0;
  std::uint64_t m_navSeq = 0;
  bool m_answered = false;  ///< the last processed (episode, tick) is known
  std::uint32_t m_lastEpisode = 0, m_lastTick = 0;
  ActuatorFrame m_lastCommands{};
  bool m_lastWasLast = false;
  bool m_inEpisode = false;  ///< between a first tick and the last-tick flag
  std::int64_t m_lastActivityNs = 0;
  exec::Mode m_lastMode = exec::Mode::kStandby;
  bool m_holdCommanded = false;
  bool m_shutdown = false;
};

}  // namespace syncarm::app
