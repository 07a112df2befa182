#pragma once
// Lockstep time source: ticks are released by an external clock (the
// simulator's in SIL; a test or driver here). release(k) hands tick k to the
// executive and returns once the executive has published the outputs due at
// k and released the groups due at k, so the caller may then read published
// ports and integrate to k + 1.
//
// The hand-over is one FutexWord (futex_word.hpp), the rate groups' primitive:
//   kUnarmed --prepare()--> kIdle --release(k)--> kPosted --tickDone()--> kDone
//   --release(k) returns--> kIdle ...; requestStop() --> kStopped from any state.
// A transition is a compare-exchange, so kStopped is never overwritten.

#include <cstdint>

#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/futex_word.hpp"
#include "fsw/exec/time_source.hpp"

namespace syncarm::exec {

/// Externally driven tick source. release() from one external thread.
class LockstepClock final : public TimeSource {
 public:
  /// Reports out-of-sequence ticks to `events`. Init time.
  explicit LockstepClock(EventSink& events) noexcept : m_events(events) {}
  ~LockstepClock() = default;
  LockstepClock(const LockstepClock&) = delete;
  LockstepClock& operator=(const LockstepClock&) = delete;

  /// Releases `tick` and waits until the executive has processed it. Ticks
  /// must be 0, 1, 2, ... (from 0 again after each Executive::start()).
  /// External clock thread. Returns kOk; kTickOutOfOrder (event logged,
  /// nothing released) when `tick` is not the next one; kWrongState before
  /// the executive started; kStopped after it stopped.
  Status release(std::uint64_t tick) noexcept;

  /// The tick release() expects next. External clock thread.
  std::uint64_t nextTick() const noexcept { return m_next; }

  /// Arms the clock for a new run (tick 0 next). Executive::start(). Returns kOk.
  Status prepare() noexcept override;
  Status waitNextTick(TickRelease& out) noexcept override;
  void tickDone(std::uint64_t tick) noexcept override;
  void requestStop() noexcept override;
  bool isLockstep() const noexcept override { return true; }

 private:
  /// Values of m_state (see the header comment).
  static constexpr std::uint32_t kUnarmed = 0, kIdle = 1, kPosted = 2, kDone = 3, kStopped = 4;

  EventSink& m_events;
  FutexWord m_state{kUnarmed};
  std::uint64_t m_next = 0;  ///< next tick release() accepts (external thread)
  TickRelease m_pending{};   ///< written by release() before kPosted, read by the driver
};

}  // namespace syncarm::exec
