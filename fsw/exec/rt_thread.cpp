#include "fsw/exec/rt_thread.hpp"

#include <sched.h>
#include <time.h>

#include <cerrno>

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

int tryCreate(pthread_t& thread, void* (*fn)(void*), void* arg, int priority) noexcept {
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
  const int rc = pthread_create(&thread, &attr, fn, arg);
  (void)pthread_attr_destroy(&attr);
  return rc;
}

}  // namespace

Status createThread(pthread_t& thread, void* (*fn)(void*), void* arg, int priority,
                    const char* name, ThreadStart& info) noexcept {
  info = ThreadStart{};
  int rc = EPERM;
  if (priority > 0) {
    rc = tryCreate(thread, fn, arg, priority);
    info.fifo = rc == 0;
    info.fifoErrno = rc;
  }
  if (rc != 0) rc = tryCreate(thread, fn, arg, 0);
  if (rc != 0) return Status::kOsError;
  (void)pthread_setname_np(thread, name);  // best effort: only a debugging aid
  return Status::kOk;
}

}  // namespace syncarm::exec
