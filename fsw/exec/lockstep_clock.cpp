#include "fsw/exec/lockstep_clock.hpp"

#include "fsw/core/assert.hpp"
#include "fsw/exec/exec_events.hpp"
#include "fsw/exec/rt_thread.hpp"

namespace syncarm::exec {

LockstepClock::LockstepClock(EventSink& events) noexcept : m_events(events) {
  pthread_mutexattr_t ma;
  SYNCARM_ASSERT(pthread_mutexattr_init(&ma) == 0);
  (void)pthread_mutexattr_setprotocol(&ma, PTHREAD_PRIO_INHERIT);
  SYNCARM_ASSERT(pthread_mutex_init(&m_mutex, &ma) == 0);
  (void)pthread_mutexattr_destroy(&ma);
  SYNCARM_ASSERT(pthread_cond_init(&m_cond, nullptr) == 0);
}

LockstepClock::~LockstepClock() {
  (void)pthread_cond_destroy(&m_cond);
  (void)pthread_mutex_destroy(&m_mutex);
}

Status LockstepClock::prepare() noexcept {
  (void)pthread_mutex_lock(&m_mutex);
  m_next = 0;
  m_posted = m_done = m_stop = false;
  m_armed = true;
  (void)pthread_mutex_unlock(&m_mutex);
  return Status::kOk;
}

Status LockstepClock::release(std::uint64_t tick) noexcept {
  (void)pthread_mutex_lock(&m_mutex);
  const bool armed = m_armed;
  (void)pthread_mutex_unlock(&m_mutex);
  if (!armed) return Status::kWrongState;
  if (tick != m_next) {
    m_events.report(events::kTickOutOfOrder, Severity::kWarningLo,
                    static_cast<std::int32_t>(m_next), static_cast<std::int32_t>(tick));
    return Status::kTickOutOfOrder;
  }
  (void)pthread_mutex_lock(&m_mutex);
  if (m_stop) {
    (void)pthread_mutex_unlock(&m_mutex);
    return Status::kStopped;
  }
  m_pending = TickRelease{tick, monotonicNs()};
  m_posted = true;
  m_done = false;
  (void)pthread_cond_broadcast(&m_cond);
  while (!m_done && !m_stop) (void)pthread_cond_wait(&m_cond, &m_mutex);
  const bool stopped = !m_done;
  (void)pthread_mutex_unlock(&m_mutex);
  if (stopped) return Status::kStopped;
  ++m_next;
  return Status::kOk;
}

Status LockstepClock::waitNextTick(TickRelease& out) noexcept {
  (void)pthread_mutex_lock(&m_mutex);
  while (!m_posted && !m_stop) (void)pthread_cond_wait(&m_cond, &m_mutex);
  const bool stop = m_stop;
  if (!stop) {
    out = m_pending;
    m_posted = false;
  }
  (void)pthread_mutex_unlock(&m_mutex);
  return stop ? Status::kStopped : Status::kOk;
}

void LockstepClock::tickDone(std::uint64_t /*tick*/) noexcept {
  (void)pthread_mutex_lock(&m_mutex);
  m_done = true;
  (void)pthread_cond_broadcast(&m_cond);
  (void)pthread_mutex_unlock(&m_mutex);
}

void LockstepClock::requestStop() noexcept {
  (void)pthread_mutex_lock(&m_mutex);
  m_stop = true;
  (void)pthread_cond_broadcast(&m_cond);
  (void)pthread_mutex_unlock(&m_mutex);
}

}  // namespace syncarm::exec
