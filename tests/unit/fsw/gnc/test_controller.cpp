// Eq. 8 controller, base trajectory, joint-rate integrator and saturation.

#include <gtest/gtest.h>

#include "fsw/gnc/base_trajectory.hpp"
#include "fsw/gnc/controller.hpp"
#include "fsw/gnc/joint_rate_integrator.hpp"
#include "tests/unit/fsw/gnc/gnc_fixtures.hpp"

namespace syncarm::gnc {
namespace {

using test::kRadPerDeg;

TEST(AttitudeError, SmallRotationAboutBodyXIsTwiceTheVectorPart) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Quaterniond qStar =
      q * Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d e = attitudeError(q, qStar);
  EXPECT_NEAR(e.x(), 2.0 * std::sin(0.05), 1e-15);
  EXPECT_NEAR(e.y(), 0.0, 1e-15);
  EXPECT_NEAR(e.z(), 0.0, 1e-15);
  // q and -q are the same attitude: the error must not flip.
  Eigen::Quaterniond neg = qStar;
  neg.coeffs() *= -1.0;
  EXPECT_TRUE(attitudeError(q, neg).isApprox(e, 1e-14));
}

TEST(BaseTrajectory, SpinsAboutTheBodyAxisAtTheCommandedRate) {
  BaseTrajectory traj;
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(-0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()));
  traj.configure(Eigen::Vector3d(0, 0, -5), q0, Eigen::Vector3d(0.02, 0, 0));
  const BaseReference r = traj.at(50.0);
  // Body X = inertial z: a body-X spin is a rotation about I's z by 1 rad.
  const Eigen::Quaterniond expected =
      Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())) * q0;
  EXPECT_NEAR(r.q0.angularDistance(expected), 0.0, 1e-12);
  EXPECT_EQ(r.r0, Eigen::Vector3d(0, 0, -5));
  EXPECT_EQ(r.r0dot, Eigen::Vector3d::Zero());
}

TEST(JointRateIntegrator, IntegratesTheHeldCommandAtTheControlRate) {
  JointRateIntegrator integ;
  ArmVector q0 = ArmVector::LinSpaced(0.1, 0.7);
  integ.reset(q0);
  EXPECT_EQ(integ.qmdotStar(), ArmVector::Zero());
  const ArmVector cmd = ArmVector::Constant(3.0 * kRadPerDeg);
  integ.setCommand(cmd, 1e9);
  for (int k = 0; k < 30; ++k) integ.advance(0.01);
  EXPECT_TRUE(integ.qmStar().isApprox(q0 + 0.3 * cmd, 1e-14));
  EXPECT_EQ(integ.qmdotStar(), cmd);
}

TEST(Saturation, ClampsEachGroupAndCounts) {
  ActuatorLimits lim;
  SaturationCounters c;
  model::VectorU tau = model::VectorU::Zero(kDof);
  EXPECT_FALSE(saturate(lim, tau, c));
  tau << 25, -1, 0, 0, -60, 0, 150, 0, 0, 0, 0, 0, -101;
  EXPECT_TRUE(saturate(lim, tau, c));
  EXPECT_EQ(tau(0), 20.0);
  EXPECT_EQ(tau(4), -50.0);
  EXPECT_EQ(tau(6), 100.0);
  EXPECT_EQ(tau(12), -100.0);
  EXPECT_EQ(tau(1), -1.0);
  EXPECT_EQ(c.baseTorqueTicks, 1U);
  EXPECT_EQ(c.baseForceTicks, 1U);
  EXPECT_EQ(c.jointTorqueTicks, 1U);
  EXPECT_EQ(c.clampedComponents, 4U);
}

class ControllerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model = test::loadServicer();
    ASSERT_EQ(ctrl.configure(model, gains, limits), Status::kOk);
  }
  model::RobotModel model;
  ControllerGains gains;
  ActuatorLimits limits;
  FeedbackLinearizationController ctrl;
};

TEST_F(ControllerTest, TorqueIsHTimesThePdAccelerationPlusCu) {
  RobotState x = test::nominalState(0.03);
  x.u.tail<7>() << 0.01, -0.02, 0.03, 0.0, 0.01, -0.01, 0.02;
  x.u.segment<3>(3) << 0.001, -0.002, 0.0005;
  x.q.r0 += Eigen::Vector3d(0.002, -0.001, 0.003);
  BaseReference ref;
  ref.r0 = Eigen::Vector3d(0, 0, -5);
  ref.q0 =
      x.q.q0 * Eigen::Quaterniond(Eigen::AngleAxisd(0.002, Eigen::Vector3d(0, 1, 1).normalized()));
  ref.w0 = Eigen::Vector3d(0.03, 0, 0);
  const ArmVector qmStar = x.q.qm.head<7>() + ArmVector::Constant(0.3 * kRadPerDeg);
  const ArmVector qmdotStar = ArmVector::Constant(1.0 * kRadPerDeg);
  ControlOutput out;
  ASSERT_EQ(ctrl.step(x, ref, qmStar, qmdotStar, out), Status::kOk);
  // Independent evaluation: CRBA's H times the hand-built PD vector, plus C u.
  model::RobotData data(model);
  model::VectorU a(kDof);
  const Eigen::Quaterniond qe = x.q.q0.conjugate() * ref.q0;
  a.head<3>() = gains.baseKp * 2.0 * qe.vec() + gains.baseKd * (qe * ref.w0 - x.u.head<3>());
  a.segment<3>(3) = gains.baseKp * (ref.r0 - x.q.r0) - gains.baseKd * x.u.segment<3>(3);
  a.tail<7>() =
      gains.armKp * (qmStar - x.q.qm.head<7>()) + gains.armKd * (qmdotStar - x.u.tail<7>());
  const model::MatrixU H = model::crba(model, data, x.q);
  const model::VectorU expected = H * a + model::nonlinearEffects(model, data, x.q, x.u);
  ASSERT_LT(expected.cwiseAbs().maxCoeff(), 20.0);  // the case stays unsaturated
  EXPECT_FALSE(out.saturated);
  EXPECT_LT((out.tau - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.norm()));
}

TEST_F(ControllerTest, RejectsBadStateAndSafesTheOutput) {
  RobotState x = test::nominalState();
  x.u(3) = std::nan("");
  ControlOutput out;
  EXPECT_EQ(ctrl.step(x, BaseReference{}, ArmVector::Zero(), ArmVector::Zero(), out),
            Status::kBadArgument);
  EXPECT_EQ(out.tau, model::VectorU::Zero(kDof));
  FeedbackLinearizationController unconfigured;
  EXPECT_EQ(unconfigured.step(test::nominalState(), BaseReference{}, ArmVector::Zero(),
                              ArmVector::Zero(), out),
            Status::kNotConfigured);
}

TEST_F(ControllerTest, SaturatesALargeStepAndCountsIt) {
  const RobotState x = test::nominalState();
  BaseReference ref;
  ref.r0 = x.q.r0 + Eigen::Vector3d(10, 0, 0);  // 10 m position error: far over 50 N
  ref.q0 = x.q.q0;
  ControlOutput out;
  ASSERT_EQ(ctrl.step(x, ref, x.q.qm.head<7>(), ArmVector::Zero(), out), Status::kOk);
  EXPECT_TRUE(out.saturated);
  EXPECT_LE(out.tau.segment<3>(3).cwiseAbs().maxCoeff(), limits.baseForce);
  EXPECT_EQ(ctrl.counters().baseForceTicks, 1U);
}

}  // namespace
}  // namespace syncarm::gnc
