// syncarm-handoff: the latency of one rate-group hand-off, the PI condvar the
// executive used before issue 30 against FutexWord (fsw/exec/futex_word.hpp),
// in one run, alternating blocks.
//
//   syncarm-handoff [--blocks B] [--samples N] [--period-us P] [--cpu C] [--no-rt]
//
// As in the realtime executive: a "driver" thread (SCHED_FIFO 81 where
// permitted) stamps CLOCK_MONOTONIC, posts, and sleeps to its next period; a
// "worker" (SCHED_FIFO 80) on the same CPU (--cpu, default 0: createThread's
// pin) stamps when it wakes. The figure is worker stamp - driver stamp: the
// post, the driver going to sleep, the switch and the worker's return from
// its wait, which is what control release - driver wake-up measures in
// syncarm-jitter (docs/executive.md). `condvar` is the pre-issue-30 code of
// rate_group.cpp (post: lock, set, unlock, signal; wait: lock, wait while
// not set, clear, unlock; PI mutex, CLOCK_MONOTONIC condvar), kept here as
// the reference. Prints per mechanism the median of the block p50s and p99s
// and the pooled p50/p99/max, µs. A benchmark, not a test (STYLE §13).

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "fsw/exec/futex_word.hpp"
#include "fsw/exec/rt_thread.hpp"

namespace {

namespace ex = syncarm::exec;

/// The rate group's go signal before issue 30 (rate_group.cpp at 6c6c991).
class CondvarGo {
 public:
  CondvarGo() {
    pthread_mutexattr_t ma;
    pthread_mutexattr_init(&ma);
    pthread_mutexattr_setprotocol(&ma, PTHREAD_PRIO_INHERIT);
    pthread_mutex_init(&m_mutex, &ma);
    pthread_mutexattr_destroy(&ma);
    pthread_condattr_t ca;
    pthread_condattr_init(&ca);
    pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
    pthread_cond_init(&m_cond, &ca);
    pthread_condattr_destroy(&ca);
  }
  void post(bool quit) {
    pthread_mutex_lock(&m_mutex);
    (quit ? m_quit : m_go) = true;
    pthread_mutex_unlock(&m_mutex);
    pthread_cond_signal(&m_cond);
  }
  bool wait() {  // false: quit
    pthread_mutex_lock(&m_mutex);
    while (!m_go && !m_quit) pthread_cond_wait(&m_cond, &m_mutex);
    const bool go = m_go;
    m_go = false;
    pthread_mutex_unlock(&m_mutex);
    return go;
  }

 private:
  pthread_mutex_t m_mutex;
  pthread_cond_t m_cond;
  bool m_go = false;
  bool m_quit = false;
};

/// The rate group's go signal since issue 30 (rate_group.cpp).
class FutexGo {
 public:
  void post(bool quit) { m_word.store(quit ? 2 : 1); }
  bool wait() {
    if (m_word.waitWhile(0, ex::FutexWord::kForever) == 2) return false;
    return m_word.compareExchange(1, 0);
  }

 private:
  ex::FutexWord m_word{0};
};

template <class Go>
struct Pair {
  Go go;
  std::atomic<std::int64_t> stamp{0};  ///< driver's stamp, written before post
  std::atomic<bool> ack{false};        ///< the worker has recorded the sample
  std::vector<std::int64_t> samples;   ///< worker-written, sized before start

  static void* worker(void* self) {
    auto& p = *static_cast<Pair*>(self);
    std::size_t i = 0;
    while (p.go.wait()) {
      const std::int64_t now = ex::monotonicNs();
      if (i < p.samples.size()) p.samples[i++] = now - p.stamp.load(std::memory_order_relaxed);
      p.ack.store(true, std::memory_order_release);
    }
    return nullptr;
  }
};

struct Args {
  int blocks = 10;
  int samples = 2000;
  long periodUs = 1000;
  int cpu = 0;
  bool rt = true;
};

/// One block of `a.samples` hand-offs with `Go`; returns the samples, ns.
template <class Go>
std::vector<std::int64_t> block(const Args& a, bool& fifo) {
  Pair<Go> p;
  p.samples.assign(static_cast<std::size_t>(a.samples), 0);
  pthread_t w{};
  ex::ThreadStart info{};
  if (ex::createThread(w, &Pair<Go>::worker, &p, a.rt ? 80 : 0, "handoff-worker", info, a.cpu) !=
          ex::Status::kOk ||
      info.cpuErrno != 0) {
    std::fprintf(stderr, "syncarm-handoff: worker not started on CPU %d\n", a.cpu);
    std::exit(1);
  }
  fifo = info.fifo;
  const std::int64_t periodNs = a.periodUs * 1000;
  std::int64_t next = ex::monotonicNs() + periodNs;
  for (int i = 0; i < a.samples; ++i) {
    ex::sleepUntilNs(next);
    p.ack.store(false, std::memory_order_relaxed);
    p.stamp.store(ex::monotonicNs(), std::memory_order_relaxed);
    p.go.post(false);  // orders the stamp before the worker's read
    next += periodNs;
    ex::sleepUntilNs(next - periodNs / 2);  // the worker runs while this thread sleeps
    while (!p.ack.load(std::memory_order_acquire)) ex::sleepForNs(50'000);
  }
  p.go.post(true);
  pthread_join(w, nullptr);
  return p.samples;
}

double pct(std::vector<std::int64_t> v, double q) {
  std::sort(v.begin(), v.end());
  return static_cast<double>(v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]) /
         1e3;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Tally {
  std::vector<double> p50, p99;
  std::vector<std::int64_t> all;
  void add(const std::vector<std::int64_t>& s) {
    p50.push_back(pct(s, 0.50));
    p99.push_back(pct(s, 0.99));
    all.insert(all.end(), s.begin(), s.end());
  }
  void print(const char* name) const {
    std::printf(
        "%-8s blocks %zu: block p50 median %.1f (range %.1f..%.1f), block p99 median %.1f; "
        "pooled p50 %.1f p99 %.1f max %.1f us\n",
        name, p50.size(), median(p50), *std::min_element(p50.begin(), p50.end()),
        *std::max_element(p50.begin(), p50.end()), median(p99), pct(all, 0.50), pct(all, 0.99),
        pct(all, 1.0));
  }
};

/// The driver side: the calling thread, at FIFO 81 and on the worker's CPU.
struct DriverArgs {
  Args a;
  bool fifo = false;
  Tally condvar, futex;
};

void* driverMain(void* p) {
  auto& d = *static_cast<DriverArgs*>(p);
  d.fifo = true;
  bool fifo = false;
  auto condvar = [&] {
    d.condvar.add(block<CondvarGo>(d.a, fifo));
    d.fifo = d.fifo && fifo;
  };
  auto futex = [&] {
    d.futex.add(block<FutexGo>(d.a, fifo));
    d.fifo = d.fifo && fifo;
  };
  for (int b = 0; b < d.a.blocks; ++b) {
    // Alternate which goes first, so neither always follows the other.
    if (b % 2 == 0) {
      condvar();
      futex();
    } else {
      futex();
      condvar();
    }
  }
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  DriverArgs d;
  for (int i = 1; i < argc; ++i) {
    const bool v = i + 1 < argc;
    if (std::strcmp(argv[i], "--blocks") == 0 && v) {
      d.a.blocks = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--samples") == 0 && v) {
      d.a.samples = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--period-us") == 0 && v) {
      d.a.periodUs = std::atol(argv[++i]);
    } else if (std::strcmp(argv[i], "--cpu") == 0 && v) {
      d.a.cpu = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--no-rt") == 0) {
      d.a.rt = false;
    } else {
      std::fprintf(stderr,
                   "usage: syncarm-handoff [--blocks B] [--samples N] [--period-us P] [--cpu C] "
                   "[--no-rt]\n");
      return 1;
    }
  }
  if (d.a.blocks < 1 || d.a.samples < 1 || d.a.periodUs < 100) return 1;
  pthread_t t{};
  ex::ThreadStart info{};
  if (ex::createThread(t, &driverMain, &d, d.a.rt ? 81 : 0, "handoff-driver", info, d.a.cpu) !=
          ex::Status::kOk ||
      info.cpuErrno != 0) {
    std::fprintf(stderr, "syncarm-handoff: driver not started on CPU %d\n", d.a.cpu);
    return 1;
  }
  pthread_join(t, nullptr);
  std::printf(
      "syncarm-handoff: CPU %d, period %ld us, %d blocks x %d samples each, SCHED_FIFO %s\n",
      d.a.cpu, d.a.periodUs, d.a.blocks, d.a.samples,
      !d.a.rt ? "not asked" : (d.fifo && info.fifo ? "granted" : "REFUSED"));
  d.condvar.print("condvar");
  d.futex.print("futex");
  std::printf("RESULT condvar_p50_us=%.1f futex_p50_us=%.1f\n", median(d.condvar.p50),
              median(d.futex.p50));
  return 0;
}
