// The run-time assurance envelope (fsw/gnc/rta_envelope.hpp) against facts
// computed here on their own: the predicted state by Eigen's AngleAxis (the
// guard uses det::sincos), the clearance by a second monitor at that state,
// sigma_min and the joint margins from the model at that state; the output
// check at the rate limit (and its float32 rounding); configure()'s refusals.
#include <gtest/gtest.h>

#include <limits>

#include "fsw/gnc/singularity.hpp"
#include "fsw/model/algorithms.hpp"
#include "tests/unit/fsw/gnc/rta_fixtures.hpp"

namespace syncarm::gnc {
namespace {

using test::kDt;
using test::kRadPerDeg;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

class RtaEnvelopeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model = test::loadServicer();
    ASSERT_EQ(env.configure(model, RtaSetup{}), Status::kOk);
  }
  model::RobotModel model;
  RtaEnvelope env;
};

TEST_F(RtaEnvelopeTest, ThePredictionIsOneAgentStepAtTheCommandAndTheCurrentRates) {
  RobotState x = test::nominalState(2.0 * kRadPerDeg);
  x.u.segment<3>(3) = Eigen::Vector3d(0.01, -0.02, 0.005);  // base drifting, m/s
  model::TargetState target;
  target.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  target.w = Eigen::Vector3d(0.001, -0.002, 2.5 * kRadPerDeg);
  ArmVector cmd;
  cmd << 1, -2, 3, -1, 2, -3, 0.5;
  cmd *= kRadPerDeg;
  RtaMargins m;
  (void)env.check(x, target, cmd, RtaExtra{}, m);
  const model::Configuration& q = env.predicted();
  for (int i = 0; i < kArmJoints; ++i) EXPECT_EQ(q.qm(i), x.q.qm(i) + kDt * cmd(i));
  EXPECT_LT((q.r0 - (x.q.r0 + kDt * x.u.segment<3>(3))).norm(), 1e-15);
  const Eigen::Vector3d w0 = x.u.head<3>();
  const Eigen::Quaterniond q0 = x.q.q0 * Eigen::AngleAxisd(kDt * w0.norm(), w0.normalized());
  EXPECT_LT(q.q0.angularDistance(q0), 1e-14);
  const Eigen::Matrix3d RIT =
      (target.q * Eigen::AngleAxisd(kDt * target.w.norm(), target.w.normalized()))
          .toRotationMatrix();
  EXPECT_LT((env.predictedTarget().R - RIT).norm(), 1e-14);
  EXPECT_EQ(env.predictedTarget().p, Eigen::Vector3d::Zero());
}

TEST_F(RtaEnvelopeTest, MarginsAreTheMonitorSigmaAndLimitsAtThePredictedState) {
  test::Rig rig(model);
  test::facingTheFace(rig, 0.20);
  ArmVector cmd;
  cmd << 0.5, -1.0, 0.3, 2.0, -0.4, 1.5, 0.2;
  cmd *= kRadPerDeg;
  RtaMargins m;
  const std::uint32_t fired = env.check(rig.x, rig.target, cmd, RtaExtra{}, m);
  EXPECT_EQ(fired, 0u);
  // The same predicted configuration, on its own.
  model::Configuration q = rig.x.q;
  q.qm += kDt * cmd;
  model::RobotData d(model);
  const double sigma = sigmaMin(armJacobian(model::eeJacobian(model, d, q)));
  ClearanceMonitor mon;
  ASSERT_EQ(mon.configure(model.n, ClearanceGeometry{}), Status::kOk);
  ClearanceResult c;
  ASSERT_EQ(mon.check(model, d, model::Transform{}, c, RtaSetup{}.groups), Status::kOk);
  const RtaSetup s;
  EXPECT_NEAR(m.clearance, c.clearance - s.clearance.keepOut, 1e-12);
  EXPECT_EQ(m.pair, c.pairIndex);
  EXPECT_NEAR(m.sigma, sigma - s.params.sigmaMin, 1e-12);
  double joint = 1e9;
  for (int i = 0; i < kArmJoints; ++i) {
    const model::JointLimits& l = model.limits[static_cast<std::size_t>(i + 1)];
    joint = std::min({joint, q.qm(i) - l.lower, l.upper - q.qm(i)});
  }
  EXPECT_NEAR(m.joint, joint - s.params.jointMargin, 1e-12);
  EXPECT_EQ(m.rate, s.rateLimit - 2.0 * kRadPerDeg);
  // Required margins beyond these values fire each check.
  EXPECT_EQ(env.check(rig.x, rig.target, cmd, RtaExtra{m.clearance + 1e-6, 0.0, 0.0}, m),
            std::uint32_t{kRtaClearance});
  EXPECT_EQ(env.check(rig.x, rig.target, cmd, RtaExtra{0.0, m.sigma + 1e-6, 0.0}, m),
            std::uint32_t{kRtaSigma});
  EXPECT_EQ(env.check(rig.x, rig.target, cmd, RtaExtra{0.0, 0.0, m.joint + 1e-6}, m),
            std::uint32_t{kRtaJoints});
}

TEST_F(RtaEnvelopeTest, EachCheckFiresOnItsOwnCase) {
  test::Rig rig(model);
  RtaMargins m;
  // Clearance: the tool 2 cm from the face (keep-out 3 cm), a zero command.
  test::facingTheFace(rig, 0.02);
  EXPECT_EQ(env.check(rig.x, rig.target, ArmVector::Zero(), RtaExtra{}, m),
            std::uint32_t{kRtaClearance});
  EXPECT_NEAR(m.clearance, 0.02 - 0.03, 1e-9);  // the tool face-on: the monitor is exact
  // sigma_min: the straight zero configuration (singular).
  RobotState x = test::nominalState();
  x.q.qm.setZero();
  x.q.qm(1) = 0.3 * kRadPerDeg;
  EXPECT_NE(env.check(x, rig.target, ArmVector::Zero(), RtaExtra{}, m) & kRtaSigma, 0u);
  EXPECT_LT(m.sigma, 0.0);
  // Joint limits: the wrist roll (joint 7, the tool's own axis: the shape
  // does not change) at 1 deg from its +2 pi limit (margin 2 deg).
  x = test::nominalState();
  x.q.qm(6) = model.limits[7].upper - 1.0 * kRadPerDeg;
  EXPECT_EQ(env.check(x, rig.target, ArmVector::Zero(), RtaExtra{}, m), std::uint32_t{kRtaJoints});
  EXPECT_NEAR(m.joint, -1.0 * kRadPerDeg, 1e-12);
  // ... and the command that would carry it there from 2.5 deg inside.
  x.q.qm(6) = model.limits[7].upper - 2.5 * kRadPerDeg;
  ArmVector up = ArmVector::Zero();
  up(6) = 3.0 * kRadPerDeg;  // +0.9 deg in one step: 1.6 deg from the limit
  EXPECT_EQ(env.check(x, rig.target, up, RtaExtra{}, m), std::uint32_t{kRtaJoints});
  EXPECT_EQ(env.check(x, rig.target, -up, RtaExtra{}, m), 0u);
}

TEST_F(RtaEnvelopeTest, OutputMustBeFiniteAndWithinTheRateLimit) {
  const RobotState x = test::nominalState();
  const model::TargetState target;
  const double limit = RtaSetup{}.rateLimit;
  RtaMargins m;
  ArmVector c = ArmVector::Constant(limit);
  EXPECT_EQ(env.check(x, target, c, RtaExtra{}, m), 0u) << "at the limit";
  EXPECT_EQ(m.rate, 0.0);
  // The policy engine's float32 action scale of 3 deg/s, widened back.
  c(2) = -static_cast<double>(static_cast<float>(limit));
  EXPECT_EQ(env.check(x, target, c, RtaExtra{}, m), 0u) << "float32 rounding of the limit";
  c(2) = 1.001 * limit;
  EXPECT_EQ(env.check(x, target, c, RtaExtra{}, m), std::uint32_t{kRtaOutput});
  EXPECT_LT(m.rate, 0.0);
  c(2) = kNan;
  EXPECT_EQ(env.check(x, target, c, RtaExtra{}, m), std::uint32_t{kRtaOutput});
  EXPECT_EQ(m.rate, -std::numeric_limits<double>::infinity());
  c(2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(env.check(x, target, c, RtaExtra{}, m), std::uint32_t{kRtaOutput});
}

TEST_F(RtaEnvelopeTest, ConfigureRefusesBadParameters) {
  const auto refused = [&](auto edit) {
    RtaSetup s;
    edit(s);
    RtaEnvelope e;
    return e.configure(model, s) == Status::kBadArgument;
  };
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.sigmaMin = s.singularityThreshold; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.sigmaMin = kNan; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.dwellSteps = 0; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.growthSteps = 0; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.jointMargin = -0.01; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.returnClearance = kNan; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.returnSigma = -1.0; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.growthPosition = -1e-3; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.growthAngle = kNan; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.recoveryClearance = -1e-3; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.recoveryClearance = s.clearance.keepOut + 1e-9; }));
  EXPECT_FALSE(refused([](RtaSetup& s) { s.params.recoveryClearance = s.clearance.keepOut; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.params.jointMargin = 6.3; }));  // > half of 4 pi
  EXPECT_TRUE(refused([](RtaSetup& s) { s.stepS = 0.0; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.rateLimit = 0.0; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.rateLimit = kNan; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.clearance.keepOut = -0.01; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.clearance.linkRadius = 0.0; }));
  EXPECT_TRUE(refused([](RtaSetup& s) { s.groups = 8u; }));
  EXPECT_FALSE(refused([](RtaSetup&) {}));
  model::RobotModel six = model;
  six.n = 6;
  RtaEnvelope e;
  EXPECT_EQ(e.configure(six, RtaSetup{}), Status::kBadArgument);
  RtaMargins m;
  EXPECT_EQ(e.check(test::nominalState(), model::TargetState{}, ArmVector::Zero(), RtaExtra{}, m),
            std::uint32_t{kRtaPredict})
      << "unconfigured: a violation";
}

TEST(RtaRotation, TheQuaternionOfARotationVectorIsAngleAxis) {
  const Eigen::Vector3d phi(0.02, -0.5, 1.3);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(phi.norm(), phi.normalized()));
  EXPECT_LT(rotationQuaternion(phi).angularDistance(q), 1e-15);
  EXPECT_EQ(rotationQuaternion(Eigen::Vector3d::Zero()).coeffs(),
            Eigen::Quaterniond::Identity().coeffs());
}

}  // namespace
}  // namespace syncarm::gnc
