// syncarm-jitter: runs the executive on the realtime time source with the
// synthetic mission on the flight rate-group table and prints release-jitter
// percentiles (control group; driver wake-up) for tests/timing/jitter.sh.
//
//   syncarm-jitter [--seconds N] [--period-us P] [--threading single|per-group]
//
// Exit code 0 on a completed run, 1 on bad arguments or a start failure.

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
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const bool hasValue = i + 1 < argc;
    if (std::strcmp(argv[i], "--seconds") == 0 && hasValue) {
      a.seconds = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--period-us") == 0 && hasValue) {
      a.periodUs = std::atol(argv[++i]);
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
  return a.seconds > 0.0 && a.periodUs > 0;
}

void printHistogram(const char* what, const JitterHistogram& h) {
  std::printf("%-22s n=%llu p50=%.1f us p99=%.1f us max=%.1f us overflow=%llu\n", what,
              static_cast<unsigned long long>(h.count()), h.percentileNs(0.50) / 1e3,
              h.percentileNs(0.99) / 1e3, h.maxNs() / 1e3,
              static_cast<unsigned long long>(h.overflow()));
}

}  // namespace

int main(int argc, char** argv) {
  namespace ex = syncarm::exec;
  Args args;
  if (!parse(argc, argv, args)) {
    std::fprintf(stderr,
                 "usage: syncarm-jitter [--seconds N] [--period-us P] "
                 "[--threading single|per-group]\n");
    return 1;
  }
  auto log = std::make_unique<ex::EventLog>();
  auto clock = std::make_unique<ex::RealtimeClock>(*log, args.periodUs * 1000);
  auto exec = std::make_unique<ex::Executive>(*log);
  auto mission = std::make_unique<syncarm::test::SyntheticMission>(*log);
  ex::ExecConfig cfg;
  cfg.threading = args.threading;
  const auto ticks =
      static_cast<std::uint64_t>(args.seconds * 1e6 / static_cast<double>(args.periodUs));
  if (exec->configure(cfg, *clock) != ex::Status::kOk || mission->bind(*exec) != ex::Status::kOk ||
      exec->start() != ex::Status::kOk) {
    std::fprintf(stderr, "syncarm-jitter: executive failed to start\n");
    return 1;
  }
  (void)exec->commandMode(ex::Mode::kSync);  // always kOk
  while (exec->ticks() < ticks) ex::sleepForNs(100'000'000);
  (void)exec->stop();  // kOk: it is running
  std::printf(
      "syncarm-jitter: realtime, %s, period %ld us, %llu ticks, SCHED_FIFO %s (driver prio %d), "
      "mlockall %s, late ticks %llu\n",
      args.threading == ex::Threading::kSingle ? "single thread" : "one thread per group",
      args.periodUs, static_cast<unsigned long long>(exec->ticks()),
      exec->realtimePriorityGranted() ? "granted" : "REFUSED", exec->driverPriority(),
      clock->memoryLocked() ? "ok" : "refused",
      static_cast<unsigned long long>(clock->lateTicks()));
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
  const auto& c = exec->releaseJitter(ex::kControl);
  std::printf("RESULT p50_us=%.1f p99_us=%.1f max_us=%.1f\n", c.percentileNs(0.50) / 1e3,
              c.percentileNs(0.99) / 1e3, c.maxNs() / 1e3);
  return 0;
}
