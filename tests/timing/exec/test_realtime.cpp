// The realtime time source: every tick released in order at a 1 ms period,
// every group released as often as its divisor says, and health filled in.
// No wall-time assertion: only counts that must add up whatever the host's
// load (real CLOCK_MONOTONIC job time, nothing injected: this is the flight
// clock). Whether a loaded host met a deadline is never asserted: a
// per-group job may be late (a miss) at any due tick; in one thread it cannot.

#include <gtest/gtest.h>

#include <sys/prctl.h>

#include "fsw/exec/realtime_clock.hpp"
#include "fsw/exec/rt_thread.hpp"
#include "tests/timing/exec/rig.hpp"
#include "tests/timing/exec/synthetic_mission.hpp"

namespace syncarm::test {
namespace {

using exec::Status;
using exec::Threading;

class RealtimeRun : public ::testing::TestWithParam<Threading> {};

TEST_P(RealtimeRun, ReleasesEveryGroupOnItsTicks) {
  auto log = std::make_unique<exec::EventLog>();
  auto clock = std::make_unique<exec::RealtimeClock>(*log, 1'000'000);
  auto ex = std::make_unique<exec::Executive>(*log);
  auto mission = std::make_unique<SyntheticMission>(*log);
  exec::ExecConfig cfg;
  cfg.threading = GetParam();
  ASSERT_EQ(ex->configure(cfg, *clock), Status::kOk);
  ASSERT_EQ(mission->bind(*ex), Status::kOk);
  ASSERT_EQ(ex->start(), Status::kOk);
  while (ex->ticks() < 600) exec::sleepForNs(5'000'000);
  ASSERT_EQ(ex->stop(), Status::kOk);
  const std::uint64_t n = ex->ticks();
  ASSERT_GE(n, 600u);
  // Group g was due (n - offset + divisor - 1) / divisor times in ticks 0..n-1;
  // each due tick released a job, was a deadline miss or was a skipped release.
  for (std::size_t g = 0; g < ex->groupCount(); ++g) {
    const auto& spec = exec::kFlightRateGroups[g];
    const std::uint64_t dueTicks = (n - spec.offset + spec.divisor - 1) / spec.divisor;
    const auto& h = ex->health(g);
    EXPECT_EQ(h.releases + h.deadlineMisses + h.skippedReleases, dueTicks) << spec.name;
    // A group is released again only once its job was retired, so at most the
    // last job is not retired (it is, when an overrun skipped the last due tick).
    EXPECT_GE(h.releases, 1u) << spec.name;
    EXPECT_LE(h.completions, h.releases) << spec.name;
    EXPECT_GE(h.completions + 1, h.releases) << spec.name;
    // Inline jobs end within their own tick, so each is done at its deadline.
    if (GetParam() == Threading::kSingle) {
      EXPECT_EQ(h.deadlineMisses, 0u) << spec.name;
    }
    EXPECT_EQ(h.exec.count, h.completions) << spec.name;
    if (h.completions > 0) {
      EXPECT_LE(h.exec.minNs, h.exec.maxNs) << spec.name;
    }
    EXPECT_EQ(ex->releaseJitter(g).count(), h.completions);
  }
  EXPECT_EQ(ex->driverJitter().count(), n);
  EXPECT_EQ(ex->health(exec::kControl).taskCount, 2u);
  EXPECT_STREQ(ex->health(exec::kControl).tasks[0].name, "plant");
}

TEST(RealtimeClock, PhaseIsCheckedAndPutsTickZeroOnIt) {
  exec::EventLog log;
  constexpr std::int64_t kPeriodNs = 2'000'000;
  exec::RealtimeClock clock(log, kPeriodNs);
  EXPECT_EQ(clock.setPhase(-2), Status::kBadConfig);
  EXPECT_EQ(clock.setPhase(kPeriodNs), Status::kBadConfig);
  EXPECT_EQ(clock.setPhase(-1), Status::kOk);  // no phase: first wait + one period
  EXPECT_EQ(clock.setPhase(kPeriodNs - 1), Status::kOk);
  constexpr std::int64_t kPhaseNs = 700'000;
  ASSERT_EQ(clock.setPhase(kPhaseNs), Status::kOk);
  ASSERT_EQ(clock.prepare(), Status::kOk);
  EXPECT_EQ(clock.firstTickNs(), 0);  // set by the first wait, not by prepare()
  const std::int64_t before = exec::monotonicNs();
  exec::TickRelease r{};
  ASSERT_EQ(clock.waitNextTick(r), Status::kOk);
  EXPECT_EQ(r.tick, 0u);
  EXPECT_EQ(clock.firstTickNs() % kPeriodNs, kPhaseNs);  // on the asked phase of the grid
  EXPECT_GE(clock.firstTickNs(), before + kPeriodNs);    // at least a period after the wait began
  EXPECT_LT(clock.firstTickNs(), before + 2 * kPeriodNs + 1'000'000);
  clock.requestStop();
}

void* readOwnSlack(void* out) {
  *static_cast<long*>(out) = static_cast<long>(prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0));
  return nullptr;
}

TEST(RtThread, EveryThreadRunsWithOneNanosecondTimerSlack) {
  // SCHED_OTHER threads inherit 50 us of slack by default; the executive's
  // threads ask for 1 ns whatever their policy (SCHED_FIFO ignores slack).
  long slack = -2;
  pthread_t t{};
  exec::ThreadStart info{};
  ASSERT_EQ(exec::createThread(t, &readOwnSlack, &slack, 0, "slack-test", info), Status::kOk);
  ASSERT_EQ(pthread_join(t, nullptr), 0);
  EXPECT_EQ(info.slackErrno, 0);
  EXPECT_EQ(slack, 1);
}

INSTANTIATE_TEST_SUITE_P(Threading, RealtimeRun,
                         ::testing::Values(Threading::kSingle, Threading::kPerGroup),
                         threadingName);

}  // namespace
}  // namespace syncarm::test
