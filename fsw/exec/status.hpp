#pragma once
// Status codes and small enums shared by the executive's components (STYLE §7-8).

#include <cstdint>
#include <initializer_list>

namespace syncarm::exec {

/// Result of an executive call. Each function documents which values it returns.
enum class [[nodiscard]] Status : std::uint8_t{
    kOk = 0,          ///< done
    kBadConfig,       ///< rate-group table, capacity or binding inconsistent (configure time)
    kFull,            ///< a fixed compile-time capacity is exhausted
    kWrongState,      ///< call not allowed in the executive's current lifecycle state
    kTickOutOfOrder,  ///< lockstep: external clock released a tick out of sequence (outside input)
    kStopped,         ///< the time source was stopped; no more ticks
    kInvalidTransition,  ///< the requested mode transition is not in the transition table
    kOsError,            ///< an operating-system call failed (thread creation, clock)
    kBadCpu,  ///< a CPU-pinning field names a CPU this process may not run on (ExecConfig::cpus)
};

/// The first status of `all` that is not kOk, or kOk: for a configure-time
/// sequence of calls that are all made (each is cheap and side-effect free
/// on refusal) and answered by the first refusal.
constexpr Status firstError(std::initializer_list<Status> all) noexcept {
  for (Status s : all) {
    if (s != Status::kOk) return s;
  }
  return Status::kOk;
}

/// Printable name of a status, e.g. "kBadConfig". Never null. Any thread.
const char* toString(Status s) noexcept;

/// Operating mode of the flight software (SPEC §7).
enum class Mode : std::uint8_t {
  kStandby = 0,  ///< after start(): tasks run, guidance output is not applied
  kSync = 1,     ///< nominal: guidance commands joint rates
  kHold = 2,     ///< safe: joint-rate command 0, base keeps synchronizing
};

/// Printable name of a mode ("STANDBY", "SYNC", "HOLD"). Never null. Any thread.
const char* toString(Mode m) noexcept;

/// Why a mode transition happened; logged with every transition.
enum class ModeCause : std::uint8_t {
  kStartup = 0,       ///< start() entered STANDBY
  kCommand = 1,       ///< external command (ground, app, test) via Executive::commandMode
  kOverrun = 2,       ///< a rate group with policy kHold exceeded its budget
  kDeadlineMiss = 3,  ///< a rate group with policy kHold was not done at its next release
  kWatchdog = 4,      ///< the watchdog expired (consecutive deadline misses)
  kTask = 5,          ///< a task asked for it through TaskContext::requestMode
};

/// Printable name of a cause, e.g. "watchdog". Never null. Any thread.
const char* toString(ModeCause c) noexcept;

/// What the executive does when a rate group overruns its budget or misses its deadline.
enum class OverrunPolicy : std::uint8_t {
  kLog = 0,       ///< count and report an event only (ground tests; non-critical groups)
  kSkipNext = 1,  ///< skip the group's next release, giving the processor back
  kHold = 2,      ///< go to HOLD (safe mode)
};

/// Which threads run the rate groups.
enum class Threading : std::uint8_t {
  kSingle = 0,    ///< all groups run in the tick driver's thread: the deterministic reference
  kPerGroup = 1,  ///< one thread per group, priority-ordered (SCHED_FIFO where permitted)
};

}  // namespace syncarm::exec
