// Zero heap allocations after start() (SPEC §7, STYLE §4): the global
// operator new / malloc counter stays at 0 over >= 10,000 ticks, with the
// synthetic mission, mode changes and throttled events, in every threading
// mode and with both time sources.

#include <gtest/gtest.h>

#include "fsw/exec/realtime_clock.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/timing/exec/rig.hpp"
#include "tests/timing/exec/synthetic_mission.hpp"

namespace syncarm::test {
namespace {

using exec::Mode;
using exec::Status;
using exec::Threading;

constexpr std::uint64_t kWarmupTicks = 100;       // every group released once
constexpr std::uint64_t kTicks = kWarmupTicks + 10'000;  // 10,000 counted

/// Reports a "bad outside input" event every release, as an I/O adapter
/// would for a stream of corrupt samples: the throttled event path runs too.
class BadInputReporter final : public exec::Task {
 public:
  explicit BadInputReporter(exec::EventSink& ev) : m_ev(ev) {}
  const char* name() const noexcept override { return "bad-input"; }
  void step(exec::TaskContext& ctx) noexcept override {
    m_ev.report(exec::event_range::kTest + 2, exec::Severity::kWarningLo,
                static_cast<std::int32_t>(ctx.tick()), 0);
  }

 private:
  exec::EventSink& m_ev;
};

void lockstepRunAllocatesNothing(Threading threading) {
  ASSERT_TRUE(allocCounterIsLive());
  auto rig = makeRig();
  auto mission = std::make_unique<SyntheticMission>(rig->log);
  ASSERT_EQ(rig->configure(exec::kFlightRateGroups, threading), Status::kOk);
  ASSERT_EQ(mission->bind(rig->ex), Status::kOk);
  BadInputReporter reporter(rig->log);
  ASSERT_EQ(rig->ex.addTask(exec::kControl, reporter), Status::kOk);
  ASSERT_EQ(rig->ex.start(), Status::kOk);
  const auto tick = [&](std::uint64_t k) {
    Mode m{};
    if (missionCommand(k, m)) (void)rig->ex.commandMode(m);  // always kOk
    if (k == 5'000) (void)rig->ex.commandMode(Mode::kHold);
    return rig->clock.release(k) == Status::kOk;
  };
  // The scope opens once every group has released (all by tick 100), so
  // every thread has started: a sanitizer runtime allocates its own
  // bookkeeping when a thread starts, which is init, not the flight loop.
  std::uint64_t k = 0;
  while (k < kWarmupTicks && tick(k)) ++k;
  std::uint64_t allocations = 0;
  {
    AllocationScope scope;
    while (k < kTicks && tick(k)) ++k;
    allocations = scope.count();
  }
  ASSERT_EQ(rig->ex.stop(), Status::kOk);
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(rig->ex.ticks(), kTicks);
  EXPECT_EQ(rig->ex.health(exec::kControl).completions, kTicks - 1);
  EXPECT_EQ(rig->ex.mode(), Mode::kHold);
  // The event path ran, was throttled, and summaries were stored.
  const auto c = rig->log.counters();
  EXPECT_GT(c.suppressed, 9'000u);
}

TEST(ZeroHeap, CounterSeesAnAllocation) {
  // Negative control: the counter is live in this binary.
  AllocationScope scope;
  auto p = std::make_unique<std::array<char, 64>>();
  EXPECT_GE(scope.count(), 1u);
  EXPECT_NE(p, nullptr);
}

TEST(ZeroHeap, LockstepSingleThread) {
  lockstepRunAllocatesNothing(Threading::kSingle);
}
TEST(ZeroHeap, LockstepPerGroupThreads) {
  lockstepRunAllocatesNothing(Threading::kPerGroup);
}

TEST(ZeroHeap, RealtimeClockPerGroupThreads) {
  // The realtime source at a 200 µs period (10,000 ticks in about 2 s): same
  // code paths as 10 ms (absolute clock_nanosleep), just faster.
  ASSERT_TRUE(allocCounterIsLive());
  auto log = std::make_unique<exec::EventLog>();
  auto clock = std::make_unique<exec::RealtimeClock>(*log, 200'000);
  auto ex = std::make_unique<exec::Executive>(*log);
  auto mission = std::make_unique<SyntheticMission>(*log);
  exec::ExecConfig cfg;
  cfg.threading = Threading::kPerGroup;
  ASSERT_EQ(ex->configure(cfg, *clock), Status::kOk);
  ASSERT_EQ(mission->bind(*ex), Status::kOk);
  ASSERT_EQ(ex->start(), Status::kOk);
  while (ex->ticks() < kWarmupTicks) exec::sleepForNs(1'000'000);  // every thread started
  std::uint64_t allocations = 0;
  {
    AllocationScope scope;
    while (ex->ticks() < kTicks) exec::sleepForNs(20'000'000);
    allocations = scope.count();
  }
  ASSERT_EQ(ex->stop(), Status::kOk);
  EXPECT_EQ(allocations, 0u);
  EXPECT_GE(ex->ticks(), kTicks);
}

}  // namespace
}  // namespace syncarm::test
