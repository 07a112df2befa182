#pragma once
// Event ids of the executive (range event_range::kExec) and their arguments.

#include "fsw/exec/event_sink.hpp"

namespace syncarm::exec::events {

/// Mode changed. a0 = (from << 8) | to (Mode values); a1 = (cause << 16) | detail,
/// detail = rate-group index for overrun/deadline/watchdog causes, else 0.
inline constexpr EventId kModeChange = event_range::kExec + 0x01;
/// Mode request refused by the transition table. a0 = (from << 8) | to; a1 = cause.
inline constexpr EventId kModeRejected = event_range::kExec + 0x02;
/// A job exceeded its group's budget. a0 = group index; a1 = execution time, µs.
/// The event's tick is the detection tick = the job's release tick + divisor.
inline constexpr EventId kBudgetOverrun = event_range::kExec + 0x03;
/// A job was not done at its group's next release. a0 = group; a1 = release tick of the late job.
inline constexpr EventId kDeadlineMiss = event_range::kExec + 0x04;
/// A release was skipped by policy kSkipNext. a0 = group; a1 = skipped release tick.
inline constexpr EventId kReleaseSkipped = event_range::kExec + 0x05;
/// Watchdog tripped. a0 = group; a1 = consecutive deadline misses.
inline constexpr EventId kWatchdog = event_range::kExec + 0x06;
/// Lockstep clock got a tick out of sequence (outside input). a0 = expected; a1 = got (low 32
/// bits).
inline constexpr EventId kTickOutOfOrder = event_range::kExec + 0x07;
/// Realtime driver woke more than one frame late. a0 = lateness, µs; a1 = 0.
inline constexpr EventId kTickLate = event_range::kExec + 0x08;
/// SCHED_FIFO refused; threads run SCHED_OTHER. a0 = errno; a1 = priority asked.
inline constexpr EventId kNoRealtimePriority = event_range::kExec + 0x09;
/// mlockall refused; memory may page. a0 = errno.
inline constexpr EventId kNoMemoryLock = event_range::kExec + 0x0A;
/// Throttle summary: a0 = id whose events were dropped; a1 = how many in the last window.
inline constexpr EventId kEventsSuppressed = event_range::kExec + 0x0B;
/// Executive started. a0 = threading (0 single, 1 per group); a1 = 1 if lockstep.
inline constexpr EventId kStarted = event_range::kExec + 0x0C;
/// A thread's CPU pin (ExecConfig::cpus) refused: configure() or start()
/// answers kBadCpu. a0 = rate-group index, or -1 for the driver; a1 = the CPU
/// asked. Logged at configure (not in the process's affinity mask) or at
/// start (pthread_setaffinity_np refused it).
inline constexpr EventId kCpuRefused = event_range::kExec + 0x0D;

/// Printable name of an executive event id, or nullptr for ids outside this list.
const char* eventName(EventId id) noexcept;

}  // namespace syncarm::exec::events
