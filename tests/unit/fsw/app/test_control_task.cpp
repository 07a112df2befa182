// The control component (fsw/app/control_task.*) in a FlightCore, against
// SPEC §5 written out (reference_control.hpp) and SPEC §7's LET rule: the
// command of guidance release 30n drives the ticks from 30n + D on, in SYNC
// and within its episode only (STANDBY, HOLD: zero rates, the base keeps
// synchronizing); stale nav -> no command, HOLD nav-stale after the stale
// limit, one event; idle frames count nothing; a joint-bus fault -> HOLD
// joint-bus from SYNC or STANDBY, logged with cause task and left only by a
// command; a non-finite state -> no command, event.
#include <gtest/gtest.h>

#include <limits>

#include "fsw/app/app_events.hpp"
#include "fsw/exec/exec_events.hpp"
#include "tests/unit/fsw/app/core_rig.hpp"
#include "tests/unit/fsw/app/reference_control.hpp"
#include "tests/support/test_names.hpp"

namespace syncarm::app::test {
namespace {

using exec::Status;

constexpr std::uint32_t kPeriod = 30;  ///< SPEC §7: guidance every 30 ticks

constexpr std::uint8_t reason(HoldReason r) {
  return static_cast<std::uint8_t>(r);
}

/// kModeChange's a0 for a change `from` -> `to` (fsw/exec/exec_events.hpp).
constexpr std::int32_t modes(Mode from, Mode to) {
  return (static_cast<std::int32_t>(from) << 8) | static_cast<std::int32_t>(to);
}

/// SPEC §7 LET, written out for a run in SYNC throughout: at executive tick
/// k the command in force is the one of the latest release 30n with
/// 30n + D <= k (call n of the stub: one call per release), none (zero)
/// before the first or when that release precedes the episode's start.
gnc::ArmVector letCommand(std::uint64_t k, std::uint32_t d, std::uint64_t episodeStart) {
  if (k < d) return gnc::ArmVector::Zero();
  const std::uint64_t n = (k - d) / kPeriod;
  return n * kPeriod < episodeStart ? gnc::ArmVector::Zero()
                                    : CountingGuidance::commandOfCall(static_cast<std::size_t>(n));
}

class ControlTest : public ::testing::Test {
 protected:
  void start(RigConfig c = {}) {
    m_rig = std::make_unique<CoreRig>();
    ASSERT_TRUE(m_rig->start(c));
    m_x = gnc::test::nominalState(2.0 * gnc::test::kRadPerDeg);  // spinning: q0*(t) moves with t
  }
  /// Fresh ticks [from, to) of `episode` at the state m_x.
  void run(std::uint32_t episode, std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = from; k < to; ++k) ASSERT_EQ(m_rig->tick(m_x, episode, k), Status::kOk);
  }
  void stale() { ASSERT_EQ(m_rig->tick(nullptr), Status::kOk); }

  std::unique_ptr<CoreRig> m_rig;
  gnc::RobotState m_x;
};

class ControlLet : public ControlTest, public ::testing::WithParamInterface<std::uint32_t> {};

TEST_P(ControlLet, TorquesAreSpec5WithTheCommandOfRelease30nFromTick30nPlusD) {
  const std::uint32_t d = GetParam();
  start({Law::kStub, d});
  m_rig->command(Mode::kSync);
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  for (std::uint32_t k = 0; k < 125; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    const ActuatorFrame& a = m_rig->actuators();
    ASSERT_EQ(a.episode, 1u);
    ASSERT_EQ(a.tick, k);
    ASSERT_TRUE(sameTau(a, ref.tau(m_x, k, letCommand(k, d, 0)))) << "D = " << d;
  }
  EXPECT_EQ(m_rig->stub.calls, 5u);  // releases 0, 30, 60, 90, 120
}

TEST_P(ControlLet, ACommandOfAnotherEpisodeIsIgnoredAndANewEpisodeRestartsTheReference) {
  const std::uint32_t d = GetParam();
  start({Law::kStub, d});
  m_rig->command(Mode::kSync);
  run(1, 0, 60);  // executive ticks 0..59
  // Episode 2 starts at executive tick 60 elsewhere: a reference not
  // restarted would pull the arm back to episode 1's.
  m_x.q.qm(1) += 0.05;
  m_x.q.qm(3) -= 0.03;
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  for (std::uint32_t k = 0; k < 70; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 2, k), Status::kOk);
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, letCommand(60 + k, d, 60))))
        << "D = " << d << ", episode tick " << k;
  }
  EXPECT_EQ(m_rig->control().episode, 2u);
  EXPECT_EQ(m_rig->control().episodeTick, 69u);
  const std::vector<exec::Event> starts = m_rig->eventsWithId(events::kEpisodeStart);
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_EQ(starts[0].a0, 1);
  EXPECT_EQ(starts[0].tick, 0u);
  EXPECT_EQ(starts[1].a0, 2);
  EXPECT_EQ(starts[1].tick, 60u);
  EXPECT_EQ(m_rig->mode(), Mode::kSync);  // a new episode is not a mode change
}

TEST_P(ControlLet, AnEpisodeOfTheSameNumberFromARestartedSimulatorIgnoresTheOldCommand) {
  // A restarted simulator counts episodes from 1 again (issue 15, processes
  // that die): the command of the old episode 1 (release at its tick 30) is
  // still in force when the new episode 1 begins; it is of a later tick than
  // the new one's, so it is not followed (ticks before D hold the pose).
  const std::uint32_t d = GetParam();
  start({Law::kStub, d});
  m_rig->command(Mode::kSync);
  run(1, 0, 60);
  m_x.q.qm(2) += 0.04;
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  for (std::uint32_t k = 0; k < 70; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, letCommand(60 + k, d, 60))))
        << "D = " << d << ", episode tick " << k;
  }
  EXPECT_EQ(m_rig->eventsWithId(events::kEpisodeStart).size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(ControlDeadlines, ControlLet, ::testing::Values(1u, 30u),
                         [](const auto& p) { return syncarm::test::prefixed("D", std::to_string(p.param)); });

TEST_F(ControlTest, TheCommandIsClippedToTheJointRateLimit) {
  start();
  m_rig->stub.useFixed = true;
  m_rig->stub.fixed << 1.0, -1.0, 0.01, -0.01, 2.0, -3.0, 0.0;  // rad/s; the limit is 3 deg/s
  m_rig->command(Mode::kSync);
  ReferenceControl ref(m_rig->model);  // clips with SPEC §3's limit
  ref.startEpisode(m_x);
  for (std::uint32_t k = 0; k < 40; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    const gnc::ArmVector cmd = k < 1 ? gnc::ArmVector::Zero() : m_rig->stub.fixed;
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, cmd)));
  }
}

TEST_F(ControlTest, StandbyCommandsZeroJointRatesAndNeverRunsTheLaw) {
  start();
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  for (std::uint32_t k = 0; k < 65; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);  // the base keeps synchronizing
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, gnc::ArmVector::Zero())));
  }
  EXPECT_EQ(m_rig->mode(), Mode::kStandby);
  EXPECT_EQ(m_rig->stub.calls, 0u);
}

TEST_F(ControlTest, HoldCommandsZeroJointRatesUntilASyncReleaseIsInForce) {
  start();  // D = 1
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  for (std::uint32_t k = 0; k < 100; ++k) {
    if (k == 0 || k == 70) m_rig->command(Mode::kSync);
    if (k == 45) m_rig->command(Mode::kHold);
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    const bool sync = k < 45 || k >= 70;
    ASSERT_EQ(m_rig->mode(), sync ? Mode::kSync : Mode::kHold) << "tick " << k;
    // Releases 0 and 30 ran the law (calls 0, 1), 60 did not (HOLD), 90 did (call 2).
    gnc::ArmVector cmd = gnc::ArmVector::Zero();
    if (sync && k >= 1 && k <= 30) cmd = CountingGuidance::commandOfCall(0);
    if (sync && k >= 31 && k <= 60) cmd = CountingGuidance::commandOfCall(1);
    if (sync && k >= 91) cmd = CountingGuidance::commandOfCall(2);
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, cmd))) << "tick " << k;
  }
  ASSERT_EQ(m_rig->stub.calls, 3u);
  EXPECT_EQ(m_rig->stub.execTicks[2], 90u);
}

TEST_F(ControlTest, StaleNavForTheLimitSendsNothingAndHoldsWithReasonNavStale) {
  start();
  m_rig->command(Mode::kSync);
  run(1, 0, 10);
  for (std::uint32_t age = 1; age <= 3; ++age) {
    stale();  // executive ticks 10, 11, 12
    EXPECT_EQ(m_rig->actuators().valid, 0u) << "a command was sent on stale data";
    EXPECT_EQ(m_rig->control().navAge, age);
    EXPECT_EQ(m_rig->mode(), Mode::kSync);  // a request is in force from the next tick
  }
  EXPECT_EQ(m_rig->control().holdRequest, reason(HoldReason::kNavStale));
  const std::vector<exec::Event> ev = m_rig->eventsWithId(events::kNavStale);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].tick, 12u);
  EXPECT_EQ(ev[0].a0, 3);  // age
  EXPECT_EQ(ev[0].a1, 9);  // last fresh episode tick
  stale();
  EXPECT_EQ(m_rig->mode(), Mode::kHold);
  for (int i = 0; i < 20; ++i) stale();
  EXPECT_EQ(m_rig->eventsWithId(events::kNavStale).size(), 1u);  // once per outage
  EXPECT_EQ(m_rig->control().navStaleTicks, 24u);
  run(1, 10, 12);  // nav back: commands again, age 0, still HOLD
  EXPECT_EQ(m_rig->actuators().valid, 1u);
  EXPECT_EQ(m_rig->control().navAge, 0u);
  EXPECT_EQ(m_rig->mode(), Mode::kHold);
}

TEST_F(ControlTest, AStaleTickWhoseJointBusIsFaultedHoldsWithReasonJointBusAtOnce) {
  start();
  m_rig->command(Mode::kSync);
  run(1, 0, 10);
  m_rig->core.nav.out().jointFault = 1;  // CoreLink marks a stale tick with the bus's state
  stale();
  EXPECT_EQ(m_rig->control().navAge, 1u);
  EXPECT_EQ(m_rig->control().holdRequest, reason(HoldReason::kJointBus));
  stale();
  EXPECT_EQ(m_rig->mode(), Mode::kHold);
  for (int i = 0; i < 5; ++i) stale();  // past the nav-stale limit: the bus stays the reason
  EXPECT_EQ(m_rig->control().holdRequest, reason(HoldReason::kJointBus));
}

TEST_F(ControlTest, FewerConsecutiveStaleTicksThanTheLimitDoNotHold) {
  start({Law::kStub, 1, 5});
  m_rig->command(Mode::kSync);
  run(1, 0, 5);
  for (int i = 0; i < 4; ++i) stale();
  run(1, 5, 6);
  for (int i = 0; i < 4; ++i) stale();
  run(1, 6, 10);
  EXPECT_EQ(m_rig->mode(), Mode::kSync);
  EXPECT_EQ(m_rig->control().navStaleTicks, 8u);
  EXPECT_EQ(m_rig->control().holdRequest, 0u);
  EXPECT_TRUE(m_rig->eventsWithId(events::kNavStale).empty());
  stale();
  for (int i = 0; i < 4; ++i) stale();  // the configured limit, 5
  EXPECT_EQ(m_rig->eventsWithId(events::kNavStale).size(), 1u);
}

TEST_F(ControlTest, IdleFramesAndTicksOutsideAnEpisodeCountNothing) {
  start();
  m_rig->command(Mode::kSync);
  for (int i = 0; i < 10; ++i) stale();  // before any nav: nothing to count
  run(1, 0, 9);
  ASSERT_EQ(m_rig->tick(m_x, 1, 9, kNavLastTick), Status::kOk);
  ASSERT_EQ(m_rig->actuators().valid, 1u);  // the last tick is still commanded
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(m_rig->idle(), Status::kOk);
    EXPECT_EQ(m_rig->actuators().valid, 0u) << "a command outside an episode";
  }
  for (int i = 0; i < 10; ++i) stale();  // silence after the episode's end
  run(2, 0, 5);
  for (int i = 0; i < 5; ++i) ASSERT_EQ(m_rig->idle(), Status::kOk);  // episode 2 cut short
  for (int i = 0; i < 10; ++i) stale();
  EXPECT_EQ(m_rig->control().navAge, 0u);
  EXPECT_EQ(m_rig->control().navStaleTicks, 0u);
  EXPECT_EQ(m_rig->control().holdRequest, 0u);
  EXPECT_TRUE(m_rig->eventsWithId(events::kNavStale).empty());
  EXPECT_EQ(m_rig->mode(), Mode::kSync);
}

TEST_F(ControlTest, AJointBusFaultHoldsFromSyncOrStandbyUntilACommand) {
  for (const Mode from : {Mode::kSync, Mode::kStandby}) {
    start();
    m_rig->command(from);
    run(1, 0, 5);
    NavFrame f = navFrame(m_x, 1, 5);
    f.jointFault = 1;
    ASSERT_EQ(m_rig->tick(&f), Status::kOk);
    EXPECT_EQ(m_rig->actuators().valid, 1u);  // the frame is fresh: still commanded
    EXPECT_EQ(m_rig->control().holdRequest, reason(HoldReason::kJointBus));
    EXPECT_EQ(m_rig->mode(), from);
    run(1, 6, 7);
    EXPECT_EQ(m_rig->mode(), Mode::kHold) << exec::toString(from);
    run(1, 7, 200);  // fresh, fault-free nav ...
    run(2, 0, 100);  // ... and a new episode do not undo it
    EXPECT_EQ(m_rig->mode(), Mode::kHold);
    m_rig->command(from);
    run(2, 100, 101);
    EXPECT_EQ(m_rig->mode(), from);
    // Logged: -> HOLD at tick 6 by the control task, HOLD -> back by command.
    const std::vector<exec::Event> ev = m_rig->eventsWithId(exec::events::kModeChange);
    ASSERT_GE(ev.size(), 2u);
    const exec::Event& in = ev[ev.size() - 2];
    const exec::Event& out = ev.back();
    EXPECT_EQ(in.tick, 6u);
    EXPECT_EQ(in.a0, modes(from, Mode::kHold));
    EXPECT_EQ(in.a1, (static_cast<int>(exec::ModeCause::kTask) << 16) | exec::kControl);
    EXPECT_EQ(out.a0, modes(Mode::kHold, from));
    EXPECT_EQ(out.a1 >> 16, static_cast<int>(exec::ModeCause::kCommand));
  }
}

TEST_F(ControlTest, ANonFiniteStateIsNotCommandedAndIsReported) {
  start();
  m_rig->command(Mode::kSync);
  run(1, 0, 5);
  m_x.q.qm(2) = std::numeric_limits<double>::quiet_NaN();
  run(1, 5, 6);
  EXPECT_EQ(m_rig->actuators().valid, 0u);
  const std::vector<exec::Event> ev = m_rig->eventsWithId(events::kControlRejected);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].a0, static_cast<int>(gnc::Status::kBadArgument));
  EXPECT_EQ(ev[0].a1, 5);
}

}  // namespace
}  // namespace syncarm::app::test
