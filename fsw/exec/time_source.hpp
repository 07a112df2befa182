#pragma once
// The time-source interface (SPEC §7): where ticks come from, chosen at init.
//   - LockstepClock: an external clock (the simulator, a test) calls release(tick).
//   - RealtimeClock: CLOCK_MONOTONIC, absolute clock_nanosleep every minor frame.
// The executive's tick driver thread loops: waitNextTick -> run the tick -> tickDone.

#include <cstdint>

#include "fsw/exec/status.hpp"

namespace syncarm::exec {

/// One released tick.
struct TickRelease {
  std::uint64_t tick = 0;      ///< minor frames since start
  std::int64_t nominalNs = 0;  ///< CLOCK_MONOTONIC time at which it was due, ns
};

/// Source of ticks for the executive.
class TimeSource {
 public:
  /// Prepares the source (memory locking, start time). Executive::start(), before
  /// the driver thread starts. Returns kOk (refused privileges are logged, not errors).
  virtual Status prepare() noexcept = 0;
  /// Blocks until the next tick is released and describes it. Driver thread.
  /// Returns kOk, or kStopped once requestStop() was called.
  virtual Status waitNextTick(TickRelease& out) noexcept = 0;
  /// Says the executive finished releasing `tick`. Driver thread.
  virtual void tickDone(std::uint64_t tick) noexcept = 0;
  /// Makes waitNextTick return kStopped. Any thread.
  virtual void requestStop() noexcept = 0;
  /// True for an externally driven (lockstep) source: the driver then waits
  /// for jobs at their deadlines instead of counting them late.
  virtual bool isLockstep() const noexcept = 0;

 protected:
  ~TimeSource() = default;
};

}  // namespace syncarm::exec
