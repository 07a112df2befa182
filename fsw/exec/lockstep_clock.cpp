#include "fsw/exec/lockstep_clock.hpp"

#include "fsw/exec/exec_events.hpp"
#include "fsw/exec/rt_thread.hpp"

namespace syncarm::exec {

Status LockstepClock::prepare() noexcept {
  m_next = 0;  // published to release()'s thread by the store below
  m_state.store(kIdle);
  return Status::kOk;
}

Status LockstepClock::release(std::uint64_t tick) noexcept {
  if (m_state.load() == kUnarmed) return Status::kWrongState;
  if (tick != m_next) {
    m_events.report(events::kTickOutOfOrder, Severity::kWarningLo,
                    static_cast<std::int32_t>(m_next), static_cast<std::int32_t>(tick));
    return Status::kTickOutOfOrder;
  }
  // The driver reads m_pending only between kPosted and kDone, so it is ours here.
  m_pending = TickRelease{tick, monotonicNs()};
  if (!m_state.compareExchange(kIdle, kPosted)) return Status::kStopped;  // only a stop moves kIdle
  // Unbounded, as the condvar wait before: the driver ends every tick it
  // takes, or a stop ends the run.
  if (m_state.waitWhile(kPosted, FutexWord::kForever) != kDone) return Status::kStopped;
  // Fails only if a stop came in since: the tick was done; the next release says kStopped.
  (void)m_state.compareExchange(kDone, kIdle);
  ++m_next;
  return Status::kOk;
}

Status LockstepClock::waitNextTick(TickRelease& out) noexcept {
  std::uint32_t s = m_state.load();
  // Unbounded: the driver idles until the external clock posts a tick or a
  // stop; each pass waits for the word to leave the state it saw.
  while (s != kPosted && s != kStopped) s = m_state.waitWhile(s, FutexWord::kForever);
  if (s == kStopped) return Status::kStopped;
  out = m_pending;
  return Status::kOk;
}

void LockstepClock::tickDone(std::uint64_t /*tick*/) noexcept {
  // Fails only after a stop, which release() reports.
  (void)m_state.compareExchange(kPosted, kDone);
}

void LockstepClock::requestStop() noexcept {
  m_state.store(kStopped);
}

}  // namespace syncarm::exec
