#pragma once
// Modes STANDBY / SYNC / HOLD and their transition table (SPEC §7). Every
// transition, and every refused request, is logged with its cause.
//
//   from \ to   STANDBY   SYNC       HOLD
//   STANDBY     -         command    any cause
//   SYNC        command   -          any cause
//   HOLD        command   command    -
// Leaving HOLD needs a command: an automatic response never undoes itself.

#include <atomic>
#include <cstdint>

#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/status.hpp"

namespace syncarm::exec {

/// Owns the current mode. Changed by the tick driver only; read by any thread.
class ModeManager {
 public:
  /// Starts in STANDBY; logs to `events`. Init time.
  explicit ModeManager(EventSink& events) noexcept : m_events(events) {}

  /// True when the table allows from -> to for `cause`.
  static bool isAllowed(Mode from, Mode to, ModeCause cause) noexcept;

  /// Changes mode to `to` for `cause` (`detail`: group index or 0) and logs
  /// kModeChange. Tick driver thread. Returns kOk (also when already in `to`:
  /// nothing logged), or kInvalidTransition (kModeRejected logged).
  Status request(Mode to, ModeCause cause, std::uint16_t detail = 0) noexcept;

  /// Forces STANDBY and logs it with cause kStartup. Executive::start().
  void reset() noexcept;

  /// Current mode. Any thread.
  Mode mode() const noexcept { return m_mode.load(std::memory_order_acquire); }
  /// Transitions made since construction. Any thread.
  std::uint32_t transitions() const noexcept {
    return m_transitions.load(std::memory_order_relaxed);
  }

 private:
  EventSink& m_events;
  std::atomic<Mode> m_mode{Mode::kStandby};
  std::atomic<std::uint32_t> m_transitions{0};
};

}  // namespace syncarm::exec
