#pragma once
// Realtime time source: tick k is due at t0 + k x period on CLOCK_MONOTONIC;
// the driver sleeps with absolute clock_nanosleep (no drift; the driver's
// timer slack is 1 ns, see createThread). prepare() calls mlockall; where that
// is not permitted it logs one line and an event and carries on (graceful
// degradation, SPEC §7).

#include <atomic>
#include <cstdint>

#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/exec_config.hpp"
#include "fsw/exec/time_source.hpp"

namespace syncarm::exec {

/// Wall-clock tick source.
class RealtimeClock final : public TimeSource {
 public:
  /// A clock ticking every `periodNs` (default: the 10 ms minor frame). Init time.
  explicit RealtimeClock(EventSink& events, std::int64_t periodNs = kMinorFrameNs) noexcept
      : m_events(events), m_periodNs(periodNs) {}

  /// Locks memory (mlockall, graceful) and resets the tick count. Returns kOk.
  /// t0 is set by the first waitNextTick(): one period after the driver first
  /// waits (so thread start-up cannot make tick 0 late), on the phase if set.
  Status prepare() noexcept override;
  /// Sleeps until tick k is due; kStopped after requestStop(). Driver thread.
  Status waitNextTick(TickRelease& out) noexcept override;
  void tickDone(std::uint64_t /*tick*/) noexcept override {}
  void requestStop() noexcept override { m_stop.store(true, std::memory_order_relaxed); }
  bool isLockstep() const noexcept override { return false; }

  /// Puts the tick boundaries `phaseNs` after a multiple of the period on
  /// CLOCK_MONOTONIC (0 <= phaseNs < period): t0 is then the first such time
  /// at least one period after the driver's first wait. E.g. a benchmark runs
  /// cyclictest half a frame away from the driver. -1 (the default): t0 = first
  /// wait + one period. Before prepare(). Returns kOk, or kBadConfig for a
  /// phase out of range.
  Status setPhase(std::int64_t phaseNs) noexcept;
  /// CLOCK_MONOTONIC time at which tick 0 is due, ns (0 before the first
  /// waitNextTick()). Driver thread, or after stop.
  std::int64_t firstTickNs() const noexcept { return m_t0; }
  /// True when prepare() locked memory. After prepare().
  bool memoryLocked() const noexcept { return m_locked; }
  /// Ticks at which the driver woke more than one period late. Driver thread / after stop.
  std::uint64_t lateTicks() const noexcept { return m_late; }

 private:
  EventSink& m_events;
  std::int64_t m_periodNs;
  std::int64_t m_phaseNs = -1;
  std::int64_t m_t0 = 0;
  std::uint64_t m_next = 0;
  std::uint64_t m_late = 0;
  bool m_locked = false;
  std::atomic<bool> m_stop{false};
};

}  // namespace syncarm::exec
