// The run-time assurance guard (fsw/gnc/rta_guidance.hpp) in the kinematic
// rig (rta_fixtures.hpp: the arm follows its command exactly, so the
// predicted state is the next state):
// - a primary that drives the tool into the target's face is switched out
//   at the very step whose command would take the clearance below the
//   keep-out margin (a second monitor, at the state predicted here), and the
//   flown clearance never drops below it; the primary alone goes to contact;
// - a NaN, an out-of-range command and a failing status switch at once;
// - dwell and hysteresis in exact step counts, at most rta_max_returns
//   returns an episode; the recovery failing too
//   gives kHold, a zero command, latched until reset(); inside the keep-out
//   the recovery flies above its floor, and below it where it does better
//   than stopping;
// - the error-growth counter fires at exactly N steps;
// - off: the primary's step bit for bit, the recovery never runs;
// - statuses of bad inputs (test_rta_nominal.cpp: nominal states, bits).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/model/algorithms.hpp"
#include "tests/unit/fsw/gnc/rta_fixtures.hpp"

namespace syncarm::gnc {
namespace {

using test::kDt;
using test::kRadPerDeg;
using test::enabled;
using test::intoTheFace;
using test::RtaTest;
using test::ScriptLaw;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// The clearance (the groups the guard checks) at the configuration q, target at rest at I's origin.
double clearanceAt(const model::RobotModel& m, const model::Configuration& q) {
  ClearanceMonitor mon;
  EXPECT_EQ(mon.configure(m.n, ClearanceGeometry{}), Status::kOk);
  model::RobotData d(m);
  model::forwardKinematics(m, d, q);
  ClearanceResult c;
  EXPECT_EQ(mon.check(m, d, model::Transform{}, c, RtaSetup{}.groups), Status::kOk);
  return c.clearance;
}

TEST_F(RtaTest, APrimaryDrivingIntoTheFaceIsSwitchedOutBeforeTheKeepOut) {
  const double keepOut = ClearanceGeometry{}.keepOut;
  // The primary alone: it reaches contact (the case is a real one).
  {
    test::Rig rig(model);
    test::facingTheFace(rig, 0.25);
    ScriptLaw primary = intoTheFace(model, 0.05);
    double least = 1e9;
    for (int k = 0; k < 40; ++k) {
      ArmVector cmd;
      ASSERT_EQ(rig.guideOnce(primary, cmd), Status::kOk);
      rig.apply(cmd);
      least = std::min(least, clearanceAt(model, rig.x.q));
    }
    EXPECT_LT(least, 0.0);
  }
  test::Rig rig(model);
  test::facingTheFace(rig, 0.25);
  ScriptLaw primary = intoTheFace(model, 0.05);
  DlsGuidance dls;
  ASSERT_EQ(dls.configure(model, DlsParams{}), Status::kOk);
  RtaGuidance rta(primary, dls);
  ASSERT_EQ(rta.configure(model, enabled()), Status::kOk);
  int switchedAt = -1, firstBad = -1;
  for (int k = 0; k < 40; ++k) {
    ArmVector cmd;
    ASSERT_EQ(rig.guideOnce(rta, cmd), Status::kOk) << "step " << k;
    const RtaReport& r = rta.report();
    // The primary's command this step, predicted here on its own.
    model::Configuration next = rig.x.q;
    next.qm += kDt * primary.last;
    const double predicted = clearanceAt(model, next);
    if (firstBad < 0 && predicted < keepOut) firstBad = k;
    EXPECT_NEAR(r.primary.clearance, predicted - keepOut, 1e-9) << "step " << k;
    if (r.mode == RtaMode::kPrimary) {
      EXPECT_GE(predicted, keepOut) << "a primary command let through at step " << k;
      EXPECT_EQ(cmd, primary.last);
    }
    if (switchedAt < 0 && r.switched) {
      switchedAt = k;
      EXPECT_EQ(r.mode, RtaMode::kRecovery);
      EXPECT_NE(r.primaryFired & kRtaClearance, 0u);
    }
    rig.apply(cmd);
    EXPECT_GE(clearanceAt(model, rig.x.q), keepOut) << "flown clearance at step " << k;
  }
  ASSERT_GE(firstBad, 1);
  EXPECT_EQ(switchedAt, firstBad);
  EXPECT_GE(rta.report().toRecovery, 1u);
}

/// A primary whose command is good (zero) except at the steps `bad` gives
/// (NaN there), a recovery commanding zero: the mode at each step and the
/// last report.
struct ModeRun {
  std::vector<RtaMode> modes;
  RtaReport last;
};
ModeRun runModes(const model::RobotModel& m, const RtaSetup& s, int steps,
                 const std::function<bool(int)>& bad) {
  test::Rig rig(m);
  test::facingTheFace(rig, 0.5);
  ScriptLaw primary([&](int k, const GuidanceInput&, ArmVector& c) {
    if (bad(k)) c(2) = kNan;
    return Status::kOk;
  });
  ScriptLaw recovery = test::constantLaw(ArmVector::Zero());
  RtaGuidance rta(primary, recovery);
  EXPECT_EQ(rta.configure(m, s), Status::kOk);
  ModeRun run;
  for (int k = 0; k < steps; ++k) {
    ArmVector cmd;
    EXPECT_EQ(rig.guideOnce(rta, cmd), Status::kOk);
    EXPECT_TRUE(cmd.allFinite());
    run.modes.push_back(rta.mode());
  }
  run.last = rta.report();
  return run;
}

TEST_F(RtaTest, ANanCommandSwitchesAndTheDwellIsExact) {
  for (std::uint32_t dwell : {1u, 4u, 10u}) {
    RtaSetup s = enabled();
    s.params.dwellSteps = dwell;
    const ModeRun run = runModes(model, s, 30, [](int k) { return k == 3; });
    for (int k = 0; k < 30; ++k) {
      const bool recovering = k >= 3 && k < 3 + static_cast<int>(dwell);
      EXPECT_EQ(run.modes[static_cast<std::size_t>(k)],
                recovering ? RtaMode::kRecovery : RtaMode::kPrimary)
          << "dwell " << dwell << " step " << k;
    }
    EXPECT_EQ(run.last.toRecovery, 1u);
    EXPECT_EQ(run.last.toPrimary, 1u);
  }
  // A second fault inside the dwell does not extend it; one after the
  // return starts a new one.
  RtaSetup s = enabled();
  s.params.dwellSteps = 4;
  const ModeRun run = runModes(model, s, 20, [](int k) { return k == 3 || k == 5 || k == 9; });
  for (int k = 0; k < 20; ++k) {
    const bool recovering = (k >= 3 && k < 7) || (k >= 9 && k < 13);
    EXPECT_EQ(run.modes[static_cast<std::size_t>(k)],
              recovering ? RtaMode::kRecovery : RtaMode::kPrimary)
        << "step " << k;
  }
  EXPECT_EQ(run.last.toRecovery, 2u);
}

// A policy caught again after each return gets rta_max_returns returns and
// then the recovery to the episode's end; reset() gives it them again.
TEST_F(RtaTest, AfterMaxReturnsTheRecoveryFliesToTheEpisodesEnd) {
  for (std::uint32_t maxReturns : {1u, 2u, 3u}) {
    RtaSetup s = enabled();
    s.params.dwellSteps = 2;
    s.params.maxReturns = maxReturns;
    // Faults at 0, 4, 8, 12: each after the previous return (dwell 2).
    const ModeRun run = runModes(model, s, 24, [](int k) { return k % 4 == 0 && k <= 12; });
    const int lastReturnEnds = 4 * static_cast<int>(maxReturns);  // the fault that stays
    for (int k = 0; k < 24; ++k) {
      const bool recovering = k >= lastReturnEnds || k % 4 < 2;
      EXPECT_EQ(run.modes[static_cast<std::size_t>(k)], recovering ? RtaMode::kRecovery : RtaMode::kPrimary)
          << "max " << maxReturns << " step " << k;
    }
    EXPECT_EQ(run.last.toPrimary, maxReturns);
    EXPECT_EQ(run.last.toRecovery, maxReturns + 1);
  }
}

TEST_F(RtaTest, AnOutOfRangeCommandOrAFailingStatusSwitches) {
  for (int kind = 0; kind < 2; ++kind) {
    test::Rig rig(model);
    test::facingTheFace(rig, 0.5);
    ScriptLaw primary([kind](int k, const GuidanceInput&, ArmVector& c) {
      if (k != 2) return Status::kOk;
      if (kind == 1) return Status::kBadArgument;  // e.g. the engine's non-finite output
      c(0) = 1.01 * RtaSetup{}.rateLimit;
      return Status::kOk;
    });
    ScriptLaw recovery = test::constantLaw(ArmVector::Zero());
    RtaGuidance rta(primary, recovery);
    ASSERT_EQ(rta.configure(model, enabled()), Status::kOk);
    for (int k = 0; k < 3; ++k) {
      ArmVector cmd;
      ASSERT_EQ(rig.guideOnce(rta, cmd), Status::kOk);
    }
    EXPECT_EQ(rta.mode(), RtaMode::kRecovery);
    EXPECT_EQ(rta.report().primaryFired,
              kind == 1 ? std::uint32_t{kRtaLawStatus} : std::uint32_t{kRtaOutput});
    EXPECT_EQ(recovery.steps, 1);
  }
}

TEST_F(RtaTest, HysteresisThePrimaryReturnsOnlyWithTheReturnMargins) {
  test::Rig rig(model);
  test::facingTheFace(rig, 0.5);
  const double upper = model.limits[7].upper;
  // The wrist roll 2.5 deg from its limit: 0.5 deg inside the 2 deg margin,
  // short of the 1 deg return margin.
  rig.x.q.qm(6) = upper - 2.5 * kRadPerDeg;
  ScriptLaw primary([](int k, const GuidanceInput&, ArmVector& c) {
    if (k == 0) c(2) = kNan;
    return Status::kOk;
  });
  ScriptLaw recovery = test::constantLaw(ArmVector::Zero());
  RtaGuidance rta(primary, recovery);
  RtaSetup s = enabled();
  s.params.dwellSteps = 3;
  ASSERT_EQ(rta.configure(model, s), Status::kOk);
  std::vector<RtaMode> v;
  for (int k = 0; k < 12; ++k) {
    if (k == 8) rig.x.q.qm(6) = upper - 3.5 * kRadPerDeg;  // 1.5 deg inside: returns
    ArmVector cmd;
    ASSERT_EQ(rig.guideOnce(rta, cmd), Status::kOk);
    v.push_back(rta.mode());
    if (k == 5) {
      EXPECT_EQ(rta.report().primaryFired, std::uint32_t{kRtaJoints});
      EXPECT_NEAR(rta.report().primary.joint, 0.5 * kRadPerDeg, 1e-12);
    }
  }
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(v[static_cast<std::size_t>(k)], k < 8 ? RtaMode::kRecovery : RtaMode::kPrimary)
        << "step " << k;
  }
}

TEST_F(RtaTest, TheRecoveryFailingTooHoldsWithAZeroCommandUntilReset) {
  test::Rig rig(model);
  test::facingTheFace(rig, 0.012);  // 2 mm above the recovery floor (1 cm)
  ScriptLaw primary = intoTheFace(model, 0.05);
  ScriptLaw recovery = intoTheFace(model, 0.05);  // no better
  RtaGuidance rta(primary, recovery);
  ASSERT_EQ(rta.configure(model, enabled()), Status::kOk);
  ArmVector cmd = ArmVector::Constant(1.0);
  EXPECT_EQ(rig.guideOnce(rta, cmd), Status::kHold);
  EXPECT_EQ(cmd, ArmVector::Zero());
  const RtaReport& r = rta.report();
  EXPECT_EQ(r.mode, RtaMode::kHold);
  EXPECT_NE(r.recoveryFired & kRtaClearance, 0u);
  EXPECT_EQ(r.toHold, 1u);
  // Latched: even a good primary is not asked.
  ScriptLaw* p = &primary;
  const int before = p->steps;
  EXPECT_EQ(rig.guideOnce(rta, cmd), Status::kHold);
  EXPECT_EQ(p->steps, before);
  rta.reset();
  EXPECT_EQ(rta.mode(), RtaMode::kPrimary);
  EXPECT_EQ(rta.report().toHold, 0u);
  EXPECT_EQ(primary.resets, 2);  // configure() and reset()
  EXPECT_EQ(recovery.resets, 2);
}

// Inside the keep-out already (3 cm): the recovery's command flies while it
// keeps the recovery floor (rta_recovery_clearance_m, 1 cm), closer or not;
// below the floor (5 mm), one that backs away too slowly to regain it in a
// step still flies, as it leaves the clearance better than stopping would
// (the zero command's check, its margins in the report); one that creeps
// closer holds.
TEST_F(RtaTest, InsideTheKeepOutTheRecoveryKeepsItsFloorOrDoesNoWorseThanStopping) {
  const RtaSetup setup = enabled();
  const double keepOut = setup.clearance.keepOut, floor = setup.params.recoveryClearance;
  ASSERT_LT(floor, keepOut);
  struct Case {
    double gap, speed;  // m; m/s along the approach (negative: away)
    bool stopAsked, holds;
  };
  for (const Case c : {Case{0.02, 0.005, false, false}, Case{0.005, -0.005, true, false},
                       Case{0.005, 0.005, true, true}}) {
    test::Rig rig(model);
    test::facingTheFace(rig, c.gap);
    ScriptLaw primary = intoTheFace(model, 0.05);
    ScriptLaw recovery = intoTheFace(model, c.speed);
    RtaGuidance rta(primary, recovery);
    ASSERT_EQ(rta.configure(model, setup), Status::kOk);
    ArmVector cmd;
    const Status st = rig.guideOnce(rta, cmd);
    const RtaReport& r = rta.report();
    // Independent predictions: the recovery's command and the zero command.
    model::Configuration next = rig.x.q;
    next.qm += kDt * recovery.last;
    const double flown = clearanceAt(model, next), stopped = clearanceAt(model, rig.x.q);
    EXPECT_LT(flown, keepOut) << c.gap;
    EXPECT_EQ(flown >= floor, !c.stopAsked) << c.gap << " " << c.speed;
    EXPECT_NEAR(r.recovery.clearance, flown - keepOut, 1e-9);
    EXPECT_EQ(r.stopAsked, c.stopAsked);
    if (c.stopAsked) {
      EXPECT_NEAR(r.stop.clearance, stopped - keepOut, 1e-9);
      EXPECT_EQ(flown < stopped, c.holds);
    }
    if (!c.holds) {
      EXPECT_EQ(st, Status::kOk);
      EXPECT_EQ(r.mode, RtaMode::kRecovery);
      EXPECT_EQ(r.recoveryFired, 0u);
      EXPECT_EQ(cmd, recovery.last);
    } else {
      EXPECT_EQ(st, Status::kHold);
      EXPECT_EQ(r.mode, RtaMode::kHold);
      EXPECT_NE(r.recoveryFired & kRtaClearance, 0u);
      EXPECT_EQ(cmd, ArmVector::Zero());
    }
  }
}

TEST_F(RtaTest, TheErrorGrowingNStepsInARowSwitchesAtExactlyN) {
  for (std::uint32_t n : {3u, 7u}) {
    test::Rig rig(model);
    test::facingTheFace(rig, 0.8);
    // Joint 2 at 1 deg/s swings the EE sideways ~8 mm per step off the goal.
    ArmVector away = ArmVector::Zero();
    away(1) = 1.0 * kRadPerDeg;
    ScriptLaw primary = test::constantLaw(away);
    ScriptLaw recovery = test::constantLaw(ArmVector::Zero());
    RtaGuidance rta(primary, recovery);
    RtaSetup s = enabled();
    s.params.growthSteps = n;
    ASSERT_EQ(rta.configure(model, s), Status::kOk);
    int switchedAt = -1;
    for (int k = 0; k < 12 && switchedAt < 0; ++k) {
      ArmVector cmd;
      ASSERT_EQ(rig.guideOnce(rta, cmd), Status::kOk);
      if (rta.mode() == RtaMode::kRecovery) {
        switchedAt = k;
        EXPECT_EQ(rta.report().primaryFired, std::uint32_t{kRtaGrowth});
      } else {
        EXPECT_EQ(rta.report().growthRun, static_cast<std::uint32_t>(k));
      }
      rig.apply(cmd);
    }
    EXPECT_EQ(switchedAt, static_cast<int>(n)) << "N = " << n;
  }
}

TEST_F(RtaTest, OffItIsThePrimaryBitForBit) {
  test::Rig rig(model);
  test::facingTheFace(rig, 0.02);  // inside the keep-out: on, it would switch
  ScriptLaw primary = intoTheFace(model, 0.05);
  ScriptLaw recovery = test::constantLaw(ArmVector::Zero());
  ScriptLaw alone = intoTheFace(model, 0.05);
  RtaGuidance rta(primary, recovery);
  ASSERT_EQ(rta.configure(model, RtaSetup{}), Status::kOk);  // the default: off
  ArmVector a, b;
  ASSERT_EQ(rig.guideOnce(rta, a), Status::kOk);
  ASSERT_EQ(rig.guideOnce(alone, b), Status::kOk);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * kArmJoints), 0);
  EXPECT_EQ(recovery.steps, 0);
  EXPECT_EQ(rta.mode(), RtaMode::kPrimary);
  // The primary's status too.
  ScriptLaw none([](int, const GuidanceInput&, ArmVector&) { return Status::kSingular; });
  RtaGuidance off(none, recovery);
  ASSERT_EQ(off.configure(model, RtaSetup{}), Status::kOk);
  EXPECT_EQ(rig.guideOnce(off, a), Status::kSingular);
}

TEST_F(RtaTest, StatusesOfBadInputsAndNoPolicy) {
  test::Rig rig(model);
  test::facingTheFace(rig, 0.5);
  ScriptLaw primary = test::constantLaw(ArmVector::Zero());
  ScriptLaw recovery = test::constantLaw(ArmVector::Zero());
  RtaGuidance rta(primary, recovery);
  ArmVector cmd;
  EXPECT_EQ(rig.guideOnce(rta, cmd), Status::kNotConfigured);
  ASSERT_EQ(rta.configure(model, enabled()), Status::kOk);
  EXPECT_EQ(rig.guideOnce(rta, cmd), Status::kOk);
  // No target state.
  model::RobotData d(model);
  const Sensing s = sense(model, d, rig.x, rig.desired);
  EXPECT_EQ(rta.step(GuidanceInput{s.observation, rig.x, rig.desired, s.measured, 0.0}, cmd),
            Status::kBadArgument);
  rig.target.w.x() = kNan;
  EXPECT_EQ(rig.guideOnce(rta, cmd), Status::kBadArgument);
  rig.target.w.x() = 0.0;
  rig.x.u(3) = kNan;
  EXPECT_EQ(rig.guideOnce(rta, cmd), Status::kBadArgument);
  EXPECT_EQ(cmd, ArmVector::Zero());
  rig.x.u(3) = 0.0;
  // The primary without a policy image: its kNotConfigured, as is (the no-policy HOLD).
  ScriptLaw noImage([](int, const GuidanceInput&, ArmVector&) { return Status::kNotConfigured; });
  RtaGuidance g(noImage, recovery);
  ASSERT_EQ(g.configure(model, enabled()), Status::kOk);
  EXPECT_EQ(rig.guideOnce(g, cmd), Status::kNotConfigured);
  EXPECT_EQ(g.mode(), RtaMode::kPrimary);
}

}  // namespace
}  // namespace syncarm::gnc
