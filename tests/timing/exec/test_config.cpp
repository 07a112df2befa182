// Configuration and lifecycle statuses: inconsistent tables are refused,
// capacities report kFull, calls in the wrong state kWrongState, a port gets
// one writer, and a lockstep tick out of sequence is refused and logged.

#include <gtest/gtest.h>

#include "fsw/exec/exec_events.hpp"
#include "fsw/exec/rt_thread.hpp"
#include "tests/timing/exec/rig.hpp"

namespace syncarm::test {
namespace {

using exec::OverrunPolicy;
using exec::RateGroupSpec;
using exec::Status;

TEST(RateGroupTable, FlightTableMatchesSpec) {
  const auto& t = exec::kFlightRateGroups;
  EXPECT_STREQ(t[exec::kControl].name, "control");
  EXPECT_EQ(t[exec::kControl].divisor, 1u);
  EXPECT_EQ(t[exec::kGuidance].divisor, 30u);
  EXPECT_EQ(t[exec::kHealth].divisor, 10u);
  EXPECT_EQ(t[exec::kTelemetry].divisor, 100u);
  EXPECT_EQ(exec::kMinorFrameNs, 10'000'000);
  // Rate-monotonic: a shorter period never has a lower priority.
  for (const auto& a : t) {
    for (const auto& b : t) {
      if (a.divisor < b.divisor) {
        EXPECT_GT(a.priority, b.priority) << a.name << " vs " << b.name;
      }
    }
  }
}

TEST(RateGroupTable, FlightVariantsDifferOnlyInTheGuidanceDeadlineAndPolicy) {
  for (std::uint32_t d = 1; d <= 30; ++d) {
    const auto t = exec::flightRateGroups(d);
    EXPECT_TRUE(exec::isValidTable(t)) << "D = " << d;
    EXPECT_EQ(exec::deadlineTicks(t[exec::kGuidance]), d);
    EXPECT_EQ(t[exec::kGuidance].divisor, exec::kGuidancePeriodTicks);
    for (std::size_t g = 0; g < t.size(); ++g) {
      EXPECT_EQ(t[g].divisor, exec::kFlightRateGroups[g].divisor);
      EXPECT_EQ(t[g].priority, exec::kFlightRateGroups[g].priority);
      if (g != exec::kGuidance) {
        EXPECT_EQ(t[g].deadline, exec::kFlightRateGroups[g].deadline);
      }
    }
  }
  EXPECT_EQ(exec::deadlineTicks(exec::kFlightRateGroups[exec::kGuidance]),
            exec::kDefaultGuidanceDeadline);
  const auto logged = exec::withPolicy(exec::kFlightRateGroups, OverrunPolicy::kLog);
  for (const RateGroupSpec& g : logged) EXPECT_EQ(g.policy, OverrunPolicy::kLog);
}

TEST(RateGroupTable, InconsistentTablesAreRefused) {
  const RateGroupSpec ok{"g", 10, 0, 10, 1'000, OverrunPolicy::kLog};
  auto with = [&](auto edit) {
    std::array<RateGroupSpec, 2> t{ok, ok};
    t[1].priority = 11;
    edit(t[1]);
    return t;
  };
  EXPECT_TRUE(exec::isValidTable(with([](RateGroupSpec&) {})));
  EXPECT_FALSE(exec::isValidTable(with([](RateGroupSpec& g) { g.divisor = 0; })));
  EXPECT_FALSE(exec::isValidTable(with([](RateGroupSpec& g) { g.offset = 10; })));
  EXPECT_FALSE(exec::isValidTable(with([](RateGroupSpec& g) { g.budgetUs = 100'001; })));
  EXPECT_FALSE(exec::isValidTable(with([](RateGroupSpec& g) { g.budgetUs = 0; })));
  EXPECT_FALSE(exec::isValidTable(with([](RateGroupSpec& g) { g.priority = 10; })));  // duplicate
  EXPECT_FALSE(exec::isValidTable(with([](RateGroupSpec& g) { g.priority = 95; })));
  EXPECT_FALSE(exec::isValidTable(with([](RateGroupSpec& g) { g.name = nullptr; })));
  EXPECT_FALSE(exec::isValidTable(std::span<const RateGroupSpec>{}));
  // The LET deadline: 1..divisor (0: the divisor), and the budget fits it.
  EXPECT_TRUE(exec::isValidTable(with([](RateGroupSpec& g) { g.deadline = 10; })));
  EXPECT_TRUE(exec::isValidTable(with([](RateGroupSpec& g) { g.deadline = 1; })));
  EXPECT_FALSE(exec::isValidTable(with([](RateGroupSpec& g) { g.deadline = 11; })));
  EXPECT_FALSE(exec::isValidTable(with([](RateGroupSpec& g) {
    g.deadline = 1;
    g.budgetUs = 10'001;  // more than one 10 ms tick
  })));

  auto rig = makeRig();
  const auto bad = with([](RateGroupSpec& g) { g.offset = 12; });
  EXPECT_EQ(rig->configure(bad, exec::Threading::kSingle), Status::kBadConfig);
}

class Nop final : public exec::Task {
 public:
  const char* name() const noexcept override { return "nop"; }
  void step(exec::TaskContext&) noexcept override {}
};

TEST(Executive, LifecycleAndCapacityStatuses) {
  auto rig = makeRig();
  Nop nop;
  exec::Port<int> port{"p"};
  EXPECT_EQ(rig->ex.addTask(0, nop), Status::kWrongState);  // not configured
  EXPECT_EQ(rig->ex.start(), Status::kWrongState);
  EXPECT_EQ(rig->clock.release(0), Status::kWrongState);  // no executive behind the clock yet
  ASSERT_EQ(rig->configure(exec::kFlightRateGroups, exec::Threading::kSingle), Status::kOk);
  EXPECT_EQ(rig->ex.addTask(7, nop), Status::kBadConfig);  // no such group
  for (std::size_t i = 0; i < exec::kMaxTasksPerGroup; ++i)
    EXPECT_EQ(rig->ex.addTask(0, nop), Status::kOk);
  EXPECT_EQ(rig->ex.addTask(0, nop), Status::kFull);
  EXPECT_EQ(rig->ex.addOutput(0, port), Status::kOk);
  EXPECT_EQ(rig->ex.addOutput(1, port), Status::kBadConfig);  // second writer
  EXPECT_EQ(rig->ex.stop(), Status::kWrongState);             // not running
  ASSERT_EQ(rig->ex.start(), Status::kOk);
  EXPECT_EQ(rig->ex.start(), Status::kWrongState);
  EXPECT_EQ(rig->ex.addTask(0, nop), Status::kWrongState);  // frozen after start
  EXPECT_EQ(rig->clock.release(0), Status::kOk);
  ASSERT_EQ(rig->ex.stop(), Status::kOk);
  EXPECT_EQ(rig->clock.release(1), Status::kStopped);
  // A second run starts again from tick 0.
  ASSERT_EQ(rig->ex.start(), Status::kOk);
  EXPECT_EQ(rig->clock.release(0), Status::kOk);
  EXPECT_EQ(rig->clock.release(1), Status::kOk);
  ASSERT_EQ(rig->ex.stop(), Status::kOk);
  EXPECT_EQ(rig->ex.ticks(), 2u);
}

TEST(LockstepClock, OutOfSequenceTickIsRefusedAndLogged) {
  auto rig = makeRig();
  ASSERT_EQ(rig->configure(exec::kFlightRateGroups, exec::Threading::kSingle), Status::kOk);
  ASSERT_EQ(rig->ex.start(), Status::kOk);
  ASSERT_EQ(rig->clock.release(0), Status::kOk);
  EXPECT_EQ(rig->clock.release(5), Status::kTickOutOfOrder);
  EXPECT_EQ(rig->clock.release(0), Status::kTickOutOfOrder);
  EXPECT_EQ(rig->clock.release(1), Status::kOk);
  ASSERT_EQ(rig->ex.stop(), Status::kOk);
  EXPECT_EQ(rig->ex.ticks(), 2u);
  const auto bad = withId(rig->drainAll(), exec::events::kTickOutOfOrder);
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_EQ(bad[0].a0, 1);
  EXPECT_EQ(bad[0].a1, 5);
}

TEST(RtThread, FallsBackToSchedOtherWhenFifoIsRefused) {
  // Priority 200 is outside SCHED_FIFO's range, so the kernel refuses it
  // (EINVAL) on every machine, privileged or not: the fallback path runs.
  pthread_t th{};
  exec::ThreadStart info{};
  static int ran = 0;
  auto fn = [](void*) -> void* {
    ran = 1;
    return nullptr;
  };
  ASSERT_EQ(exec::createThread(th, fn, nullptr, 200, "fallback", info), Status::kOk);
  ASSERT_EQ(pthread_join(th, nullptr), 0);
  EXPECT_FALSE(info.fifo);
  EXPECT_NE(info.fifoErrno, 0);
  EXPECT_EQ(ran, 1);
}

}  // namespace
}  // namespace syncarm::test
