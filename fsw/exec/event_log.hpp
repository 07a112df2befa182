#pragma once
// The event log: fixed-storage ring of events with per-id throttling. It is
// the project-wide EventSink: every component reports through it.
//
// Throttle: per id, at most kThrottlePerWindow events are stored in each
// window of kThrottleWindowTicks ticks; the rest are counted, and a
// kEventsSuppressed summary (id, count) is stored when the window closes.
// Thread safety: report() from any thread; one priority-inheriting mutex
// guards the ring for a few hundred nanoseconds. No heap, no exceptions.

#include <pthread.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>

#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/exec_config.hpp"

namespace syncarm::exec {

/// Counters of an event log since construction.
struct EventLogCounters {
  std::uint64_t reported = 0;     ///< report() calls
  std::uint64_t stored = 0;       ///< events written to the ring (summaries included)
  std::uint64_t suppressed = 0;   ///< events dropped by the throttle
  std::uint64_t overwritten = 0;  ///< stored events lost to ring wrap-around before a drain
};

/// Fixed-capacity, throttled, thread-safe event log.
class EventLog final : public EventSink {
 public:
  /// Creates an empty log (priority-inheriting mutex). Init time.
  EventLog() noexcept;
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;

  /// Stores (or throttles) one event stamped with the current tick. Any thread.
  void report(EventId id, Severity severity, std::int32_t a0 = 0,
              std::int32_t a1 = 0) noexcept override;

  /// Sets the tick stamped on events and, on window boundaries, stores the
  /// throttle summaries of the window that closed. Tick driver, once per tick.
  void setTick(std::uint64_t tick) noexcept;

  /// Moves up to out.size() events, oldest first, into `out`; returns how
  /// many. Any thread (telemetry, ground tools, tests).
  std::size_t drain(std::span<Event> out) noexcept;

  /// Copies the stored events, oldest first, without removing them. Any thread.
  std::size_t peek(std::span<Event> out) const noexcept;

  /// Events currently stored. Any thread.
  std::size_t size() const noexcept;

  /// Counters since construction. Any thread.
  EventLogCounters counters() const noexcept;

 private:
  struct ThrottleSlot {
    EventId id = 0;
    bool used = false;
    std::uint64_t windowStart = 0;  ///< tick
    std::uint32_t inWindow = 0;     ///< stored in the current window
    std::uint32_t dropped = 0;      ///< suppressed in the current window
  };
  ThrottleSlot& slotFor(EventId id) noexcept;                      // mutex held
  void store(const Event& e) noexcept;                             // mutex held
  void closeWindow(ThrottleSlot& s, std::uint64_t tick) noexcept;  // mutex held

  mutable pthread_mutex_t m_mutex;
  std::array<Event, kEventLogCapacity> m_ring{};
  std::size_t m_head = 0;  ///< index of the oldest event
  std::size_t m_count = 0;
  std::array<ThrottleSlot, kThrottleSlots> m_slots{};
  EventLogCounters m_counters{};
  std::atomic<std::uint64_t> m_tick{0};
};

/// Writes "tick 123 WARNING_HI kBudgetOverrun(0x0103) a0=1 a1=25000" into
/// `buf` (always NUL-terminated); returns `buf.data()`. Any thread.
const char* formatEvent(const Event& e, std::span<char> buf) noexcept;

/// Printable severity name. Never null.
const char* toString(Severity s) noexcept;

}  // namespace syncarm::exec
