#pragma once
// CoreLink: the flight core's side of the I/O thread's port (core_port.hpp).
// It writes the nav frame of each tick into the executive's external input
// (fresh from the nav input's pair, idle, or the last frame flagged stale and
// marked with the joint bus's state), releases the tick on the lockstep
// clock and waits for the control job; and it composes the one telemetry
// frame of a tick: the telemetry task's periodic frame, or, on a mode
// change or an episode's last tick, the frame filled from that tick's jobs
// (the periodic one carries the status latched at its release, the previous
// tick's, and would be stamped with the new mode), stamped with the mode,
// the hold reason (holdReason) and the edge counters. TelemetryOutput then
// only numbers and writes it. Connected in the topology (flight_topology.cpp).
#include <array>
#include <cstdint>

#include "fsw/app/core_port.hpp"
#include "fsw/app/nav_input.hpp"
#include "fsw/app/telecommand_input.hpp"
#include "fsw/app/telemetry_task.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/lockstep_clock.hpp"
#include "fsw/exec/rate_group_table.hpp"

namespace syncarm::app {

class CoreLink final : public CorePort {
 public:
  /// What the link reads and writes; every reference outlives the link.
  struct Ports {
    const std::array<exec::RateGroupSpec, 4>&
        rateGroups;  ///< the core's table (guidance, telemetry rows)
    exec::LockstepClock& clock;
    exec::Executive& executive;                  ///< control and telemetry jobs, mode, health
    exec::Port<NavFrame>& nav;                   ///< the executive's external input
    const exec::Port<ActuatorFrame>& actuators;  ///< control's output (lockstep egress)
    const exec::Port<ControlStatus>& controlStatus;
    const exec::Port<GuidanceStatus>& guidanceStatus;
    const exec::Port<syncarm_msg_Telemetry>& telemetry;  ///< the telemetry task's frame
    NavInput& navInput;                        ///< the pair of a fresh tick; the joint bus's state
    const TelecommandInput& telecommandInput;  ///< its counters (edge)
  };
  explicit CoreLink(const Ports& p) noexcept : m_p(p) {}

  TickOutcome releaseFresh() noexcept override { return release(TickKind::kFresh); }
  TickOutcome releaseIdle() noexcept override { return release(TickKind::kIdle); }
  TickOutcome reportNavTimeout() noexcept override { return release(TickKind::kStale); }
  bool inGuidancePhase(std::uint32_t episodeTick) const noexcept override;
  void reportModeCommand(exec::Mode mode) noexcept override {
    m_holdCommanded = mode == exec::Mode::kHold;
  }
  const syncarm_msg_Telemetry* telemetry() noexcept override;
  void stop() noexcept override;

  /// Why the FSW holds now (holdReason over the pending statuses and the
  /// control group's health). I/O thread, between ticks.
  HoldReason holdReason() const noexcept;
  /// The I/O side's counters a frame carries. I/O thread.
  EdgeCounters edgeCounters() const noexcept;

 private:
  enum class TickKind : std::uint8_t { kFresh, kStale, kIdle };
  TickOutcome release(TickKind kind) noexcept;

  Ports m_p;
  std::uint64_t m_execTick = 0;                  ///< the next executive tick to release
  std::uint64_t m_navSeq = 0;                    ///< fresh and idle frames written since boot
  bool m_lastTick = false;                       ///< the tick just released was an episode's last
  bool m_holdCommanded = false;                  ///< the last MODE telecommand asked for HOLD
  exec::Mode m_lastMode = exec::Mode::kStandby;  ///< the mode of the last telemetry decision
  syncarm_msg_Telemetry m_frame{};
};

}  // namespace syncarm::app
