#pragma once
// Thin POSIX layer: monotonic time, sleeping to an absolute time, and thread
// creation with SCHED_FIFO where permitted (fallback SCHED_OTHER), a 1 ns
// timer slack and, if asked, pinned to one CPU.

#include <pthread.h>

#include <cstdint>

#include "fsw/exec/status.hpp"

namespace syncarm::exec {

/// CLOCK_MONOTONIC now, ns. Any thread.
std::int64_t monotonicNs() noexcept;

/// Sleeps until CLOCK_MONOTONIC reaches `deadlineNs` (absolute
/// clock_nanosleep, restarted on EINTR). Any thread.
void sleepUntilNs(std::int64_t deadlineNs) noexcept;

/// Sleeps for `ns` nanoseconds (relative). Any thread.
void sleepForNs(std::int64_t ns) noexcept;

/// A thread not pinned: it runs on any CPU the process may use.
inline constexpr int kAnyCpu = -1;

/// True when `cpu` is kAnyCpu, or a CPU in the calling thread's affinity
/// mask (sched_getaffinity(0): the process's, e.g. taskset's, unless this
/// thread was pinned itself), so one pthread_setaffinity_np accepts now.
/// False for any other value, or if the mask cannot be read. Init time.
bool cpuAllowed(int cpu) noexcept;

/// Pins the calling thread to `cpu` (threads it creates later inherit the
/// pin). Returns 0, or the error number (EINVAL: not a CPU). Init time.
int pinSelf(int cpu) noexcept;

/// Outcome of createThread.
struct ThreadStart {
  bool fifo = false;   ///< true when the thread got SCHED_FIFO at the asked priority
  int fifoErrno = 0;   ///< errno of the refused SCHED_FIFO attempt (0 if not tried or granted)
  int slackErrno = 0;  ///< errno of a refused PR_SET_TIMERSLACK (0: slack is 1 ns)
  int cpuErrno = 0;    ///< error of a refused pthread_setaffinity_np (0: pinned, or not asked)
};

/// Starts `fn(arg)` on a new thread with a kThreadStackBytes stack, named
/// `name` (<= 15 chars). If `priority` > 0 it first tries SCHED_FIFO at that
/// priority and, if refused, falls back to SCHED_OTHER and says so in `info`.
/// Before `fn` runs, the new thread sets its timer slack to 1 ns
/// (PR_SET_TIMERSLACK): a SCHED_OTHER thread otherwise inherits the default
/// 50 µs, by which the kernel may defer every timed wake-up (clock_nanosleep,
/// timed waits). SCHED_FIFO threads get none anyway (clock_nanosleep always;
/// timed waits since Linux 6.12), so this matters where FIFO is refused. A
/// refusal is printed on one line and returned in `info`; the thread runs
/// anyway. If `cpu` is not kAnyCpu the new thread also pins itself to that
/// CPU (pthread_setaffinity_np) before `fn` runs; a refusal is returned in
/// `info.cpuErrno` (EINVAL: not a CPU this process may use), the thread runs
/// anyway, unpinned, and the caller decides. Returns once the thread is set
/// up: kOk, or kOsError if no thread could be created. Init time.
Status createThread(pthread_t& thread, void* (*fn)(void*), void* arg, int priority,
                    const char* name, ThreadStart& info, int cpu = kAnyCpu) noexcept;

}  // namespace syncarm::exec
