// GncTask's guidance boundary (docs/icd/dds.md § Equality, SPEC §5-§6):
// guidance runs in the control job at episode ticks = 0 mod ticksPerStep
// only — the sim's episode tick, not the executive's — and the command it
// returns drives exactly the ticks up to the next boundary (torques equal,
// bit for bit, to SPEC §5 written out with that schedule), clipped to
// 3 deg/s; a new episode resets the law, the joint reference and the
// counters; a committed image swaps in at the next boundary exactly.
#include <gtest/gtest.h>

#include <memory>

#include "fsw/io/io_events.hpp"
#include "tests/unit/fsw/io/flight_rig.hpp"
#include "tests/unit/fsw/io/reference_control.hpp"

namespace syncarm::io::test {
namespace {

using exec::Mode;
using exec::Status;

class GncBoundary : public ::testing::Test {
 protected:
  void start(FlightRigConfig c = {}) {
    m_rig = std::make_unique<FlightRig>();
    ASSERT_TRUE(m_rig->start(c));
    m_x = gnc::test::nominalState(0.0);  // base at rest: its reference is constant
  }
  void sync() { (void)m_rig->ex.commandMode(Mode::kSync); }  // always kOk; next tick
  /// Fresh ticks [from, to) of `episode` at the state m_x.
  void run(std::uint32_t episode, std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = from; k < to; ++k) ASSERT_EQ(m_rig->tick(m_x, episode, k), Status::kOk);
  }
  std::vector<std::uint32_t> guidanceEpisodeTicks() const {
    const CountingGuidance& s = m_rig->stub;
    return {s.episodeTicks.begin(), s.episodeTicks.begin() + static_cast<long>(s.calls)};
  }
  std::vector<std::uint64_t> guidanceExecTicks() const {
    const CountingGuidance& s = m_rig->stub;
    return {s.execTicks.begin(), s.execTicks.begin() + static_cast<long>(s.calls)};
  }

  std::unique_ptr<FlightRig> m_rig;
  gnc::RobotState m_x;
};

TEST_F(GncBoundary, GuidanceRunsAtEpisodeTicksZeroModThirtyOnly) {
  start();
  sync();
  run(1, 0, 100);
  EXPECT_EQ(guidanceEpisodeTicks(), (std::vector<std::uint32_t>{0, 30, 60, 90}));
  EXPECT_EQ(guidanceExecTicks(), (std::vector<std::uint64_t>{0, 30, 60, 90}));
}

TEST_F(GncBoundary, TheBoundaryIsTheEpisodeTickNotTheExecutiveTick) {
  start();
  sync();
  run(1, 50, 57);  // exec ticks 0..6: the end of an episode joined late
  run(2, 0, 71);   // exec ticks 7..77
  EXPECT_EQ(guidanceEpisodeTicks(), (std::vector<std::uint32_t>{0, 30, 60}));
  EXPECT_EQ(guidanceExecTicks(), (std::vector<std::uint64_t>{7, 37, 67}));
}

TEST_F(GncBoundary, TicksPerStepComesFromTheConfiguration) {
  FlightRigConfig c;
  c.ticksPerStep = 10;
  start(c);
  sync();
  run(1, 0, 35);
  EXPECT_EQ(guidanceEpisodeTicks(), (std::vector<std::uint32_t>{0, 10, 20, 30}));
}

TEST_F(GncBoundary, TheCommandHoldsBetweenBoundaries) {
  start();
  sync();
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  gnc::ArmVector held = gnc::ArmVector::Zero();
  for (std::uint32_t k = 0; k < 95; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    if (k % 30 == 0) held = CountingGuidance::commandOfCall(k / 30);
    ASSERT_EQ(m_rig->actuators().valid, 1u);
    ASSERT_EQ(m_rig->actuators().tick, k);
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, held)));
  }
  EXPECT_EQ(m_rig->stub.calls, 4u);
}

TEST_F(GncBoundary, TheCommandIsClippedToTheJointRateLimit) {
  start();
  m_rig->stub.useFixed = true;
  m_rig->stub.fixed << 1.0, -1.0, 0.01, -0.01, 2.0, -3.0, 0.0;  // rad/s
  const double lim = gnc::ActuatorLimits{}.jointRateCmd;        // 3 deg/s
  gnc::ArmVector clipped;
  clipped << lim, -lim, 0.01, -0.01, lim, -lim, 0.0;
  sync();
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  for (std::uint32_t k = 0; k < 40; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, clipped)));
  }
}

TEST_F(GncBoundary, ANewEpisodeResetsTheLawTheReferenceAndTheCounters) {
  start();
  m_rig->stub.failCall = 1;  // a guidance fault in episode 1 (tick 30)
  sync();
  run(1, 0, 45);
  ASSERT_EQ(m_rig->status().guidanceFaults, 1u);
  ASSERT_EQ(m_rig->stub.resets, 1u);
  // Episode 2 starts elsewhere: a reference not restarted would pull the arm back.
  m_x.q.qm(1) += 0.05;
  m_x.q.qm(3) -= 0.03;
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  gnc::ArmVector held = gnc::ArmVector::Zero();
  for (std::uint32_t k = 0; k < 40; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 2, k), Status::kOk);
    if (k % 30 == 0) held = CountingGuidance::commandOfCall(2 + k / 30);  // calls 2, 3
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, held)));
  }
  EXPECT_EQ(m_rig->stub.resets, 2u);
  EXPECT_EQ(guidanceEpisodeTicks(), (std::vector<std::uint32_t>{0, 30, 0, 30}));
  EXPECT_EQ(m_rig->status().episode, 2u);
  EXPECT_EQ(m_rig->status().episodeTick, 39u);
  EXPECT_EQ(m_rig->status().guidanceFaults, 0u);
  const std::vector<exec::Event> starts = m_rig->eventsWithId(events::kEpisodeStart);
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_EQ(starts[0].a0, 1);
  EXPECT_EQ(starts[0].tick, 0u);
  EXPECT_EQ(starts[1].a0, 2);
  EXPECT_EQ(starts[1].tick, 45u);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);  // a new episode is not a mode change
}

TEST_F(GncBoundary, ACommittedImageSwapsInAtTheNextBoundaryExactly) {
  start();
  run(1, 0, 31);
  commitImage(m_rig->tables, syncarm::test::signedImage(syncarm::test::smallSpec(5, 7)));
  for (std::uint32_t k = 31; k < 60; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    ASSERT_EQ(m_rig->tables.activeVersion(), 0u) << "swapped before the boundary, tick " << k;
  }
  ASSERT_EQ(m_rig->tick(m_x, 1, 60), Status::kOk);
  EXPECT_EQ(m_rig->tables.activeVersion(), 7u);
  EXPECT_EQ(m_rig->status().imageVersion, 7u);
  EXPECT_EQ(m_rig->status().imageSwitchTick, 60u);
}

}  // namespace
}  // namespace syncarm::io::test
