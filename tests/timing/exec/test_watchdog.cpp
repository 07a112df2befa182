// Deadline misses and the watchdog: a control job that hangs is not done at
// its next release (deadline miss, counted, event with the late job's release
// tick); kDefaultWatchdogMisses consecutive misses trip the watchdog once,
// which forces HOLD with cause "watchdog"; when the job finally ends the
// group recovers. Lockstep, one thread per group, with a short wait bound.

#include <gtest/gtest.h>

#include "fsw/exec/exec_events.hpp"
#include "tests/timing/exec/rig.hpp"

namespace syncarm::test {
namespace {

using exec::Mode;
using exec::OverrunPolicy;
using exec::Status;
using exec::Threading;

class HangTask final : public exec::Task {
 public:
  explicit HangTask(std::uint64_t at) : m_at(at) {}
  const char* name() const noexcept override { return "hang"; }
  void step(exec::TaskContext& ctx) noexcept override {
    if (ctx.releaseIndex() == m_at) exec::sleepForNs(150'000'000);
  }

 private:
  std::uint64_t m_at;
};

struct Outcome {
  std::vector<Mode> mode;
  std::vector<exec::Event> events;
  exec::GroupHealth health;
};

Outcome runHang(OverrunPolicy controlPolicy) {
  auto table = exec::kFlightRateGroups;
  table[exec::kControl].policy = controlPolicy;
  auto rig = makeRig();
  HangTask task(20);
  EXPECT_EQ(rig->configure(table, Threading::kPerGroup, 2'000'000), Status::kOk);
  EXPECT_EQ(rig->ex.addTask(exec::kControl, task), Status::kOk);
  EXPECT_EQ(rig->ex.start(), Status::kOk);
  EXPECT_EQ(rig->ex.commandMode(Mode::kSync), Status::kOk);
  Outcome o;
  for (std::uint64_t k = 0; k < 400; ++k) {
    EXPECT_EQ(rig->clock.release(k), Status::kOk);
    o.mode.push_back(rig->ex.mode());
  }
  EXPECT_EQ(rig->ex.stop(), Status::kOk);
  o.events = rig->drainAll();
  o.health = rig->ex.health(exec::kControl);
  return o;
}

TEST(Watchdog, ConsecutiveDeadlineMissesTripItOnceAndHold) {
  const Outcome o = runHang(OverrunPolicy::kLog);
  const auto misses = withId(o.events, exec::events::kDeadlineMiss);
  ASSERT_FALSE(misses.empty());
  EXPECT_EQ(misses[0].tick, 21u);  // the job released at 20 is due at 21
  EXPECT_EQ(misses[0].a1, 20);
  EXPECT_GE(o.health.deadlineMisses, exec::kDefaultWatchdogMisses);
  const auto trips = withId(o.events, exec::events::kWatchdog);
  ASSERT_EQ(trips.size(), 1u);
  EXPECT_EQ(trips[0].tick, 20u + exec::kDefaultWatchdogMisses);
  EXPECT_EQ(trips[0].a0, exec::kControl);
  EXPECT_EQ(o.health.watchdogTrips, 1u);
  EXPECT_EQ(o.mode[22], Mode::kSync);  // kLog: the misses alone do not hold
  EXPECT_EQ(o.mode[23], Mode::kHold);
  const auto changes = withId(o.events, exec::events::kModeChange);
  ASSERT_FALSE(changes.empty());
  EXPECT_EQ(changes.back().a1,
            (static_cast<std::int32_t>(exec::ModeCause::kWatchdog) << 16) | exec::kControl);
  // The hang ended well before tick 400: the group recovered and ran again.
  EXPECT_EQ(o.health.consecutiveMisses, 0u);
  EXPECT_EQ(o.health.releases, 400u - o.health.deadlineMisses);
}

TEST(Watchdog, HoldPolicyHoldsOnTheFirstMiss) {
  const Outcome o = runHang(OverrunPolicy::kHold);
  EXPECT_EQ(o.mode[20], Mode::kSync);
  EXPECT_EQ(o.mode[21], Mode::kHold);
  const auto changes = withId(o.events, exec::events::kModeChange);
  ASSERT_FALSE(changes.empty());
  EXPECT_EQ(changes.back().tick, 21u);
  EXPECT_EQ(changes.back().a1,
            (static_cast<std::int32_t>(exec::ModeCause::kDeadlineMiss) << 16) | exec::kControl);
  EXPECT_EQ(o.health.watchdogTrips, 1u);  // it still trips (already in HOLD: no second change)
}

}  // namespace
}  // namespace syncarm::test
