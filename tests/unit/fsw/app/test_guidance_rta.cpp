// The run-time assurance guard in the flight core (rta_enabled 1: the
// guidance task's report of gnc::RtaGuidance, fsw/app/guidance_task.cpp),
// through a FlightCore on its lockstep clock with a stub in the network's
// place (core_rig.hpp):
//   - a policy whose command breaks the rate limit is switched to DLS at the
//     first release: the telemetry frame shows mode recovery, the output
//     bit, the counters, and margins equal to the guard's report (the rate
//     margin also equal to the limit less the command, computed here); one
//     kRtaToRecovery event with its bits and tick;
//   - once the policy's command is good again it returns after the dwell,
//     exactly at release rta_dwell_steps, with one kRtaToPrimary event;
//   - a configuration inside the joint-limit margin fails DLS too: both
//     switches at one step, one event each, HOLD with reason rta;
//   - off (rta_enabled 0, or DLS guidance): the fields are 0, no RTA event,
//     and the stub's command is what control receives.
#include <gtest/gtest.h>

#include "fsw/app/app_events.hpp"
#include "tests/unit/fsw/app/core_rig.hpp"

namespace syncarm::app::test {
namespace {

using exec::Status;

class GuidanceRta : public ::testing::Test {
 protected:
  void start(bool rta, Law law = Law::kStub) {
    m_rig = std::make_unique<CoreRig>();
    ASSERT_TRUE(m_rig->start({law, 1, 3, rta}));
    m_x = gnc::test::nominalState(0.0);
    m_rig->stub.useFixed = true;
    m_rig->command(Mode::kSync);
  }
  /// Fresh ticks [from, to) of episode 1 at the state m_x.
  void run(std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = from; k < to; ++k) ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
  }
  /// The telemetry frame of the last tick (a telemetry release: 7 mod 100).
  syncarm_msg_Telemetry frame() {
    EXPECT_EQ(m_rig->core.executive.waitForJob(exec::kTelemetry, 1'000'000'000), Status::kOk);
    return m_rig->core.telemetry.pending();
  }
  /// A command of `rate` rad/s on joint 0, 0 on the others.
  static gnc::ArmVector joint0(double rate) {
    gnc::ArmVector c = gnc::ArmVector::Zero();
    c(0) = rate;
    return c;
  }
  double rateLimit() const { return m_rig->core.options.table.limits.jointRateCmd; }
  const gnc::RtaReport& report() const { return m_rig->core.rtaLaw->report(); }

  std::unique_ptr<CoreRig> m_rig;
  gnc::RobotState m_x;
};

/// The frame's margins and closest pair are the report's, to the bit.
void expectMarginsOf(const syncarm_msg_Telemetry& t, const gnc::RtaReport& r) {
  EXPECT_EQ(t.rta_clearance_margin_m, r.primary.clearance);
  EXPECT_EQ(t.rta_sigma_margin, r.primary.sigma);
  EXPECT_EQ(t.rta_joint_margin_rad, r.primary.joint);
  EXPECT_EQ(t.rta_rate_margin_rad_s, r.primary.rate);
  EXPECT_EQ(t.rta_pair, r.primary.pair);
}

TEST_F(GuidanceRta, AnOutOfRangePolicyIsSwitchedToDlsInTelemetryAndEvents) {
  start(true);
  constexpr double kRate = 1.0;  // rad/s, ~19 times the 3 deg/s limit
  ASSERT_GT(kRate, rateLimit());
  m_rig->stub.fixed = joint0(kRate);
  run(0, 108);  // releases 0, 30, 60, 90; the telemetry frame of tick 107
  const syncarm_msg_Telemetry t = frame();
  EXPECT_EQ(t.rta_enabled, 1u);
  EXPECT_EQ(t.guidance, 1u);
  EXPECT_EQ(t.rta_mode, static_cast<std::uint8_t>(gnc::RtaMode::kRecovery));
  EXPECT_NE(t.rta_fired & gnc::kRtaOutput, 0u);
  EXPECT_EQ(t.rta_fired, report().primaryFired);
  EXPECT_EQ(t.rta_to_recovery, 1u);
  EXPECT_EQ(t.rta_to_primary, 0u);
  EXPECT_EQ(t.rta_to_hold, 0u);
  EXPECT_EQ(t.rta_rate_margin_rad_s, rateLimit() - kRate);  // the envelope's definition
  expectMarginsOf(t, report());
  EXPECT_GT(t.rta_clearance_margin_m, 0.0);  // 5 m from the target: only the rate is out
  EXPECT_EQ(t.mode, 1u);                     // DLS flies: no HOLD
  const std::vector<exec::Event> ev = m_rig->eventsWithId(events::kRtaToRecovery);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].tick, 0u);
  EXPECT_EQ(ev[0].a1, 0);  // episode tick of the release
  EXPECT_NE(static_cast<std::uint32_t>(ev[0].a0) & gnc::kRtaOutput, 0u);
  EXPECT_EQ(ev[0].severity, exec::Severity::kWarningLo);
  EXPECT_TRUE(m_rig->eventsWithId(events::kRtaToPrimary).empty());
  EXPECT_TRUE(m_rig->eventsWithId(events::kRtaToHold).empty());
  // The guidance status (the telemetry's source) holds the same.
  EXPECT_EQ(m_rig->guidance().rta.toRecovery, 1u);
  // What control received is DLS's command, within the limit.
  for (double v : m_rig->core.rates.published().qmdot) EXPECT_LE(std::abs(v), rateLimit());
}

TEST_F(GuidanceRta, AGoodPolicyAgainReturnsAfterTheDwellWithOneEvent) {
  start(true);
  const std::uint32_t dwell = m_rig->core.options.table.rta.dwellSteps;
  m_rig->stub.fixed = joint0(1.0);
  run(0, 15);                                     // release 0: switched to DLS
  m_rig->stub.fixed = joint0(0.5 * rateLimit());  // from release 1 on: inside the envelope
  const std::uint32_t back = 30 * dwell;          // dwell recovery commands: releases 0 .. dwell-1
  run(15, back);
  EXPECT_TRUE(m_rig->eventsWithId(events::kRtaToPrimary).empty()) << "returned inside the dwell";
  run(back, back + 2);
  const std::vector<exec::Event> ev = m_rig->eventsWithId(events::kRtaToPrimary);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].a0, 1);  // the episode's first return
  EXPECT_EQ(ev[0].a1, static_cast<std::int32_t>(back));
  EXPECT_EQ(ev[0].severity, exec::Severity::kActivityHi);
  const GuidanceStatus& g = m_rig->guidance();
  EXPECT_EQ(g.rta.mode, static_cast<std::uint8_t>(gnc::RtaMode::kPrimary));
  EXPECT_EQ(g.rta.toRecovery, 1u);
  EXPECT_EQ(g.rta.toPrimary, 1u);
  EXPECT_EQ(g.rta.fired, 0u);
  EXPECT_EQ(g.rta.rate, 0.5 * rateLimit());
  EXPECT_EQ(m_rig->core.rates.published().qmdot[0], 0.5 * rateLimit());  // the policy's, again
  const std::uint32_t frameTick = (back + 2 + 99) / 100 * 100 + 7;
  run(back + 2, frameTick + 1);
  const syncarm_msg_Telemetry t = frame();
  EXPECT_EQ(t.rta_mode, 0u);
  EXPECT_EQ(t.rta_to_recovery, 1u);
  EXPECT_EQ(t.rta_to_primary, 1u);
  expectMarginsOf(t, report());
  EXPECT_EQ(m_rig->eventsWithId(events::kRtaToRecovery).size(), 1u);
}

TEST_F(GuidanceRta, DlsFailingTooIsBothSwitchesAtOneStepAndHoldsWithReasonRta) {
  start(true);
  m_rig->stub.fixed = gnc::ArmVector::Zero();
  // Joint 1 1 mrad inside its URDF upper limit: within the joint margin
  // whatever either law commands.
  m_x.q.qm(0) = m_rig->model.limits[1].upper - 1e-3;
  run(0, 8);
  const syncarm_msg_Telemetry t = frame();
  EXPECT_EQ(t.rta_mode, static_cast<std::uint8_t>(gnc::RtaMode::kHold));
  EXPECT_EQ(t.rta_to_recovery, 1u);
  EXPECT_EQ(t.rta_to_hold, 1u);
  EXPECT_NE(t.rta_fired & gnc::kRtaJoints, 0u);
  EXPECT_LT(t.rta_joint_margin_rad, 0.0);
  expectMarginsOf(t, report());
  EXPECT_EQ(t.mode, 2u);
  EXPECT_EQ(m_rig->guidance().holdRequest, static_cast<std::uint8_t>(HoldReason::kRta));
  const std::vector<exec::Event> in = m_rig->eventsWithId(events::kRtaToRecovery);
  const std::vector<exec::Event> hold = m_rig->eventsWithId(events::kRtaToHold);
  ASSERT_EQ(in.size(), 1u);
  ASSERT_EQ(hold.size(), 1u);
  EXPECT_EQ(in[0].tick, 0u);
  EXPECT_EQ(hold[0].tick, 0u);
  EXPECT_EQ(static_cast<std::uint32_t>(hold[0].a0), report().recoveryFired);
  EXPECT_NE(static_cast<std::uint32_t>(hold[0].a0) & gnc::kRtaJoints, 0u);
  EXPECT_EQ(hold[0].severity, exec::Severity::kWarningHi);
}

TEST_F(GuidanceRta, OffTheFieldsAreZeroAndTheCommandIsThePolicys) {
  for (const bool rtaInTableWithDls : {false, true}) {
    // Off: rta_enabled 0 with the stub as the law; or rta_enabled 1 with DLS
    // guidance (the guard is over the policy only).
    start(rtaInTableWithDls, rtaInTableWithDls ? Law::kDls : Law::kStub);
    m_rig->stub.fixed = joint0(1.0);
    run(0, 108);
    const syncarm_msg_Telemetry t = frame();
    EXPECT_EQ(t.rta_enabled, 0u);
    EXPECT_EQ(t.rta_mode, 0u);
    EXPECT_EQ(t.rta_fired, 0u);
    EXPECT_EQ(t.rta_to_recovery + t.rta_to_primary + t.rta_to_hold + t.rta_pair, 0u);
    EXPECT_EQ(t.rta_clearance_margin_m, 0.0);
    EXPECT_EQ(t.rta_sigma_margin, 0.0);
    EXPECT_EQ(t.rta_joint_margin_rad, 0.0);
    EXPECT_EQ(t.rta_rate_margin_rad_s, 0.0);
    for (const exec::EventId id :
         {events::kRtaToRecovery, events::kRtaToPrimary, events::kRtaToHold})
      EXPECT_TRUE(m_rig->eventsWithId(id).empty());
    if (!rtaInTableWithDls) {
      EXPECT_FALSE(m_rig->core.rtaLaw.has_value());
      EXPECT_EQ(m_rig->core.rates.published().qmdot[0], 1.0);  // unguarded: the stub's, as is
    }
  }
}

}  // namespace
}  // namespace syncarm::app::test
