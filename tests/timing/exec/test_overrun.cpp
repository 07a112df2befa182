// Injected overruns: detected at the job's LET deadline (its release tick +
// divisor), counted, and the group's policy applied — kSkipNext skips exactly
// the next release, kHold goes to HOLD with cause "overrun" — in one thread
// and in one thread per group.
// The overrun is declared, not slept: the rig's job clock (declared_time.hpp)
// charges the overrunning job 1.5 x budget + 2 ms and every other job 0, so a
// preempted job on a loaded host never adds an overrun and the counts, ticks
// and measured times below are exact.

#include <gtest/gtest.h>

#include <tuple>

#include "fsw/exec/exec_events.hpp"
#include "tests/timing/exec/rig.hpp"

namespace syncarm::test {
namespace {

using exec::Mode;
using exec::OverrunPolicy;
using exec::Status;
using exec::Threading;

/// What a job saw, published through a port so the test reads it per tick.
struct Stamp {
  std::uint64_t releaseTick = ~0ull;
  std::uint64_t mode = 99;
};

/// Writes its release tick and mode; declares a cost of `costNs` at release
/// index `at` and 0 at every other.
class StampTask final : public exec::Task {
 public:
  StampTask(exec::Port<Stamp>& out, std::uint64_t at, std::int64_t costNs)
      : m_out(out), m_at(at), m_costNs(costNs) {}
  const char* name() const noexcept override { return "stamp"; }
  void step(exec::TaskContext& ctx) noexcept override {
    if (ctx.releaseIndex() == m_at) DeclaredJobTime::spend(m_costNs);
    m_out.write(Stamp{ctx.tick(), static_cast<std::uint64_t>(ctx.mode())});
  }

 private:
  exec::Port<Stamp>& m_out;
  std::uint64_t m_at;
  std::int64_t m_costNs;
};

/// Telemetry-group task that keeps what the executive's health port held at each release.
class HealthWatcher final : public exec::Task {
 public:
  explicit HealthWatcher(const exec::Port<exec::ExecTelemetry>& p) : in(p) {}
  const char* name() const noexcept override { return "watcher"; }
  void step(exec::TaskContext&) noexcept override {
    seen.push_back(in.get());
  }  // test only: allocates
  exec::Input<exec::ExecTelemetry> in;
  std::vector<exec::ExecTelemetry> seen;
};

struct Trace {
  std::vector<Stamp> published;  ///< per tick, after release(k)
  std::vector<Mode> mode;        ///< per tick
  std::vector<exec::Event> events;
  exec::GroupHealth health;
  std::vector<exec::ExecTelemetry> telemetry;  ///< as latched by the telemetry group
  std::int64_t costNs = 0;                     ///< declared cost of the overrunning job
};

/// Declared cost of the overrunning job of `spec`: 1.5 x budget + 2 ms, an
/// unmistakable overrun, still inside guidance's period (not its deadline).
std::int64_t overrunCostNs(const exec::RateGroupSpec& spec) {
  return static_cast<std::int64_t>(spec.budgetUs) * 1500 + 2'000'000;
}

/// Runs `ticks` ticks with a StampTask on `group` overrunning at release `at`.
Trace run(std::size_t group, OverrunPolicy policy, Threading threading, std::uint64_t at,
          std::uint64_t ticks) {
  auto table = exec::kFlightRateGroups;
  table[group].policy = policy;
  auto rig = makeRig();
  exec::Port<Stamp> port{"stamp"};
  const std::int64_t costNs = overrunCostNs(table[group]);
  StampTask task(port, at, costNs);
  EXPECT_EQ(rig->configure(table, threading), Status::kOk);
  EXPECT_EQ(rig->ex.addTask(group, task), Status::kOk);
  EXPECT_EQ(rig->ex.addOutput(group, port), Status::kOk);
  HealthWatcher watcher(rig->ex.telemetryPort());
  watcher.seen.reserve(16);
  EXPECT_EQ(rig->ex.addTask(exec::kTelemetry, watcher), Status::kOk);
  EXPECT_EQ(rig->ex.addInput(exec::kTelemetry, watcher.in), Status::kOk);
  EXPECT_EQ(rig->ex.start(), Status::kOk);
  EXPECT_EQ(rig->ex.commandMode(Mode::kSync), Status::kOk);
  Trace t;
  t.costNs = costNs;
  for (std::uint64_t k = 0; k < ticks; ++k) {
    EXPECT_EQ(rig->clock.release(k), Status::kOk);
    t.published.push_back(port.published());
    t.mode.push_back(rig->ex.mode());
  }
  EXPECT_EQ(rig->ex.stop(), Status::kOk);
  t.events = rig->drainAll();
  t.health = rig->ex.health(group);
  t.telemetry = watcher.seen;
  return t;
}

class GuidanceOverrun : public ::testing::TestWithParam<std::tuple<OverrunPolicy, Threading>> {};

TEST_P(GuidanceOverrun, DetectedAtDeadlineCountedAndPolicyApplied) {
  const auto [policy, threading] = GetParam();
  // Guidance (divisor 30, offset 0, LET deadline D) overruns at its release
  // 10 = tick 300; D ticks later, at its deadline, the overrun is seen.
  constexpr std::uint64_t kD = exec::deadlineTicks(exec::kFlightRateGroups[exec::kGuidance]);
  static_assert(kD < 7, "the telemetry checks below assume detection before tick 307");
  const Trace t = run(exec::kGuidance, policy, threading, 10, 450);
  const auto overruns = withId(t.events, exec::events::kBudgetOverrun);
  ASSERT_EQ(overruns.size(), 1u);
  EXPECT_EQ(overruns[0].tick, 300u + kD);  // detected at its deadline
  EXPECT_EQ(overruns[0].a0, exec::kGuidance);
  EXPECT_GT(overruns[0].a1,
            static_cast<std::int32_t>(exec::kFlightRateGroups[exec::kGuidance].budgetUs));
  EXPECT_EQ(overruns[0].a1, t.costNs / 1000);  // the declared cost, µs, exactly
  EXPECT_EQ(t.health.exec.maxNs, t.costNs);
  EXPECT_EQ(t.health.exec.minNs, 0);  // every other job declared nothing
  EXPECT_EQ(t.health.budgetOverruns, 1u);
  EXPECT_EQ(t.health.deadlineMisses, 0u);
  EXPECT_EQ(t.published[300 + kD - 1].releaseTick, 270u);  // until its deadline: the job before
  EXPECT_EQ(t.published[300 + kD].releaseTick, 300u);  // the late job's output is still valid
  // The health port, latched by telemetry at 207 and 307, shows the overrun from 307 on.
  ASSERT_EQ(t.telemetry.size(), 5u);  // releases 7, 107, 207, 307, 407
  EXPECT_EQ(t.telemetry[2].tick, 207u);
  EXPECT_EQ(t.telemetry[2].groups[exec::kGuidance].budgetOverruns, 0u);
  EXPECT_EQ(t.telemetry[3].tick, 307u);
  EXPECT_EQ(t.telemetry[3].groups[exec::kGuidance].budgetOverruns, 1u);
  EXPECT_EQ(t.telemetry[3].groupCount, 4u);
  EXPECT_EQ(t.telemetry[3].mode, static_cast<std::uint32_t>(t.mode[307]));
  if (policy == OverrunPolicy::kSkipNext) {
    const auto skipped = withId(t.events, exec::events::kReleaseSkipped);
    ASSERT_EQ(skipped.size(), 1u);
    EXPECT_EQ(skipped[0].tick, 330u);  // the next release
    EXPECT_EQ(t.health.skippedReleases, 1u);
    EXPECT_EQ(t.health.releases, 14u);                   // 15 release ticks in 0..449, one skipped
    EXPECT_EQ(t.published[330 + kD].releaseTick, 300u);  // nothing ran at 330
    EXPECT_EQ(t.published[360 + kD].releaseTick, 360u);  // back to normal
    EXPECT_EQ(t.mode[449], Mode::kSync);
  } else {
    EXPECT_EQ(t.health.skippedReleases, 0u);
    EXPECT_EQ(t.health.releases, 15u);
    EXPECT_EQ(t.mode[300 + kD - 1], Mode::kSync);
    EXPECT_EQ(t.mode[300 + kD], Mode::kHold);
    EXPECT_EQ(t.published[330 + kD].releaseTick, 330u);  // the 330 job ran, and saw HOLD
    EXPECT_EQ(t.published[330 + kD].mode, static_cast<std::uint64_t>(Mode::kHold));
    EXPECT_EQ(t.published[300 + kD].mode, static_cast<std::uint64_t>(Mode::kSync));
    const auto changes = withId(t.events, exec::events::kModeChange);
    ASSERT_FALSE(changes.empty());
    const exec::Event& hold = changes.back();
    EXPECT_EQ(hold.tick, 300u + kD);
    EXPECT_EQ(hold.a0, packModes(Mode::kSync, Mode::kHold));
    EXPECT_EQ(hold.a1,
              (static_cast<std::int32_t>(exec::ModeCause::kOverrun) << 16) | exec::kGuidance);
  }
}

INSTANTIATE_TEST_SUITE_P(
    PoliciesAndThreading, GuidanceOverrun,
    ::testing::Combine(::testing::Values(OverrunPolicy::kSkipNext, OverrunPolicy::kHold),
                       ::testing::Values(Threading::kSingle, Threading::kPerGroup)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param) == OverrunPolicy::kSkipNext ? "Skip" : "Hold") +
             (std::get<1>(info.param) == Threading::kSingle ? "Single" : "PerGroup");
    });

TEST(ControlOverrun, DetectedOnTheNextTickAndHolds) {
  // Control (divisor 1, flight policy kHold) overruns at release 50 = tick 50
  // (declared 5 ms against a 2 ms budget); it is detected at its deadline, tick 51.
  const Trace t = run(exec::kControl, OverrunPolicy::kHold, Threading::kSingle, 50, 80);
  const auto overruns = withId(t.events, exec::events::kBudgetOverrun);
  ASSERT_EQ(overruns.size(), 1u);
  EXPECT_EQ(overruns[0].tick, 51u);
  EXPECT_EQ(overruns[0].a1, t.costNs / 1000);
  EXPECT_EQ(t.health.budgetOverruns, 1u);
  EXPECT_EQ(t.health.deadlineMisses, 0u);
  EXPECT_EQ(t.mode[50], Mode::kSync);
  EXPECT_EQ(t.mode[51], Mode::kHold);
}

TEST(ControlOverrun, LogPolicyOnlyCounts) {
  const Trace t = run(exec::kControl, OverrunPolicy::kLog, Threading::kPerGroup, 50, 80);
  const auto overruns = withId(t.events, exec::events::kBudgetOverrun);
  ASSERT_EQ(overruns.size(), 1u);
  EXPECT_EQ(overruns[0].tick, 51u);
  EXPECT_EQ(t.health.budgetOverruns, 1u);
  EXPECT_EQ(t.health.exec.maxNs, t.costNs);
  EXPECT_EQ(t.health.skippedReleases, 0u);
  EXPECT_EQ(t.health.releases, 80u);
  EXPECT_EQ(t.mode[79], Mode::kSync);
}

}  // namespace
}  // namespace syncarm::test
