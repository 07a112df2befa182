#include "fsw/exec/rt_thread.hpp"

#include <sched.h>
#include <semaphore.h>
#include <sys/prctl.h>
#include <time.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "fsw/core/assert.hpp"
#include "fsw/exec/exec_config.hpp"

namespace syncarm::exec {

std::int64_t monotonicNs() noexcept {
  timespec ts{};
  (void)clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleepUntilNs(std::int64_t deadlineNs) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadlineNs / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadlineNs % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

void sleepForNs(std::int64_t ns) noexcept {
  if (ns > 0) sleepUntilNs(monotonicNs() + ns);
}

namespace {

/// Timer slack of every executive thread, ns (0 would mean "the default").
constexpr unsigned long kTimerSlackNs = 1;

/// What a new thread needs before it runs its function. Lives on the
/// creator's stack: the creator waits on `ready` until the thread has copied
/// what it needs and filled in `slackErrno`.
struct StartRecord {
  void* (*fn)(void*) = nullptr;
  void* arg = nullptr;
  int cpu = kAnyCpu;
  int slackErrno = 0;
  int cpuErrno = 0;
  sem_t ready{};
};

void* threadStart(void* p) noexcept {
  auto& rec = *static_cast<StartRecord*>(p);
  void* (*const fn)(void*) = rec.fn;
  void* const arg = rec.arg;
  rec.slackErrno = prctl(PR_SET_TIMERSLACK, kTimerSlackNs, 0UL, 0UL, 0UL) == 0 ? 0 : errno;
  // Pinned by the thread itself, before its first job: it never runs its
  // function elsewhere.
  rec.cpuErrno = rec.cpu == kAnyCpu ? 0 : pinSelf(rec.cpu);
  // Last touch of `rec`: once posted, the creator may return and pop it.
  (void)sem_post(&rec.ready);  // cannot fail: a valid semaphore nowhere near SEM_VALUE_MAX
  return fn(arg);
}

int tryCreate(pthread_t& thread, StartRecord& rec, int priority) noexcept {
  pthread_attr_t attr;
  if (pthread_attr_init(&attr) != 0) return EAGAIN;
  (void)pthread_attr_setstacksize(&attr, kThreadStackBytes);
  if (priority > 0) {
    sched_param sp{};
    sp.sched_priority = priority;
    // Explicit scheduling: otherwise the thread inherits the creator's policy.
    (void)pthread_attr_setinheritsched(&attr, PTHREAD_EXPLICIT_SCHED);
    (void)pthread_attr_setschedpolicy(&attr, SCHED_FIFO);
    (void)pthread_attr_setschedparam(&attr, &sp);
  }
  const int rc = pthread_create(&thread, &attr, &threadStart, &rec);
  (void)pthread_attr_destroy(&attr);
  return rc;
}

}  // namespace

bool cpuAllowed(int cpu) noexcept {
  if (cpu == kAnyCpu) return true;
  if (cpu < 0 || cpu >= CPU_SETSIZE) return false;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return false;
  return CPU_ISSET(cpu, &set) != 0;
}

Status createThread(pthread_t& thread, void* (*fn)(void*), void* arg, int priority,
                    const char* name, ThreadStart& info, int cpu) noexcept {
  info = ThreadStart{};
  StartRecord rec;
  rec.fn = fn;
  rec.arg = arg;
  rec.cpu = cpu;
  if (sem_init(&rec.ready, 0, 0) != 0) return Status::kOsError;
  int rc = EPERM;
  if (priority > 0) {
    rc = tryCreate(thread, rec, priority);
    info.fifo = rc == 0;
    info.fifoErrno = rc;
  }
  if (rc != 0) rc = tryCreate(thread, rec, 0);
  if (rc == 0) {
    // EINTR is the only failure of a wait on a valid semaphore.
    int w = 0;
    while ((w = sem_wait(&rec.ready)) != 0 && errno == EINTR) {
    }
    SYNCARM_ASSERT(w == 0);  // else `rec` could die under the new thread
    info.slackErrno = rec.slackErrno;
    info.cpuErrno = rec.cpuErrno;
  }
  (void)sem_destroy(&rec.ready);  // valid, no waiter left: cannot fail
  if (rc != 0) return Status::kOsError;
  if (info.slackErrno != 0) {
    std::fprintf(stderr,
                 "syncarm-exec: timer slack not set on %s (%s); its timed wake-ups may be "
                 "deferred by the default 50 us\n",
                 name, std::strerror(info.slackErrno));
  }
  (void)pthread_setname_np(thread, name);  // best effort: only a debugging aid
  return Status::kOk;
}

int pinSelf(int cpu) noexcept {
  if (cpu < 0 || cpu >= CPU_SETSIZE) return EINVAL;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

}  // namespace syncarm::exec
