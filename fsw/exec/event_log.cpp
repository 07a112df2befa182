#include "fsw/exec/event_log.hpp"

#include <cstdio>

#include "fsw/core/assert.hpp"
#include "fsw/exec/exec_events.hpp"

namespace syncarm::exec {
namespace {

/// Scoped lock of a pthread mutex (std::lock_guard needs a std mutex type).
class Lock {
 public:
  explicit Lock(pthread_mutex_t& m) noexcept : m_mutex(m) { (void)pthread_mutex_lock(&m_mutex); }
  ~Lock() { (void)pthread_mutex_unlock(&m_mutex); }
  Lock(const Lock&) = delete;
  Lock& operator=(const Lock&) = delete;

 private:
  pthread_mutex_t& m_mutex;
};

}  // namespace

EventLog::EventLog() noexcept {
  pthread_mutexattr_t attr;
  SYNCARM_ASSERT(pthread_mutexattr_init(&attr) == 0);
  // Priority inheritance: a low-priority reporter holding the lock is boosted
  // so the control group never waits behind telemetry.
  (void)pthread_mutexattr_setprotocol(&attr, PTHREAD_PRIO_INHERIT);
  SYNCARM_ASSERT(pthread_mutex_init(&m_mutex, &attr) == 0);
  (void)pthread_mutexattr_destroy(&attr);
}

EventLog::~EventLog() {
  (void)pthread_mutex_destroy(&m_mutex);
}

EventLog::ThrottleSlot& EventLog::slotFor(EventId id) noexcept {
  for (ThrottleSlot& s : m_slots) {
    if (s.used && s.id == id) return s;
  }
  for (ThrottleSlot& s : m_slots) {
    if (!s.used) {
      s = ThrottleSlot{id, true, m_tick.load(std::memory_order_relaxed), 0, 0};
      return s;
    }
  }
  // Table full: every further id shares the last slot (throttled together).
  return m_slots.back();
}

void EventLog::store(const Event& e) noexcept {
  if (m_count == m_ring.size()) {
    m_head = (m_head + 1) % m_ring.size();
    --m_count;
    ++m_counters.overwritten;
  }
  m_ring[(m_head + m_count) % m_ring.size()] = e;
  ++m_count;
  ++m_counters.stored;
}

void EventLog::closeWindow(ThrottleSlot& s, std::uint64_t tick) noexcept {
  if (s.dropped > 0) {
    store(Event{tick, events::kEventsSuppressed, Severity::kWarningLo,
                static_cast<std::int32_t>(s.id), static_cast<std::int32_t>(s.dropped)});
  }
  s.windowStart = tick;
  s.inWindow = 0;
  s.dropped = 0;
}

void EventLog::report(EventId id, Severity severity, std::int32_t a0, std::int32_t a1) noexcept {
  const std::uint64_t tick = m_tick.load(std::memory_order_relaxed);
  Lock lock(m_mutex);
  ++m_counters.reported;
  ThrottleSlot& s = slotFor(id);
  if (tick >= s.windowStart + kThrottleWindowTicks) closeWindow(s, tick);
  if (s.inWindow >= kThrottlePerWindow) {
    ++s.dropped;
    ++m_counters.suppressed;
    return;
  }
  ++s.inWindow;
  store(Event{tick, id, severity, a0, a1});
}

void EventLog::setTick(std::uint64_t tick) noexcept {
  m_tick.store(tick, std::memory_order_relaxed);
  if (tick % kThrottleWindowTicks != 0) return;
  Lock lock(m_mutex);
  for (ThrottleSlot& s : m_slots) {
    if (s.used && tick >= s.windowStart + kThrottleWindowTicks) closeWindow(s, tick);
  }
}

std::size_t EventLog::drain(std::span<Event> out) noexcept {
  Lock lock(m_mutex);
  std::size_t n = 0;
  while (n < out.size() && m_count > 0) {
    out[n++] = m_ring[m_head];
    m_head = (m_head + 1) % m_ring.size();
    --m_count;
  }
  return n;
}

std::size_t EventLog::peek(std::span<Event> out) const noexcept {
  Lock lock(m_mutex);
  std::size_t n = 0;
  for (; n < out.size() && n < m_count; ++n) out[n] = m_ring[(m_head + n) % m_ring.size()];
  return n;
}

std::size_t EventLog::size() const noexcept {
  Lock lock(m_mutex);
  return m_count;
}

EventLogCounters EventLog::counters() const noexcept {
  Lock lock(m_mutex);
  return m_counters;
}

const char* toString(Severity s) noexcept {
  switch (s) {
    case Severity::kDiagnostic:
      return "DIAGNOSTIC";
    case Severity::kActivityLo:
      return "ACTIVITY_LO";
    case Severity::kActivityHi:
      return "ACTIVITY_HI";
    case Severity::kWarningLo:
      return "WARNING_LO";
    case Severity::kWarningHi:
      return "WARNING_HI";
    case Severity::kFatal:
      return "FATAL";
  }
  return "?";
}

const char* formatEvent(const Event& e, std::span<char> buf) noexcept {
  if (buf.empty()) return buf.data();
  const char* name = events::eventName(e.id);
  (void)std::snprintf(buf.data(), buf.size(), "tick %llu %s %s(0x%04x) a0=%d a1=%d",
                      static_cast<unsigned long long>(e.tick), toString(e.severity),
                      name != nullptr ? name : "event", static_cast<unsigned>(e.id), e.a0, e.a1);
  return buf.data();
}

}  // namespace syncarm::exec
