#include "fsw/exec/realtime_clock.hpp"

#include <sys/mman.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "fsw/exec/exec_events.hpp"
#include "fsw/exec/rt_thread.hpp"

namespace syncarm::exec {

Status RealtimeClock::prepare() noexcept {
  m_locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  if (!m_locked) {
    const int err = errno;
    std::fprintf(stderr, "syncarm-exec: mlockall not permitted (%s); memory may page\n",
                 std::strerror(err));
    m_events.report(events::kNoMemoryLock, Severity::kWarningLo, err, 0);
  }
  m_next = 0;
  m_late = 0;
  m_stop.store(false, std::memory_order_relaxed);
  m_t0 = 0;  // set by the driver's first waitNextTick()
  return Status::kOk;
}

Status RealtimeClock::setPhase(std::int64_t phaseNs) noexcept {
  if (phaseNs < -1 || phaseNs >= m_periodNs) return Status::kBadConfig;
  m_phaseNs = phaseNs;
  return Status::kOk;
}

Status RealtimeClock::waitNextTick(TickRelease& out) noexcept {
  if (m_stop.load(std::memory_order_relaxed)) return Status::kStopped;
  if (m_next == 0) {
    // t0 from the driver's first wait, not from prepare(): the executive
    // creates its threads in between (stacks populated under mlockall, the
    // creator a SCHED_OTHER thread), which took 2-94 ms on a loaded host and
    // made the first ticks late by up to as much.
    m_t0 = monotonicNs() + m_periodNs;
    // Delay t0 (by less than a period) onto the asked phase of the period grid.
    if (m_phaseNs >= 0) m_t0 += (m_phaseNs - m_t0 % m_periodNs + m_periodNs) % m_periodNs;
  }
  const std::int64_t due = m_t0 + static_cast<std::int64_t>(m_next) * m_periodNs;
  sleepUntilNs(due);
  if (m_stop.load(std::memory_order_relaxed)) return Status::kStopped;
  const std::int64_t late = monotonicNs() - due;
  if (late > m_periodNs) {
    // Every tick is still released (tick numbers drive LET and offsets); a late
    // one shows as release jitter and this event.
    ++m_late;
    m_events.report(events::kTickLate, Severity::kWarningLo, static_cast<std::int32_t>(late / 1000),
                    0);
  }
  out = TickRelease{m_next, due};
  ++m_next;
  return Status::kOk;
}

}  // namespace syncarm::exec
