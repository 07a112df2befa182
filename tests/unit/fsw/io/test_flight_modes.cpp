// Mode transitions as the flight process sees them (SPEC §7, docs/icd/dds.md,
// docs/executive.md § Modes), on the DDS-less flight rig: MODE telecommands
// drive STANDBY -> SYNC -> HOLD -> SYNC -> STANDBY, each in force from the
// next tick (the control job of that tick already sees it) and logged as
// kModeChange with cause command; an automatic HOLD (stale nav, joint bus)
// is taken from SYNC or STANDBY, logged with cause task, and is never undone
// by itself — not by fresh nav, not by a new episode — only by a command.
#include <gtest/gtest.h>

#include <memory>

#include "fsw/exec/exec_events.hpp"
#include "tests/unit/fsw/io/flight_rig.hpp"

namespace syncarm::io::test {
namespace {

using exec::Mode;
using exec::ModeCause;
using exec::Status;

std::int32_t modes(Mode from, Mode to) {
  return (static_cast<std::int32_t>(from) << 8) | static_cast<std::int32_t>(to);
}

class FlightModes : public ::testing::Test {
 protected:
  void SetUp() override {
    m_rig = std::make_unique<FlightRig>();
    ASSERT_TRUE(m_rig->start(FlightRigConfig{}));
    m_x = gnc::test::nominalState(0.0);
  }
  /// Ground sends MODE `m` with the next seq; the FSW accepts it.
  void sendMode(Mode m) {
    syncarm_msg_Telecommand tc;
    makeTc(tc, kRunId, ++m_seq, TcKind::kMode, static_cast<std::uint32_t>(m));
    const TcResult r = m_rig->send(tc);
    ASSERT_TRUE(r.reply);
    ASSERT_EQ(m_rig->ack.status, 0) << m_rig->ack.reason;
    ASSERT_TRUE(r.modeCommanded);
  }
  /// Fresh ticks of `episode` up to (not including) episode tick `to`.
  void runTo(std::uint32_t episode, std::uint32_t to) {
    if (episode != m_episode) m_episodeTick = 0;
    m_episode = episode;
    for (; m_episodeTick < to; ++m_episodeTick) {
      ASSERT_EQ(m_rig->tick(m_x, episode, m_episodeTick), Status::kOk);
    }
  }
  void stale() { ASSERT_EQ(m_rig->tick(nullptr), Status::kOk); }
  /// kModeChange events after the startup one: (tick, from/to, cause).
  std::vector<exec::Event> changes() const {
    std::vector<exec::Event> ev = m_rig->eventsWithId(exec::events::kModeChange);
    EXPECT_FALSE(ev.empty());
    EXPECT_EQ(ev.front().a1 >> 16, static_cast<int>(ModeCause::kStartup));
    if (!ev.empty()) ev.erase(ev.begin());
    return ev;
  }

  std::unique_ptr<FlightRig> m_rig;
  gnc::RobotState m_x;
  std::uint32_t m_seq = 0;
  std::uint32_t m_episode = 0;
  std::uint32_t m_episodeTick = 0;
};

TEST_F(FlightModes, GroundDrivesStandbySyncHoldSyncStandby) {
  runTo(1, 30);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);
  sendMode(Mode::kSync);  // between ticks 29 and 30
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);
  runTo(1, 120);
  EXPECT_EQ(m_rig->stub.calls, 3u);  // 30, 60, 90: the tick-30 job already saw SYNC
  EXPECT_EQ(m_rig->stub.execTicks[0], 30u);
  sendMode(Mode::kHold);
  runTo(1, 230);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
  EXPECT_EQ(m_rig->stub.calls, 3u);  // none in HOLD
  sendMode(Mode::kSync);
  runTo(1, 340);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);
  EXPECT_EQ(m_rig->stub.calls, 7u);  // 240, 270, 300, 330
  sendMode(Mode::kStandby);
  runTo(1, 400);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);
  EXPECT_EQ(m_rig->stub.calls, 7u);
  EXPECT_EQ(m_rig->handler.accepted(), 4u);
  EXPECT_EQ(m_rig->handler.rejected(), 0u);

  const std::vector<exec::Event> ev = changes();
  ASSERT_EQ(ev.size(), 4u);
  const std::int32_t want[] = {modes(Mode::kStandby, Mode::kSync), modes(Mode::kSync, Mode::kHold),
                               modes(Mode::kHold, Mode::kSync), modes(Mode::kSync, Mode::kStandby)};
  const std::uint64_t at[] = {30, 120, 230, 340};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(ev[i].a0, want[i]) << i;
    EXPECT_EQ(ev[i].tick, at[i]) << i;
    EXPECT_EQ(ev[i].a1 >> 16, static_cast<int>(ModeCause::kCommand)) << i;
  }
}

TEST_F(FlightModes, AnAutomaticHoldIsLeftOnlyByACommand) {
  sendMode(Mode::kSync);
  runTo(1, 40);
  stale();
  stale();
  stale();       // exec tick 42: HOLD asked for
  runTo(1, 41);  // exec tick 43: the sim is back (resends tick 40)
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
  runTo(1, 200);  // fresh nav for 159 ticks ...
  runTo(2, 100);  // ... and a new episode
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
  EXPECT_EQ(m_rig->stub.calls, 2u);  // 0 and 30 of episode 1 only
  sendMode(Mode::kSync);
  runTo(2, 125);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);
  EXPECT_EQ(m_rig->stub.calls, 3u);  // episode 2, tick 120
  EXPECT_EQ(m_rig->stub.episodeTicks[2], 120u);

  const std::vector<exec::Event> ev = changes();
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[1].a0, modes(Mode::kSync, Mode::kHold));
  EXPECT_EQ(ev[1].tick, 43u);
  EXPECT_EQ(ev[1].a1, (static_cast<int>(ModeCause::kTask) << 16) | exec::kControl);
  EXPECT_EQ(ev[2].a0, modes(Mode::kHold, Mode::kSync));
  EXPECT_EQ(ev[2].a1 >> 16, static_cast<int>(ModeCause::kCommand));
}

TEST_F(FlightModes, AnAutomaticHoldIsTakenFromStandbyToo) {
  runTo(1, 10);
  NavFrame f = navFrame(m_x, 1, 10);
  f.jointFault = 1;
  ASSERT_EQ(m_rig->tick(&f), Status::kOk);
  m_episodeTick = 11;
  runTo(1, 12);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
  EXPECT_EQ(m_rig->status().holdRequest, static_cast<std::uint8_t>(HoldReason::kJointBus));
  sendMode(Mode::kStandby);  // HOLD -> STANDBY is a command's to make
  runTo(1, 13);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);
  const std::vector<exec::Event> ev = changes();
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].a0, modes(Mode::kStandby, Mode::kHold));
  EXPECT_EQ(ev[0].tick, 11u);
  EXPECT_EQ(ev[1].a0, modes(Mode::kHold, Mode::kStandby));
}

}  // namespace
}  // namespace syncarm::io::test
