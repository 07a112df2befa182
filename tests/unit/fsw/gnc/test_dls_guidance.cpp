// DLS guidance baseline: kinematic convergence on a fixed base, rate limit,
// and the null-space term leaving the EE twist unchanged.

#include <gtest/gtest.h>

#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/gnc/observation.hpp"
#include "tests/unit/fsw/gnc/gnc_fixtures.hpp"

namespace syncarm::gnc {
namespace {

using test::kRadPerDeg;

class DlsTest : public ::testing::Test {
 protected:
  void SetUp() override { model = test::loadServicer(); }

  /// Guidance step at state x for a goal `desired`; returns the command.
  ArmVector command(DlsGuidance& g, const RobotState& x, const EeState& desired) {
    model::RobotData data(model);
    const EeState ee = measureEe(model, data, x);
    const Observation o = buildObservation(x, ee, desired);
    ArmVector cmd;
    EXPECT_EQ(g.step(GuidanceInput{o, x, desired, ee, 0.0}, cmd), Status::kOk);
    return cmd;
  }

  model::RobotModel model;
};

TEST_F(DlsTest, ConvergesKinematicallyToA6DPoseGoal) {
  DlsGuidance g;
  ASSERT_EQ(g.configure(model, DlsParams{}), Status::kOk);
  RobotState x = test::nominalState();
  model::RobotData data(model);
  const EeState start = measureEe(model, data, x);
  EeState goal = start;
  goal.p += x.q.q0 * Eigen::Vector3d(1.5, 0.3, -0.2);  // 1.5 m further along X_B
  goal.R = start.R *
           Eigen::AngleAxisd(60 * kRadPerDeg, Eigen::Vector3d::UnitX()).toRotationMatrix() *
           Eigen::AngleAxisd(8 * kRadPerDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // Ideal joint-rate tracking: qm integrates the command over each 0.3 s step.
  for (int k = 0; k < 1400; ++k) {
    const ArmVector cmd = command(g, x, goal);
    ASSERT_LE(cmd.cwiseAbs().maxCoeff(), 3.0 * kRadPerDeg + 1e-15);
    x.q.qm += 0.3 * cmd;
  }
  const EeErrors e = eeErrors(x.q.q0, measureEe(model, data, x), goal);
  EXPECT_LT(e.rNorm, 1e-6);
  EXPECT_LT(e.theta, 1e-6);
}

TEST_F(DlsTest, NullSpaceTermDoesNotMoveTheEndEffector) {
  DlsParams withNull;
  withNull.kNull = 0.01;
  withNull.rateLimit = 1.0;  // no scaling in this comparison
  DlsParams noNull = withNull;
  noNull.kNull = 0.0;
  DlsGuidance a, b;
  ASSERT_EQ(a.configure(model, withNull), Status::kOk);
  ASSERT_EQ(b.configure(model, noNull), Status::kOk);
  RobotState x = test::nominalState();
  // Off Eq. 15's symmetric tent, where the manipulability gradient has a self-motion part.
  x.q.qm.head<7>() += ArmVector(10, -8, 12, 6, -9, 7, 5) * kRadPerDeg;
  model::RobotData data(model);
  EeState goal = measureEe(model, data, x);
  goal.p += Eigen::Vector3d(0.01, 0.0, 0.02);
  const ArmVector ca = command(a, x, goal), cb = command(b, x, goal);
  EXPECT_GT((ca - cb).norm(), 1e-4);  // the term is active...
  const ArmJacobian J = armJacobian(model::eeJacobian(model, data, x.q));
  EXPECT_LT((J * (ca - cb)).norm(), 1e-6 * (ca - cb).norm());  // ...but only in the null space
}

TEST_F(DlsTest, ScalesTheWholeCommandToTheRateLimit) {
  DlsGuidance g;
  ASSERT_EQ(g.configure(model, DlsParams{}), Status::kOk);
  const RobotState x = test::nominalState();
  model::RobotData data(model);
  EeState goal = measureEe(model, data, x);
  goal.p += Eigen::Vector3d(0.0, 0.0, 2.0);
  const ArmVector cmd = command(g, x, goal);
  EXPECT_NEAR(cmd.cwiseAbs().maxCoeff(), 3.0 * kRadPerDeg, 1e-15);
  DlsGuidance unconfigured;
  ArmVector out;
  const Observation o = Observation::Zero();
  EXPECT_EQ(unconfigured.step(GuidanceInput{o, x, goal, goal, 0.0}, out), Status::kNotConfigured);
  EXPECT_EQ(out, ArmVector::Zero());
}

}  // namespace
}  // namespace syncarm::gnc
