// syncarm-jitter: runs the executive on the realtime time source with the
// synthetic mission on the flight rate-group table and prints release-jitter
// percentiles (control group; driver wake-up) for tests/timing/jitter.sh.
//
//   syncarm-jitter [--seconds N] [--period-us P] [--threading single|per-group]
//                  [--no-rt] [--phase-us U] [--at-second] [--histogram FILE] [--cpu C]
//
// --cpu pins every executive thread to CPU C from inside (ExecConfig::cpus,
// pinAllTo); jitter.sh pins the whole process with taskset instead.
// --no-rt asks for no SCHED_FIFO (what a container that refuses it gets).
// --phase-us puts the ticks U µs after each multiple of the period on
// CLOCK_MONOTONIC (RealtimeClock::setPhase), so jitter.sh can run cyclictest
// (--secaligned) beside it half a frame away: both then see the same host.
// --at-second starts the executive at the next full second of CLOCK_MONOTONIC
// by cyclictest's rule for --secaligned (the one after if less than 0.1 s is
// left), so a cyclictest launched at the same moment covers the same seconds.
// --histogram writes both histograms in cyclictest's -h format (one line per
// 1 µs bin: "<floor µs> <control count> <driver count>", then "# Max
// Latencies:"), so jitter.sh can merge runs and rank them exactly like
// cyclictest's. A control release lost to a deadline miss (or skipped) counts
// there as an overflow: cyclictest counts every period, however late, while
// the executive's own histogram holds only the jobs that ran. Also prints, per thread, the page
// faults and context switches taken in steady state (after the first second) and its timer slack,
// and the late-tick / deadline-miss events with their ticks.
//
// Exit code 0 on a completed run, 1 on bad arguments or a start failure.

#include <dirent.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "fsw/exec/exec_events.hpp"
#include "fsw/exec/realtime_clock.hpp"
#include "tests/timing/exec/synthetic_mission.hpp"

namespace {

using syncarm::exec::JitterHistogram;

struct Args {
  double seconds = 60.0;
  long periodUs = 10'000;
  syncarm::exec::Threading threading = syncarm::exec::Threading::kPerGroup;
  bool realtime = true;
  long phaseUs = -1;
  bool atSecond = false;
  const char* histogram = nullptr;
  int cpu = syncarm::exec::kAnyCpu;
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const bool hasValue = i + 1 < argc;
    if (std::strcmp(argv[i], "--seconds") == 0 && hasValue) {
      a.seconds = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--period-us") == 0 && hasValue) {
      a.periodUs = std::atol(argv[++i]);
    } else if (std::strcmp(argv[i], "--phase-us") == 0 && hasValue) {
      a.phaseUs = std::atol(argv[++i]);
    } else if (std::strcmp(argv[i], "--histogram") == 0 && hasValue) {
      a.histogram = argv[++i];
    } else if (std::strcmp(argv[i], "--cpu") == 0 && hasValue) {
      a.cpu = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--at-second") == 0) {
      a.atSecond = true;
    } else if (std::strcmp(argv[i], "--no-rt") == 0) {
      a.realtime = false;
    } else if (std::strcmp(argv[i], "--threading") == 0 && hasValue) {
      const char* t = argv[++i];
      if (std::strcmp(t, "single") == 0) {
        a.threading = syncarm::exec::Threading::kSingle;
      } else if (std::strcmp(t, "per-group") == 0) {
        a.threading = syncarm::exec::Threading::kPerGroup;
      } else {
        return false;
      }
    } else {
      return false;
    }
  }
  return a.seconds > 0.0 && a.periodUs > 0 && a.phaseUs >= -1 && a.phaseUs < a.periodUs;
}

void printHistogram(const char* what, const JitterHistogram& h) {
  std::printf("%-22s n=%llu p50=%.1f us p99=%.1f us max=%.1f us overflow=%llu\n", what,
              static_cast<unsigned long long>(h.count()), h.percentileNs(0.50) / 1e3,
              h.percentileNs(0.99) / 1e3, h.maxNs() / 1e3,
              static_cast<unsigned long long>(h.overflow()));
}

// Per-bin counts (bin = floor(ns / 1 µs), as cyclictest counts) recovered from
// the histogram's exact rank query: the sample of rank k is in the bin whose
// upper edge percentileNs returns (or, in the top bin, the max itself).
void binsOf(const JitterHistogram& h, std::unique_ptr<unsigned long long[]>& bins,
            std::size_t nBins, unsigned long long& overflow) {
  bins = std::make_unique<unsigned long long[]>(nBins);
  overflow = 0;
  const double n = static_cast<double>(h.count());
  for (std::uint64_t k = 1; k <= h.count(); ++k) {
    const std::int64_t v = h.percentileNs((static_cast<double>(k) - 0.5) / n);
    const std::int64_t bin = v == h.maxNs() ? v / 1000 : v / 1000 - 1;
    if (bin >= static_cast<std::int64_t>(nBins)) {
      ++overflow;
    } else {
      ++bins[static_cast<std::size_t>(bin)];
    }
  }
}

// `lost`: control releases that never ran (deadline misses, skipped
// releases); they are ranked with the overflow, later than any measured one.
bool writeHistograms(const char* path, const JitterHistogram& control,
                     const JitterHistogram& driver, unsigned long long lost) {
  constexpr std::size_t kBins = syncarm::exec::kJitterBins;
  std::unique_ptr<unsigned long long[]> c, d;
  unsigned long long cOver = 0, dOver = 0;
  binsOf(control, c, kBins, cOver);
  binsOf(driver, d, kBins, dOver);
  cOver += lost;
  std::FILE* f = std::fopen(path, "w");
  if (f == nullptr) return false;
  for (std::size_t i = 0; i < kBins; ++i) std::fprintf(f, "%06zu %06llu %06llu\n", i, c[i], d[i]);
  std::fprintf(f, "# Histogram Overflows: %05llu %05llu\n", cOver, dOver);
  std::fprintf(f, "# Max Latencies: %05lld %05lld\n",
               static_cast<long long>(control.maxNs() / 1000),
               static_cast<long long>(driver.maxNs() / 1000));
  return std::fclose(f) == 0;
}

/// One thread's scheduling counters from /proc (the tool's own threads).
struct ThreadStat {
  int tid = 0;
  char comm[32] = {};
  unsigned long minflt = 0, majflt = 0, nvcsw = 0, nivcsw = 0;
  long slackNs = -1;  ///< -1: unreadable (another thread's needs CAP_SYS_NICE)
};
constexpr std::size_t kMaxThreads = 16;

bool readThread(int tid, ThreadStat& t) {
  char path[96];
  std::snprintf(path, sizeof path, "/proc/self/task/%d/stat", tid);
  std::FILE* f = std::fopen(path, "r");
  if (f == nullptr) return false;
  // Fields 10 (minflt) and 12 (majflt) follow the parenthesised comm.
  const int got = std::fscanf(f, "%*d (%31[^)]) %*c %*d %*d %*d %*d %*d %*u %lu %*u %lu", t.comm,
                              &t.minflt, &t.majflt);
  std::fclose(f);
  std::snprintf(path, sizeof path, "/proc/self/task/%d/status", tid);
  if ((f = std::fopen(path, "r")) != nullptr) {
    char line[128];
    while (std::fgets(line, sizeof line, f) != nullptr) {
      (void)std::sscanf(line, "voluntary_ctxt_switches: %lu", &t.nvcsw);
      (void)std::sscanf(line, "nonvoluntary_ctxt_switches: %lu", &t.nivcsw);
    }
    std::fclose(f);
  }
  std::snprintf(path, sizeof path, "/proc/%d/timerslack_ns", tid);
  if ((f = std::fopen(path, "r")) != nullptr) {
    if (std::fscanf(f, "%ld", &t.slackNs) != 1) t.slackNs = -1;
    std::fclose(f);
  }
  t.tid = tid;
  return got == 3;
}

std::size_t snapshot(ThreadStat* out) {
  std::size_t n = 0;
  DIR* d = opendir("/proc/self/task");
  if (d == nullptr) return 0;
  for (dirent* e = readdir(d); e != nullptr && n < kMaxThreads; e = readdir(d)) {
    const int tid = std::atoi(e->d_name);
    if (tid > 0 && readThread(tid, out[n])) ++n;
  }
  closedir(d);
  return n;
}

void printThreadDeltas(const ThreadStat* a, std::size_t na, const ThreadStat* b, std::size_t nb,
                       double seconds) {
  std::printf(
      "steady state (%.0f s): per thread minor/major faults, voluntary/involuntary "
      "switches, timer slack\n",
      seconds);
  for (std::size_t j = 0; j < nb; ++j) {
    for (std::size_t i = 0; i < na; ++i) {
      if (a[i].tid != b[j].tid) continue;
      char slack[32] = "n/a";
      if (b[j].slackNs >= 0) std::snprintf(slack, sizeof slack, "%ld ns", b[j].slackNs);
      std::printf("  thread %-12s faults %lu/%lu switches %lu/%lu slack %s\n", b[j].comm,
                  b[j].minflt - a[i].minflt, b[j].majflt - a[i].majflt, b[j].nvcsw - a[i].nvcsw,
                  b[j].nivcsw - a[i].nivcsw, slack);
    }
  }
}

void printLateEvents(syncarm::exec::EventLog& log) {
  namespace ev = syncarm::exec::events;
  syncarm::exec::Event buf[syncarm::exec::kEventLogCapacity];
  const std::size_t n = log.drain(buf);
  int shown = 0;
  for (std::size_t i = 0; i < n && shown < 12; ++i) {
    if (buf[i].id != ev::kTickLate && buf[i].id != ev::kDeadlineMiss) continue;
    char line[160];
    std::printf("  event %s\n", syncarm::exec::formatEvent(buf[i], line));
    ++shown;
  }
}

}  // namespace

int main(int argc, char** argv) {
  namespace ex = syncarm::exec;
  Args args;
  if (!parse(argc, argv, args)) {
    std::fprintf(stderr,
                 "usage: syncarm-jitter [--seconds N] [--period-us P] "
                 "[--threading single|per-group] [--no-rt] [--phase-us U] [--at-second] "
                 "[--histogram FILE] [--cpu C]\n");
    return 1;
  }
  auto log = std::make_unique<ex::EventLog>();
  auto clock = std::make_unique<ex::RealtimeClock>(*log, args.periodUs * 1000);
  auto exec = std::make_unique<ex::Executive>(*log);
  auto mission = std::make_unique<syncarm::test::SyntheticMission>(*log);
  ThreadStat a[kMaxThreads];
  ThreadStat b[kMaxThreads];
  ex::ExecConfig cfg;
  cfg.threading = args.threading;
  cfg.realtimePriority = args.realtime;
  cfg.cpus = ex::pinAllTo(args.cpu);
  const auto ticks =
      static_cast<std::uint64_t>(args.seconds * 1e6 / static_cast<double>(args.periodUs));
  const std::uint64_t warm = ticks / 10 < 100 ? ticks / 10 : 100;
  if (args.atSecond) {
    constexpr std::int64_t kSecond = 1'000'000'000;
    const std::int64_t now = ex::monotonicNs();
    ex::sleepUntilNs((now / kSecond + (now % kSecond > 900'000'000 ? 2 : 1)) * kSecond);
  }
  const ex::Status configured = exec->configure(cfg, *clock);
  if (clock->setPhase(args.phaseUs < 0 ? -1 : args.phaseUs * 1000) != ex::Status::kOk ||
      configured != ex::Status::kOk || mission->bind(*exec) != ex::Status::kOk) {
    std::fprintf(stderr, "syncarm-jitter: executive failed to configure (%s)\n",
                 ex::toString(configured));
    return 1;
  }
  const std::int64_t startCall = ex::monotonicNs();
  const ex::Status started = exec->start();
  const std::int64_t startDone = ex::monotonicNs();
  if (started != ex::Status::kOk) {
    std::fprintf(stderr, "syncarm-jitter: executive failed to start (%s)\n", ex::toString(started));
    return 1;
  }
  (void)exec->commandMode(ex::Mode::kSync);  // always kOk
  while (exec->ticks() < warm) ex::sleepForNs(100'000'000);
  const std::size_t na = snapshot(a);
  while (exec->ticks() < ticks) ex::sleepForNs(100'000'000);
  const std::size_t nb = snapshot(b);
  (void)exec->stop();  // kOk: it is running
  std::printf(
      "syncarm-jitter: realtime, %s, period %ld us (phase %lld us), %llu ticks, SCHED_FIFO %s "
      "(driver prio %d), mlockall %s, late ticks %llu\n",
      args.threading == ex::Threading::kSingle ? "single thread" : "one thread per group",
      args.periodUs, static_cast<long long>(clock->firstTickNs() % (args.periodUs * 1000) / 1000),
      static_cast<unsigned long long>(exec->ticks()),
      !args.realtime                    ? "not asked"
      : exec->realtimePriorityGranted() ? "granted"
                                        : "REFUSED",
      exec->driverPriority(), clock->memoryLocked() ? "ok" : "refused",
      static_cast<unsigned long long>(clock->lateTicks()));
  std::printf("start() took %.1f ms; tick 0 was due %.1f ms after start() was called\n",
              static_cast<double>(startDone - startCall) / 1e6,
              static_cast<double>(clock->firstTickNs() - startCall) / 1e6);
  printHistogram("control release", exec->releaseJitter(ex::kControl));
  printHistogram("driver wake-up", exec->driverJitter());
  for (std::size_t g = 0; g < exec->groupCount(); ++g) {
    const auto& h = exec->health(g);
    std::printf(
        "group %-9s exec min/mean/max %.1f/%.1f/%.1f us, overruns %llu, misses %llu, skipped "
        "%llu\n",
        ex::kFlightRateGroups[g].name, h.exec.minNs / 1e3, h.exec.meanNs() / 1e3,
        h.exec.maxNs / 1e3, static_cast<unsigned long long>(h.budgetOverruns),
        static_cast<unsigned long long>(h.deadlineMisses),
        static_cast<unsigned long long>(h.skippedReleases));
  }
  printThreadDeltas(a, na, b, nb, static_cast<double>(ticks - warm) * args.periodUs / 1e6);
  printLateEvents(*log);
  const auto& ch = exec->health(ex::kControl);
  const unsigned long long lost = ch.deadlineMisses + ch.skippedReleases;
  std::printf("control releases lost (deadline misses, skips): %llu\n", lost);
  if (args.histogram != nullptr &&
      !writeHistograms(args.histogram, exec->releaseJitter(ex::kControl), exec->driverJitter(),
                       lost)) {
    std::fprintf(stderr, "syncarm-jitter: cannot write %s\n", args.histogram);
    return 1;
  }
  const auto& c = exec->releaseJitter(ex::kControl);
  std::printf("RESULT p50_us=%.1f p99_us=%.1f max_us=%.1f\n", c.percentileNs(0.50) / 1e3,
              c.percentileNs(0.99) / 1e3, c.maxNs() / 1e3);
  return 0;
}
