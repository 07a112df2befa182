#pragma once
// Realtime time source: tick k is due at t0 + k x period on CLOCK_MONOTONIC;
// the driver sleeps with absolute clock_nanosleep (no drift). prepare() calls
// mlockall; where that is not permitted it logs one line and an event and
// carries on (graceful degradation, SPEC §7).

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

  /// Locks memory (mlockall, graceful) and sets t0 = now + one period. Returns kOk.
  Status prepare() noexcept override;
  /// Sleeps until tick k is due; kStopped after requestStop(). Driver thread.
  Status waitNextTick(TickRelease& out) noexcept override;
  void tickDone(std::uint64_t /*tick*/) noexcept override {}
  void requestStop() noexcept override { m_stop.store(true, std::memory_order_relaxed); }
  bool isLockstep() const noexcept override { return false; }

  /// True when prepare() locked memory. After prepare().
  bool memoryLocked() const noexcept { return m_locked; }
  /// Ticks at which the driver woke more than one period late. Driver thread / after stop.
  std::uint64_t lateTicks() const noexcept { return m_late; }

 private:
  EventSink& m_events;
  std::int64_t m_periodNs;
  std::int64_t m_t0 = 0;
  std::uint64_t m_next = 0;
  std::uint64_t m_late = 0;
  bool m_locked = false;
  std::atomic<bool> m_stop{false};
};

}  // namespace syncarm::exec
