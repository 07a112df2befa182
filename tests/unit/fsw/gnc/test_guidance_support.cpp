// Observation (SPEC §6), reward (Eq. 11-13), success monitor and singularity
// measure against hand-computed cases.

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "fsw/gnc/observation.hpp"
#include "fsw/gnc/reward.hpp"
#include "fsw/gnc/singularity.hpp"
#include "fsw/gnc/success_monitor.hpp"
#include "tests/unit/fsw/gnc/gnc_fixtures.hpp"

namespace syncarm::gnc {
namespace {

using test::kRadPerDeg;

/// Base q_IB of SPEC §4 (X_B = z_I, Y_B = y_I, Z_B = -x_I).
Eigen::Quaterniond baseAttitude() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()));
}

TEST(Observation, HandComputedCase) {
  RobotState x = test::nominalState();
  x.q.q0 = baseAttitude();
  x.q.qm << 1, 2, 3, 4, 5, 6, 7;
  x.u.tail<7>() << -1, -2, -3, -4, -5, -6, -7;
  EeState ee;
  ee.p = Eigen::Vector3d(0.5, 0.0, -1.0);
  ee.v = Eigen::Vector3d(0.1, 0.0, 0.0);
  ee.w = Eigen::Vector3d(0.0, 0.0, 0.02);
  EeState des;
  des.p = ee.p + Eigen::Vector3d(1, 2, 3);
  des.R = Eigen::AngleAxisd(30 * kRadPerDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  des.v = Eigen::Vector3d(0.1, 0.2, 0.3);
  des.w = Eigen::Vector3d(0.0, 0.0, 0.05);
  const Observation o = buildObservation(x, ee, des);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(o(kObsQm + i), i + 1.0);
    EXPECT_EQ(o(kObsQmdot + i), -(i + 1.0));
  }
  // R_BI = R_IB^T maps I's (x, y, z) to B's (z, y, -x).
  EXPECT_NEAR(o(kObsR + 0), 3.0, 1e-15);
  EXPECT_NEAR(o(kObsR + 1), 2.0, 1e-15);
  EXPECT_NEAR(o(kObsR + 2), -1.0, 1e-15);
  const double c = std::cos(30 * kRadPerDeg), s = std::sin(30 * kRadPerDeg);
  const double dcm[9] = {c, -s, 0, s, c, 0, 0, 0, 1};  // R_EE = I: DCM~ = R*, row-major
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(o(kObsDcm + i), dcm[i], 1e-15);
  EXPECT_NEAR(o(kObsV + 0), 0.3, 1e-15);
  EXPECT_NEAR(o(kObsV + 1), 0.2, 1e-15);
  EXPECT_NEAR(o(kObsV + 2), 0.0, 1e-15);
  EXPECT_NEAR(o(kObsW + 0), 0.03, 1e-15);
  EXPECT_NEAR(o(kObsW + 1), 0.0, 1e-15);
  EXPECT_NEAR(o(kObsW + 2), 0.0, 1e-15);

  const EeErrors e = eeErrors(x.q.q0, ee, des);
  EXPECT_NEAR(e.rAx, 3.0, 1e-15);
  EXPECT_NEAR(e.rTx, std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(e.rNorm, std::sqrt(14.0), 1e-15);
  EXPECT_NEAR(e.theta, 30 * kRadPerDeg, 1e-15);
}

TEST(RotationAngle, AccurateNearZeroAndPi) {
  EXPECT_NEAR(rotationAngle(Eigen::AngleAxisd(1e-9, Eigen::Vector3d::UnitY()).toRotationMatrix()),
              1e-9, 1e-20);
  EXPECT_NEAR(rotationAngle(
                  Eigen::AngleAxisd(std::numbers::pi - 1e-6, Eigen::Vector3d(1, 1, 0).normalized())
                      .toRotationMatrix()),
              std::numbers::pi - 1e-6, 1e-9);
}

TEST(Reward, Equations11To13HandComputed) {
  EeErrors a;
  a.rAx = 0.3;
  a.rTx = 0.4;
  a.rNorm = 0.5;
  a.theta = 0.2;
  const double Ua = -0.5 + 10 / 1.3 + 10 / 1.4 + 10 / 1.2;
  EXPECT_NEAR(potential(a), Ua, 1e-14);
  EeErrors b;  // closer, inside 5 cm / 5 deg: bonus
  b.rAx = 0.03;
  b.rTx = 0.04;
  b.rNorm = 0.05;
  b.theta = 0.05;
  const double Ub = -0.05 + 10 / 1.03 + 10 / 1.04 + 10 / 1.05;
  Reward r;
  r.reset(a);
  EXPECT_NEAR(r.step(b), (Ub - Ua) + 0.01, 1e-12);  // progress, plus the bonus
  EXPECT_NEAR(r.step(a), 1.5 * (Ua - Ub), 1e-12);   // regress: x 1.5, no bonus
  EXPECT_NEAR(r.step(a), 0.0, 1e-15);               // dU = 0 counts as >= 0
}

TEST(SuccessMonitor, FirstEntryLongestRunAndFinalErrors) {
  SuccessThresholds th;
  th.position = 0.05;
  th.angle = 5 * kRadPerDeg;
  th.hold = 0.9;  // 3 samples of 0.3 s
  SuccessMonitor m;
  ASSERT_EQ(m.configure(th, 0.3), Status::kOk);
  EeErrors in;
  in.rAx = 0.01;
  in.rTx = 0.049;
  in.theta = 4.9 * kRadPerDeg;
  EeErrors outPos = in;
  outPos.rTx = 0.05;  // on the threshold: outside (strict)
  EeErrors outAng = in;
  outAng.theta = 5.1 * kRadPerDeg;
  const EeErrors seq[] = {outPos, in, in, outAng, in, in, outPos, in};
  for (int i = 0; i < 8; ++i) m.update(0.3 * (i + 1), seq[i]);
  const SuccessReport& r = m.report();
  EXPECT_TRUE(r.entered);
  EXPECT_NEAR(r.firstEntryTime, 0.6, 1e-15);
  EXPECT_NEAR(r.longestInside, 0.6, 1e-15);
  EXPECT_NEAR(r.totalInside, 1.5, 1e-12);
  EXPECT_FALSE(r.success);  // longest run 2 samples < 3
  m.update(2.7, in);
  m.update(3.0, in);
  EXPECT_TRUE(m.report().success);  // samples 8..10: 3 in a row
  EXPECT_NEAR(m.report().longestInside, 0.9, 1e-12);
  EXPECT_EQ(m.report().final.rTx, in.rTx);
  m.reset();
  EXPECT_FALSE(m.report().entered);
  EXPECT_EQ(m.report().firstEntryTime, -1.0);
}

TEST(SuccessMonitor, ThirtySecondsIsExactlyOneHundredSteps) {
  SuccessMonitor m;
  ASSERT_EQ(m.configure(SuccessThresholds{}, 0.3), Status::kOk);
  EeErrors in;
  for (int i = 0; i < 99; ++i) m.update(0.3 * i, in);
  EXPECT_FALSE(m.report().success);
  m.update(30.0, in);
  EXPECT_TRUE(m.report().success);
  EXPECT_EQ(m.configure(SuccessThresholds{}, 0.0), Status::kBadArgument);
}

TEST(Singularity, SigmaMinMatchesSvdAndDetectsTheStretchedArm) {
  ArmJacobian J;
  J << 1, 2, 0, 0, 1, 0, 3, 0, 1, 0.5, 0, 0, 2, 0, 0, 0, 1, 0.2, 0, 0, 1, 4, 0, 0, 1, 0, 0, 2, 0, 1,
      0, 0, 3, 0, 1, 0, 0, 1, 0, 0, 0.5, 0.1;
  const Eigen::JacobiSVD<ArmJacobian> svd(J);
  EXPECT_NEAR(sigmaMin(J), svd.singularValues()(5), 1e-12);
  double prod = 1.0;
  for (int i = 0; i < 6; ++i) prod *= svd.singularValues()(i);
  EXPECT_NEAR(manipulability(J), prod, 1e-9 * prod);
  // Zero configuration: J1, J3, J5 and J7 share the x axis -> rank < 6.
  const model::RobotModel m = test::loadServicer();
  model::RobotData data(m);
  const model::Configuration zero = model::Configuration::zero(m);
  EXPECT_LT(sigmaMin(armJacobian(model::eeJacobian(m, data, zero))), 1e-9);
  // Eq. 15's tent shape is well away from singular.
  const RobotState x = test::nominalState();
  EXPECT_GT(sigmaMin(armJacobian(model::eeJacobian(m, data, x.q))), 0.1);
}

}  // namespace
}  // namespace syncarm::gnc
