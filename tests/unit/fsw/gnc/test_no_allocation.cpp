// STYLE §4: the controller tick, the guidance step and the guidance-support
// functions allocate nothing after configure(); nor does the run-time
// assurance guard, in each of its modes.

#include <gtest/gtest.h>

#include "fsw/gnc/clearance.hpp"
#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/gnc/observation.hpp"
#include "fsw/gnc/closed_loop.hpp"
#include "fsw/gnc/reward.hpp"
#include "fsw/gnc/rta_guidance.hpp"
#include "fsw/gnc/success_monitor.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/unit/fsw/gnc/gnc_fixtures.hpp"
#include "tests/unit/fsw/gnc/rta_fixtures.hpp"

namespace syncarm::gnc {
namespace {

TEST(NoAllocation, ControllerGuidanceObservationRewardMonitor) {
  const model::RobotModel m = test::loadServicer();
  FeedbackLinearizationController ctrl;
  ASSERT_EQ(ctrl.configure(m, ControllerGains{}, ActuatorLimits{}), Status::kOk);
  DlsGuidance dls;
  ASSERT_EQ(dls.configure(m, DlsParams{}), Status::kOk);
  SuccessMonitor mon;
  ASSERT_EQ(mon.configure(SuccessThresholds{}, 0.3), Status::kOk);
  Reward reward;
  ClearanceMonitor clearance;
  ASSERT_EQ(clearance.configure(m.n, ClearanceGeometry{}), Status::kOk);
  ClearanceResult near;
  model::Transform oMt;
  model::RobotData data(m);
  BaseTrajectory traj;
  const RobotState x = test::nominalState(0.02);
  traj.configure(x.q.r0, x.q.q0, x.u.head<3>());
  ControlOutput out;
  out.tau = model::VectorU::Zero(kDof);
  EeState goal;
  ArmVector cmd;
  double sink = 0.0;
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());  // a zero below means something
  const syncarm::test::AllocationScope scope;
  for (int k = 0; k < 30; ++k) {
    const BaseReference ref = traj.at(0.01 * k);
    ASSERT_EQ(ctrl.step(x, ref, x.q.qm.head<7>(), ArmVector::Zero(), out), Status::kOk);
    sink += out.tau(0);
  }
  const EeState ee = measureEe(m, data, x);
  goal.p = ee.p + Eigen::Vector3d(0.1, 0.0, 0.0);
  const Observation o = buildObservation(x, ee, goal);
  const EeErrors e = eeErrors(x.q.q0, ee, goal);
  reward.reset(e);
  sink += reward.step(e);
  (void)mon.update(0.3, e);
  ASSERT_EQ(dls.step(GuidanceInput{o, x, goal, ee, 0.3}, cmd), Status::kOk);
  sink += cmd(0);
  oMt.p = ee.p + Eigen::Vector3d(0.5, 0.0, 0.0);  // the target near the EE
  ASSERT_EQ(clearance.check(m, data, oMt, near), Status::kOk);
  sink += near.clearance;
  EXPECT_EQ(scope.count(), 0U) << "allocations on the control / guidance path";
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(NoAllocation, RunTimeAssuranceInEachMode) {
  const model::RobotModel m = test::loadServicer();
  DlsGuidance primary, recovery;
  ASSERT_EQ(primary.configure(m, DlsParams{}), Status::kOk);
  ASSERT_EQ(recovery.configure(m, DlsParams{}), Status::kOk);
  RtaGuidance rta(primary, recovery);
  RtaSetup setup;
  setup.params.enabled = true;
  ASSERT_EQ(rta.configure(m, setup), Status::kOk);
  model::RobotData data(m);
  RobotState x = test::nominalState(0.02);
  const EeState ee = measureEe(m, data, x);
  EeState goal = ee;
  goal.p += Eigen::Vector3d(0.0, 0.0, 0.2);
  model::TargetState target;
  target.w = Eigen::Vector3d(0.0, 0.0, 0.02);
  DlsGuidance second;
  ASSERT_EQ(second.configure(m, DlsParams{}), Status::kOk);
  test::ScriptLaw wild = test::constantLaw(ArmVector::Constant(1.0));  // rad/s: out of range
  RtaGuidance holding(second, wild);
  ASSERT_EQ(holding.configure(m, setup), Status::kOk);
  ArmVector cmd;
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());
  const syncarm::test::AllocationScope scope;
  // Primary; then the arm through the target body: the recovery below its
  // floor, checked against the zero command too (no worse: it flies); and a
  // guard whose recovery commands out of range (HOLD).
  const Sensing s = sense(m, data, x, goal);
  const Status primaryStep = guide(rta, s, x, goal, target, 0.0, cmd);
  const RtaMode primaryMode = rta.mode();
  x.q.r0.z() += 4.6;
  const Sensing s2 = sense(m, data, x, goal);
  const Status recoveryStep = guide(rta, s2, x, goal, target, 0.3, cmd);
  const RtaMode recoveryMode = rta.mode();
  const bool stopAsked = rta.report().stopAsked;
  const Status holdStep = guide(holding, s2, x, goal, target, 0.3, cmd);
  const std::uint64_t allocations = scope.count();  // before any failure message allocates
  EXPECT_EQ(allocations, 0U) << "allocations in the RTA step";
  EXPECT_EQ(primaryStep, Status::kOk);
  EXPECT_EQ(primaryMode, RtaMode::kPrimary);
  EXPECT_EQ(recoveryStep, Status::kOk);
  EXPECT_EQ(recoveryMode, RtaMode::kRecovery);
  EXPECT_TRUE(stopAsked);
  EXPECT_EQ(holdStep, Status::kHold);
}

}  // namespace
}  // namespace syncarm::gnc
