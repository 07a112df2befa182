// Deadline misses and the watchdog: a control job that hangs is not done at
// its next release (deadline miss, counted, event with the late job's release
// tick); kDefaultWatchdogMisses consecutive misses trip the watchdog once,
// which forces HOLD with cause "watchdog"; when the job finally ends the
// group recovers. Lockstep, one thread per group.
// Nothing here depends on the host's speed: the hung job blocks on a gate the
// test opens after a known tick (not on a sleep), the wait bound is long
// enough for any normal job on a loaded host, and job time is declared (the
// rig's job clock: every job costs 0), so the miss ticks, the trip tick and
// the recovery tick are exact. Each hung tick costs one wait bound.

#include <gtest/gtest.h>

#include <atomic>

#include "fsw/exec/exec_events.hpp"
#include "tests/timing/exec/rig.hpp"

namespace syncarm::test {
namespace {

using exec::Mode;
using exec::OverrunPolicy;
using exec::Status;
using exec::Threading;

constexpr std::uint64_t kHangRelease = 20;  ///< control release (= tick) that hangs
constexpr std::uint64_t kOpenAfter = 24;    ///< the gate opens once tick 24 is processed
constexpr std::uint64_t kMisses = kOpenAfter - kHangRelease;  ///< ticks 21..24
/// Lockstep wait bound: far beyond a normal job's latency on a loaded host,
/// short enough that the kMisses hung ticks take about 2 s.
constexpr std::int64_t kWaitNs = 500'000'000;
static_assert(kMisses > exec::kDefaultWatchdogMisses, "the hang must outlast the trip");

/// A gate the hung job blocks on until the test opens it (futex wait, no timeout).
class Gate {
 public:
  void wait() const noexcept { m_open.wait(false, std::memory_order_acquire); }
  void open() noexcept {
    m_open.store(true, std::memory_order_release);
    m_open.notify_all();
  }

 private:
  std::atomic<bool> m_open{false};
};

class HangTask final : public exec::Task {
 public:
  HangTask(std::uint64_t at, const Gate& gate) : m_at(at), m_gate(gate) {}
  const char* name() const noexcept override { return "hang"; }
  void step(exec::TaskContext& ctx) noexcept override {
    if (ctx.releaseIndex() == m_at) m_gate.wait();
  }

 private:
  std::uint64_t m_at;
  const Gate& m_gate;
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
  Gate gate;
  HangTask task(kHangRelease, gate);
  EXPECT_EQ(rig->configure(table, Threading::kPerGroup, kWaitNs), Status::kOk);
  EXPECT_EQ(rig->ex.addTask(exec::kControl, task), Status::kOk);
  EXPECT_EQ(rig->ex.start(), Status::kOk);
  EXPECT_EQ(rig->ex.commandMode(Mode::kSync), Status::kOk);
  Outcome o;
  for (std::uint64_t k = 0; k < 400; ++k) {
    EXPECT_EQ(rig->clock.release(k), Status::kOk);
    o.mode.push_back(rig->ex.mode());
    if (k == kOpenAfter) gate.open();
  }
  gate.open();  // idempotent; stop() joins the worker, which must not still be blocked
  EXPECT_EQ(rig->ex.stop(), Status::kOk);
  o.events = rig->drainAll();
  o.health = rig->ex.health(exec::kControl);
  return o;
}

TEST(Watchdog, ConsecutiveDeadlineMissesTripItOnceAndHold) {
  const Outcome o = runHang(OverrunPolicy::kLog);
  const auto misses = withId(o.events, exec::events::kDeadlineMiss);
  ASSERT_EQ(misses.size(), kMisses);  // only the hung job: every other one made its deadline
  EXPECT_EQ(misses[0].tick, 21u);     // the job released at 20 is due at 21
  EXPECT_EQ(misses[0].a1, 20);
  for (std::size_t i = 0; i < misses.size(); ++i) {
    EXPECT_EQ(misses[i].tick, kHangRelease + 1 + i);
    EXPECT_EQ(misses[i].a0, exec::kControl);
    EXPECT_EQ(misses[i].a1, static_cast<std::int32_t>(kHangRelease));
  }
  EXPECT_GE(o.health.deadlineMisses, exec::kDefaultWatchdogMisses);
  EXPECT_EQ(o.health.deadlineMisses, kMisses);
  const auto trips = withId(o.events, exec::events::kWatchdog);
  ASSERT_EQ(trips.size(), 1u);
  EXPECT_EQ(trips[0].tick, 20u + exec::kDefaultWatchdogMisses);
  EXPECT_EQ(trips[0].a0, exec::kControl);
  EXPECT_EQ(o.health.watchdogTrips, 1u);
  EXPECT_EQ(o.mode[22], Mode::kSync);  // kLog: the misses alone do not hold
  EXPECT_EQ(o.mode[23], Mode::kHold);
  const auto changes = withId(o.events, exec::events::kModeChange);
  ASSERT_FALSE(changes.empty());
  EXPECT_EQ(changes.back().tick, 20u + exec::kDefaultWatchdogMisses);
  EXPECT_EQ(changes.back().a1,
            (static_cast<std::int32_t>(exec::ModeCause::kWatchdog) << 16) | exec::kControl);
  // The gate opened after tick 24: the hung job was retired at 25, the group
  // recovered and was released at every tick from 25 on.
  EXPECT_EQ(o.health.consecutiveMisses, 0u);
  EXPECT_EQ(o.health.releases, 400u - o.health.deadlineMisses);
  EXPECT_EQ(o.health.completions, o.health.releases - 1);  // the job of tick 399 is not retired
  EXPECT_EQ(o.health.budgetOverruns, 0u);  // a hang is a deadline fault, not a budget one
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
  EXPECT_EQ(o.health.deadlineMisses, kMisses);
  EXPECT_EQ(o.health.watchdogTrips, 1u);  // it still trips (already in HOLD: no second change)
  EXPECT_EQ(o.health.consecutiveMisses, 0u);
}

}  // namespace
}  // namespace syncarm::test
