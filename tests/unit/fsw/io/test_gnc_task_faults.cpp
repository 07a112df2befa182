// GncTask's automatic responses and its zero command (docs/icd/dds.md
// § Faults, SPEC §7): nav stale for staleLimit consecutive ticks -> no
// command sent on stale data, kNavStale(age, last fresh tick) once, HOLD from
// the next tick with hold reason nav-stale; policy guidance with no active
// image -> HOLD no-policy; a joint-bus fault -> HOLD joint-bus; a failed
// guidance step -> zero command, counter, kGuidanceFault; STANDBY and HOLD
// command zero joint rates (torques = SPEC §5 with qmdot* = 0).
#include <gtest/gtest.h>

#include <memory>

#include "fsw/io/io_events.hpp"
#include "tests/unit/fsw/io/flight_rig.hpp"
#include "tests/unit/fsw/io/reference_control.hpp"

namespace syncarm::io::test {
namespace {

using exec::Mode;
using exec::Status;

constexpr auto reason(HoldReason r) {
  return static_cast<std::uint8_t>(r);
}

class GncFaults : public ::testing::Test {
 protected:
  void start(FlightRigConfig c = {}) {
    m_rig = std::make_unique<FlightRig>();
    ASSERT_TRUE(m_rig->start(c));
    m_x = gnc::test::nominalState(0.0);
  }
  void command(Mode m) { (void)m_rig->ex.commandMode(m); }  // always kOk; next tick
  void run(std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = from; k < to; ++k) ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
  }
  void stale() { ASSERT_EQ(m_rig->tick(nullptr), Status::kOk); }

  std::unique_ptr<FlightRig> m_rig;
  gnc::RobotState m_x;
};

TEST_F(GncFaults, StaleNavForTheLimitHoldsWithReasonNavStale) {
  start();
  command(Mode::kSync);
  run(0, 10);
  for (std::uint32_t age = 1; age <= 3; ++age) {
    stale();  // exec ticks 10, 11, 12
    EXPECT_EQ(m_rig->actuators().valid, 0u) << "a command was sent on stale data";
    EXPECT_EQ(m_rig->status().navAge, age);
    EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);  // the request is in force from the next tick
  }
  EXPECT_EQ(m_rig->status().holdRequest, reason(HoldReason::kNavStale));
  const std::vector<exec::Event> ev = m_rig->eventsWithId(events::kNavStale);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].tick, 12u);
  EXPECT_EQ(ev[0].a0, 3);  // age
  EXPECT_EQ(ev[0].a1, 9);  // last fresh episode tick
  stale();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
  for (int i = 0; i < 20; ++i) stale();
  EXPECT_EQ(m_rig->eventsWithId(events::kNavStale).size(), 1u);  // once per outage
  EXPECT_EQ(m_rig->status().navStaleTicks, 24u);
  run(10, 12);  // nav back: commands again, age 0, still HOLD
  EXPECT_EQ(m_rig->actuators().valid, 1u);
  EXPECT_EQ(m_rig->status().navAge, 0u);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
}

TEST_F(GncFaults, FewerConsecutiveStaleTicksThanTheLimitDoNotHold) {
  start();
  command(Mode::kSync);
  run(0, 5);
  stale();
  stale();
  run(5, 6);
  stale();
  stale();
  run(6, 10);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);
  EXPECT_EQ(m_rig->status().navStaleTicks, 4u);
  EXPECT_EQ(m_rig->status().holdRequest, 0u);
  EXPECT_TRUE(m_rig->eventsWithId(events::kNavStale).empty());
}

TEST_F(GncFaults, StaleLimitComesFromTheConfiguration) {
  FlightRigConfig c;
  c.staleLimit = 5;
  start(c);
  command(Mode::kSync);
  run(0, 3);
  for (int i = 0; i < 4; ++i) stale();
  EXPECT_TRUE(m_rig->eventsWithId(events::kNavStale).empty());
  stale();
  stale();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
  ASSERT_EQ(m_rig->eventsWithId(events::kNavStale).size(), 1u);
  EXPECT_EQ(m_rig->eventsWithId(events::kNavStale)[0].a0, 5);
}

TEST_F(GncFaults, PolicyGuidanceWithNoActiveImageHoldsWithReasonNoPolicy) {
  FlightRigConfig c;
  c.law = Law::kPolicy;
  start(c);
  ASSERT_EQ(m_rig->tables.activeModel(), nullptr);
  command(Mode::kSync);
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  ASSERT_EQ(m_rig->tick(m_x, 1, 0), Status::kOk);
  EXPECT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, 0, gnc::ArmVector::Zero())));
  EXPECT_EQ(m_rig->status().holdRequest, reason(HoldReason::kNoPolicy));
  run(1, 2);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
  EXPECT_EQ(m_rig->status().guidanceFaults, 0u);  // not a guidance fault
  EXPECT_TRUE(m_rig->eventsWithId(events::kGuidanceFault).empty());
}

TEST_F(GncFaults, PolicyGuidanceWithAnImageCommittedBeforeTheFirstBoundaryRuns) {
  FlightRigConfig c;
  c.law = Law::kPolicy;
  start(c);
  commitImage(m_rig->tables, syncarm::test::signedImage(syncarm::test::smallSpec(3, 2)));
  command(Mode::kSync);
  run(0, 65);  // the swap at tick 0 comes before that boundary's guidance step
  EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);
  EXPECT_EQ(m_rig->status().imageVersion, 2u);
  EXPECT_EQ(m_rig->status().imageSwitchTick, 0u);
  EXPECT_EQ(m_rig->status().holdRequest, 0u);
}

TEST_F(GncFaults, AJointBusFaultHoldsWithReasonJointBus) {
  start();
  command(Mode::kSync);
  run(0, 5);
  NavFrame f = navFrame(m_x, 1, 5);
  f.jointFault = 1;
  ASSERT_EQ(m_rig->tick(&f), Status::kOk);
  EXPECT_EQ(m_rig->status().holdRequest, reason(HoldReason::kJointBus));
  EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);
  run(6, 7);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
}

TEST_F(GncFaults, AFailedGuidanceStepIsAZeroCommandACountAndAnEvent) {
  start();
  m_rig->stub.failCall = 1;  // the step at tick 30
  command(Mode::kSync);
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  for (std::uint32_t k = 0; k < 65; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    const gnc::ArmVector cmd = k < 30   ? CountingGuidance::commandOfCall(0)
                               : k < 60 ? gnc::ArmVector::Zero()
                                        : CountingGuidance::commandOfCall(2);
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, cmd)));
  }
  EXPECT_EQ(m_rig->status().guidanceFaults, 1u);
  const std::vector<exec::Event> ev = m_rig->eventsWithId(events::kGuidanceFault);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].a0, static_cast<int>(gnc::Status::kSingular));
  EXPECT_EQ(ev[0].a1, 30);
}

TEST_F(GncFaults, StandbyCommandsZeroJointRatesAndNeverRunsGuidance) {
  start();
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  for (std::uint32_t k = 0; k < 65; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    ASSERT_EQ(m_rig->actuators().valid, 1u);  // the base keeps synchronizing
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, gnc::ArmVector::Zero())));
  }
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);
  EXPECT_EQ(m_rig->stub.calls, 0u);
}

TEST_F(GncFaults, HoldCommandsZeroJointRatesFromTheTickItIsInForce) {
  start();
  ReferenceControl ref(m_rig->model);
  ref.startEpisode(m_x);
  gnc::ArmVector held = gnc::ArmVector::Zero();
  std::size_t call = 0;
  for (std::uint32_t k = 0; k < 100; ++k) {
    if (k == 0) command(Mode::kSync);
    if (k == 45) command(Mode::kHold);
    if (k == 70) command(Mode::kSync);
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    const Mode m = k < 45 || k >= 70 ? Mode::kSync : Mode::kHold;
    ASSERT_EQ(m_rig->ex.mode(), m) << "tick " << k;
    if (m != Mode::kSync) held.setZero();  // HOLD drops the command ...
    if (m == Mode::kSync && k % 30 == 0) held = CountingGuidance::commandOfCall(call++);
    ASSERT_TRUE(sameTau(m_rig->actuators(), ref.tau(m_x, k, held)));  // ... until a SYNC boundary
  }
  ASSERT_EQ(m_rig->stub.calls, 3u);  // at 0, 30 and 90: none at 60 (HOLD), none at 70
  EXPECT_EQ(m_rig->stub.execTicks[2], 90u);
}

}  // namespace
}  // namespace syncarm::io::test
