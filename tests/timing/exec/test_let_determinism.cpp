// LET determinism (SPEC §7): a hash of every published port value at every
// tick of a 420 s mission (42,000 ticks) is bit-identical
//   - to a hand-written loop that implements the LET rule directly,
//   - between one-thread and one-thread-per-group execution,
//   - with random delays (up to 80 % of each group's budget) in task bodies.
// The delays are slept (so group threads really interleave differently) and
// declared to the rig's job clock, so the executive sees exactly the injected
// cost: no overrun and no deadline miss, asserted, on a loaded host too.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/timing/exec/rig.hpp"
#include "tests/timing/exec/synthetic_mission.hpp"

namespace syncarm::test {
namespace {

using exec::Mode;
using exec::Status;
using exec::Threading;

constexpr std::uint64_t kMissionTicks = 42'000;  // 420 s at 100 Hz
/// Ticks from a guidance release to its outputs' publication (the flight table's D).
constexpr std::uint64_t kGuidanceDeadline =
    exec::deadlineTicks(exec::kFlightRateGroups[exec::kGuidance]);

struct RunResult {
  std::uint64_t hash = kFnvBasis;
  PlantState finalState{};
  TelemetryFrame finalTelemetry{};
  double maxAbsX = 0.0;
  std::uint64_t releases[4] = {};
  std::uint64_t overruns = 0;
};

bool due(std::uint64_t k, std::uint32_t divisor, std::uint32_t offset) {
  return k >= offset && (k - offset) % divisor == 0;
}

/// The LET rule written out by hand, without the executive: at each tick,
/// first every group whose job's deadline is due publishes what that job
/// wrote (control, health, telemetry: at their next release; guidance: D
/// ticks after its release, D from the flight table), then every group due
/// latches the published values and computes its next outputs.
RunResult referenceRun(std::uint64_t ticks) {
  RunResult r;
  PlantState stPub = kInitialState, stPend = kInitialState;
  Command cmdPub{}, cmdPend{};
  Setpoint spPub{}, spPend{};
  HealthSummary hsPub{}, hsPend{};
  TelemetryFrame tmPub{}, tmPend{};
  bool started[4] = {};
  std::uint64_t guidanceReleases = 0;
  Mode mode = Mode::kStandby;
  for (std::uint64_t k = 0; k < ticks; ++k) {
    Mode m{};
    if (missionCommand(k, m)) mode = m;
    const bool dueC = true, dueG = due(k, 30, 0), dueH = due(k, 10, 3), dueT = due(k, 100, 7);
    if (dueC && started[0]) {
      stPub = stPend;
      cmdPub = cmdPend;
    }
    if (k >= kGuidanceDeadline && due(k - kGuidanceDeadline, 30, 0)) spPub = spPend;
    if (dueH && started[2]) hsPub = hsPend;
    if (dueT && started[3]) tmPub = tmPend;
    if (dueC) {
      const Command cmdLatch = cmdPub;
      const PlantState stLatch = stPub;
      const Setpoint spLatch = spPub;
      stPend = plantStep(stPend, cmdLatch);
      bool sat = false;
      cmdPend = controlLaw(stLatch, spLatch, mode, sat);
      started[0] = true;
      ++r.releases[0];
    }
    if (dueG) {
      spPend = guidanceLaw(stPub, guidanceReleases++, mode);
      started[1] = true;
      ++r.releases[1];
    }
    if (dueH) {
      hsPend = healthLaw(stPub, cmdPub, hsPend.peakError);
      started[2] = true;
      ++r.releases[2];
    }
    if (dueT) {
      tmPend = telemetryLaw(tmPend, stPub, hsPub, spPub);
      started[3] = true;
      ++r.releases[3];
    }
    r.hash = fnv1a(r.hash, &stPub, sizeof stPub);
    r.hash = fnv1a(r.hash, &cmdPub, sizeof cmdPub);
    r.hash = fnv1a(r.hash, &spPub, sizeof spPub);
    r.hash = fnv1a(r.hash, &hsPub, sizeof hsPub);
    r.hash = fnv1a(r.hash, &tmPub, sizeof tmPub);
    const auto mb = static_cast<std::uint8_t>(mode);
    r.hash = fnv1a(r.hash, &mb, 1);
    r.maxAbsX = std::fmax(r.maxAbsX, std::fabs(stPub.x[0]));
  }
  r.finalState = stPub;
  r.finalTelemetry = tmPub;
  return r;
}

/// The same mission through the executive in lockstep.
RunResult executiveRun(Threading threading, double delayP, double delayFraction) {
  // kLog everywhere: policies are tested elsewhere; with declared job time no
  // budget is exceeded anyway (delays stay under 80 % of it).
  static const auto table = exec::withPolicy(exec::kFlightRateGroups, exec::OverrunPolicy::kLog);
  auto rig = makeRig();
  auto mission = std::make_unique<SyntheticMission>(rig->log);
  EXPECT_EQ(rig->configure(table, threading), Status::kOk);
  EXPECT_EQ(mission->bind(rig->ex), Status::kOk);
  mission->injectDelays(2026, delayP, delayFraction);
  EXPECT_EQ(rig->ex.start(), Status::kOk);
  RunResult r;
  for (std::uint64_t k = 0; k < kMissionTicks; ++k) {
    Mode m{};
    if (missionCommand(k, m)) {
      EXPECT_EQ(rig->ex.commandMode(m), Status::kOk);
    }
    EXPECT_EQ(rig->clock.release(k), Status::kOk);
    r.hash = mission->hashPublished(r.hash, rig->ex.mode());
    r.maxAbsX = std::fmax(r.maxAbsX, std::fabs(mission->state.published().x[0]));
  }
  r.finalState = mission->state.published();
  r.finalTelemetry = mission->telemetry.published();
  EXPECT_EQ(rig->ex.stop(), Status::kOk);
  for (std::size_t g = 0; g < 4; ++g) {
    r.releases[g] = rig->ex.health(g).releases;
    r.overruns += rig->ex.health(g).budgetOverruns + rig->ex.health(g).deadlineMisses;
  }
  return r;
}

class LetDeterminism : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { s_reference = referenceRun(kMissionTicks); }
  static RunResult s_reference;
};
RunResult LetDeterminism::s_reference;

TEST_F(LetDeterminism, ReferenceMissionIsNonTrivial) {
  // The hash must mean something: the plant moves, every group ran as often
  // as its divisor says, and telemetry saw every one of its releases.
  EXPECT_GT(s_reference.maxAbsX, 0.2);
  EXPECT_EQ(s_reference.releases[0], 42'000u);
  EXPECT_EQ(s_reference.releases[1], 1'400u);           // 0, 30, ..., 41970
  EXPECT_EQ(s_reference.releases[2], 4'200u);           // 3, 13, ..., 41993
  EXPECT_EQ(s_reference.releases[3], 420u);             // 7, 107, ..., 41907
  EXPECT_EQ(s_reference.finalTelemetry.frames, 419.0);  // the 420th is still pending
}

TEST_F(LetDeterminism, SingleThreadMatchesHandWrittenLet) {
  const RunResult r = executiveRun(Threading::kSingle, 0.0, 0.0);
  EXPECT_EQ(r.hash, s_reference.hash);
  for (int g = 0; g < 4; ++g) EXPECT_EQ(r.releases[g], s_reference.releases[g]) << "group " << g;
  EXPECT_EQ(std::memcmp(&r.finalState, &s_reference.finalState, sizeof(PlantState)), 0);
}

TEST_F(LetDeterminism, PerGroupThreadsMatchSingleThread) {
  const RunResult r = executiveRun(Threading::kPerGroup, 0.0, 0.0);
  EXPECT_EQ(r.hash, s_reference.hash);
  for (int g = 0; g < 4; ++g) EXPECT_EQ(r.releases[g], s_reference.releases[g]) << "group " << g;
}

TEST_F(LetDeterminism, PerGroupThreadsWithRandomDelaysMatch) {
  // One release in 16 sleeps U[0, 0.8 budget]: guidance up to 6.4 ms (its
  // budget fits its 10 ms deadline), so it is often still running while
  // control is released, and its deadline waits for it.
  const RunResult r = executiveRun(Threading::kPerGroup, 1.0 / 16.0, 0.8);
  EXPECT_EQ(r.hash, s_reference.hash);
  EXPECT_EQ(r.overruns, 0u);  // declared delays < budget; every job done within the wait bound
}

TEST_F(LetDeterminism, SingleThreadWithRandomDelaysMatches) {
  const RunResult r = executiveRun(Threading::kSingle, 1.0 / 16.0, 0.8);
  EXPECT_EQ(r.hash, s_reference.hash);
  EXPECT_EQ(r.overruns, 0u);
}

}  // namespace
}  // namespace syncarm::test
