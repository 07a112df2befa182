// The core's side of the I/O thread's port (fsw/app/core_link.*, CorePort),
// on a FlightCore (core_rig.hpp) with a NavInput over a stub joint bus and a
// TelecommandInput, as the topology connects them, no DDS: a fresh tick is
// the nav input's pair with a new seq and is answered by the control job; a
// nav timeout releases the same frame flagged kNavStale and marked with the
// bus's fault; an idle tick is flagged kNavIdle; the guidance phase; and the
// one telemetry frame of a tick (fsw/app/README.md): the task's periodic
// frame at a telemetry release, none between, the frame filled from the
// tick's jobs at a mode change, each stamped with mode, hold reason and the
// edge counters.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "fsw/app/core_link.hpp"
#include "fsw/io/io_events.hpp"
#include "tests/unit/fsw/app/core_rig.hpp"

namespace syncarm::app::test {
namespace {

constexpr std::uint32_t kRun = 9;

/// A joint bus that answers the tick it is told to, and faults on demand.
class StubBus final : public io::JointBus {
 public:
  io::IoStatus sendTorques(const io::JointCommand&) noexcept override { return io::IoStatus::kOk; }
  io::IoStatus pollStates(io::JointMeasurement& out) noexcept override {
    if (!m_have) return io::IoStatus::kTimeout;
    out = m_next;
    m_have = false;
    return io::IoStatus::kOk;
  }
  std::uint32_t rejected() const noexcept override { return 5; }
  bool faulted() const noexcept override { return fault; }
  std::uint8_t faultBits() const noexcept override { return fault ? 0x04 : 0; }
  void answer(const gnc::RobotState& x, std::uint32_t episode, std::uint32_t tick) {
    m_next.episode = episode;
    m_next.tick = tick;
    for (std::size_t i = 0; i < 7; ++i) m_next.qm[i] = x.q.qm(static_cast<Eigen::Index>(i));
    m_have = true;
  }
  bool fault = false;

 private:
  io::JointMeasurement m_next{};
  bool m_have = false;
};

/// The nav sample of (episode, tick) at state `x` (desired EE: identity at the origin).
syncarm_msg_NavState navSample(const gnc::RobotState& x, std::uint32_t episode, std::uint32_t tick,
                               std::uint32_t flags) {
  const NavFrame f = navFrame(x, episode, tick);
  syncarm_msg_NavState s;
  std::memset(&s, 0, sizeof(s));
  s.run_id = kRun;
  s.episode = episode;
  s.tick = tick;
  s.flags = flags;
  std::memcpy(s.r0, f.r0.data(), sizeof(s.r0));
  std::memcpy(s.q0, f.q0.data(), sizeof(s.q0));
  std::memcpy(s.w0, f.w0.data(), sizeof(s.w0));
  std::memcpy(s.r0dot, f.r0dot.data(), sizeof(s.r0dot));
  std::memcpy(s.ee_R, f.eeR.data(), sizeof(s.ee_R));
  std::memcpy(s.target_q, f.targetQ.data(), sizeof(s.target_q));
  return s;
}

class CoreLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_rig = std::make_unique<CoreRig>();
    ASSERT_TRUE(m_rig->start(RigConfig{}));
    FlightCore& c = m_rig->core;
    m_navInput = std::make_unique<NavInput>(c.eventLog);
    m_navInput->setRunId(kRun);
    m_navInput->setJointBus(m_bus);
    m_tc = std::make_unique<TelecommandInput>(c.executive, c.tableService, c.eventLog);
    m_link = std::make_unique<CoreLink>(CoreLink::Ports{.rateGroups = c.rateGroups,
                                                        .clock = c.lockstepClock,
                                                        .executive = c.executive,
                                                        .nav = c.nav,
                                                        .actuators = c.actuators,
                                                        .controlStatus = c.controlStatus,
                                                        .guidanceStatus = c.guidanceStatus,
                                                        .telemetry = c.telemetry,
                                                        .navInput = *m_navInput,
                                                        .telecommandInput = *m_tc});
    m_x = gnc::test::nominalState(0.0);
  }
  /// The pair of (episode, tick) into the nav input, then a fresh tick.
  TickOutcome fresh(std::uint32_t episode, std::uint32_t tick, std::uint32_t flags = 0) {
    EXPECT_TRUE(m_navInput->accept(navSample(m_x, episode, tick, flags)));
    m_bus.answer(m_x, episode, tick);
    m_navInput->poll();
    EXPECT_TRUE(m_navInput->pairReady());
    const TickOutcome t = m_link->releaseFresh();
    m_navInput->consume(true);
    return t;
  }
  const NavFrame& nav() const { return m_rig->core.nav.published(); }

  StubBus m_bus;  // outlives the nav input
  std::unique_ptr<CoreRig> m_rig;
  std::unique_ptr<NavInput> m_navInput;
  std::unique_ptr<TelecommandInput> m_tc;
  std::unique_ptr<CoreLink> m_link;
  gnc::RobotState m_x;
};

TEST_F(CoreLinkTest, AFreshTickIsThePairWithANewSeqAnsweredByTheControlJob) {
  for (std::uint32_t k = 0; k < 3; ++k) {
    const TickOutcome t = fresh(1, k, k == 2 ? kNavLastTick : 0);
    ASSERT_TRUE(t.released);
    ASSERT_NE(t.commands, nullptr);
    EXPECT_EQ(t.commands->episode, 1u);
    EXPECT_EQ(t.commands->tick, k);  // this tick's answer (lockstep egress)
    EXPECT_EQ(t.lastTick, k == 2);
    EXPECT_EQ(nav().seq, k + 1);
    EXPECT_EQ(nav().tick, k);
    EXPECT_EQ(nav().flags, k == 2 ? kNavLastTick : 0u);
    EXPECT_EQ(nav().qm[1], m_x.q.qm(1));  // the joint bus's half of the pair
    EXPECT_EQ(m_rig->control().episodeTick, k);
  }
}

TEST_F(CoreLinkTest, ANavTimeoutReleasesTheSameFrameFlaggedStaleAndMarkedWithTheBus) {
  ASSERT_TRUE(fresh(1, 0).released);
  m_bus.fault = true;
  const TickOutcome t = m_link->reportNavTimeout();
  ASSERT_TRUE(t.released);
  EXPECT_EQ(t.commands, nullptr);  // nothing is sent on stale data
  EXPECT_EQ(nav().seq, 1u);        // the same frame: control counts it stale
  EXPECT_EQ(nav().tick, 0u);
  EXPECT_EQ(nav().flags & kNavStale, kNavStale);
  EXPECT_EQ(nav().jointFault, 1u);
  EXPECT_EQ(m_rig->control().navAge, 1u);
  EXPECT_EQ(m_rig->control().holdRequest, static_cast<std::uint8_t>(HoldReason::kJointBus));
  EXPECT_EQ(m_rig->eventsWithId(io::events::kJointBusFault).size(), 1u);  // the onset, once
}

TEST_F(CoreLinkTest, AnIdleTickIsFlaggedIdleWithANewSeqAndTheGuidancePhaseFollowsTheTicks) {
  EXPECT_TRUE(m_link->inGuidancePhase(0));
  EXPECT_FALSE(m_link->inGuidancePhase(1));
  for (int i = 0; i < 4; ++i) {
    const TickOutcome t = m_link->releaseIdle();
    ASSERT_TRUE(t.released);
    EXPECT_EQ(t.commands, nullptr);
  }
  EXPECT_EQ(nav().seq, 4u);
  EXPECT_EQ(nav().flags, kNavIdle);
  EXPECT_TRUE(m_link->inGuidancePhase(4));  // the next executive tick is 4
  EXPECT_TRUE(m_link->inGuidancePhase(34));
  EXPECT_FALSE(m_link->inGuidancePhase(0));
}

TEST_F(CoreLinkTest, OneFramePerTickPeriodicOrAtAModeChangeStampedWithModeHoldAndEdge) {
  // Ticks 0..6: no telemetry release (every 100, offset 7), no mode change.
  for (std::uint32_t k = 0; k < 7; ++k) {
    ASSERT_TRUE(fresh(1, k).released);
    EXPECT_EQ(m_link->telemetry(), nullptr) << "tick " << k;
  }
  ASSERT_TRUE(fresh(1, 7).released);
  const syncarm_msg_Telemetry* p = m_link->telemetry();
  ASSERT_NE(p, nullptr);
  syncarm_msg_Telemetry want = m_rig->core.telemetry.pending();  // the task's own frame
  stampTelemetry(Mode::kStandby, HoldReason::kNone, m_link->edgeCounters(), want);
  EXPECT_EQ(std::memcmp(p, &want, sizeof(want)), 0);
  EXPECT_EQ(p->joint_rejected, 5u);  // the bus's counter
  EXPECT_EQ(p->episode_tick, 6u);    // latched at the release: the previous tick's status

  // A commanded HOLD: the frame of the tick it takes effect, filled from its jobs.
  m_link->reportModeCommand(Mode::kHold);
  m_rig->command(Mode::kHold);
  ASSERT_TRUE(fresh(1, 8).released);
  const syncarm_msg_Telemetry* h = m_link->telemetry();
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->mode, static_cast<std::uint8_t>(Mode::kHold));
  EXPECT_EQ(h->hold_reason, static_cast<std::uint8_t>(HoldReason::kCommand));
  EXPECT_EQ(h->episode_tick, 8u);  // this tick's control status, not the one latched at 7
  ASSERT_TRUE(fresh(1, 9).released);
  EXPECT_EQ(m_link->telemetry(), nullptr);  // HOLD goes on: nothing new to say
}

}  // namespace
}  // namespace syncarm::app::test
