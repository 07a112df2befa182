#pragma once
// Lockstep time source: ticks are released by an external clock (the
// simulator's in SIL; a test or driver here). release(k) hands tick k to the
// executive and returns once the executive has published the outputs due at
// k and released the groups due at k, so the caller may then read published
// ports and integrate to k + 1.

#include <pthread.h>

#include <cstdint>

#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/time_source.hpp"

namespace syncarm::exec {

/// Externally driven tick source. release() from one external thread.
class LockstepClock final : public TimeSource {
 public:
  /// Reports out-of-sequence ticks to `events`. Init time.
  explicit LockstepClock(EventSink& events) noexcept;
  ~LockstepClock();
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
  EventSink& m_events;
  pthread_mutex_t m_mutex;
  pthread_cond_t m_cond;
  std::uint64_t m_next = 0;  ///< next tick release() accepts (external thread)
  bool m_posted = false;     ///< a tick waits for the driver
  bool m_done = false;       ///< the driver finished the posted tick
  bool m_stop = false;
  bool m_armed = false;  ///< prepare() ran since construction
  TickRelease m_pending{};
};

}  // namespace syncarm::exec
