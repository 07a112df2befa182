// The rotation helpers of fsw/model/rotation.hpp (det::sincos / det::atan2)
// against Eigen::AngleAxisd, a second implementation on libm's sin, cos and
// atan2: the same rotations to ~1e-15 on random axes and angles, and the
// edge cases (identity, half turn, tiny angles, w < 0).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "fsw/model/rotation.hpp"
#include "tests/unit/fsw/model/model_fixtures.hpp"

namespace syncarm::model::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 2e-15;

Eigen::Vector3d randomAxis(Rng& rng) {
  return Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
}

TEST(Rotation, AxisRotationIsEigensAngleAxis) {
  Rng rng(11);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d a = randomAxis(rng);
    const double q = rng.uniform(-7.0, 7.0);
    const Eigen::Matrix3d eigen = Eigen::AngleAxisd(q, a).toRotationMatrix();
    EXPECT_LT((axisRotation(a, q) - eigen).cwiseAbs().maxCoeff(), kTol) << q;
  }
}

TEST(Rotation, AxisAngleQuaternionIsEigensAngleAxis) {
  Rng rng(12);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d a = randomAxis(rng);
    const double q = rng.uniform(-7.0, 7.0);
    const Eigen::Quaterniond eigen(Eigen::AngleAxisd(q, a));
    EXPECT_LT((axisAngleQuaternion(a, q).coeffs() - eigen.coeffs()).cwiseAbs().maxCoeff(), kTol);
  }
  const Eigen::Quaterniond id = axisAngleQuaternion(Eigen::Vector3d::UnitX(), 0.0);
  EXPECT_EQ(id.w(), 1.0);
  EXPECT_EQ(id.vec().norm(), 0.0);
}

TEST(Rotation, QuaternionAngleAndRotationVectorAreEigensAngleAxis) {
  Rng rng(13);
  for (int i = 0; i < 2000; ++i) {
    // Random unit quaternions, both signs of w (the angle is in [0, pi] either way).
    const Eigen::Quaterniond q = Eigen::Quaterniond(rng.uniform(-1, 1), rng.uniform(-1, 1),
                                                    rng.uniform(-1, 1), rng.uniform(-1, 1))
                                     .normalized();
    const Eigen::AngleAxisd eigen(q);
    EXPECT_NEAR(quaternionAngle(q), eigen.angle(), kTol);
    EXPECT_LT((rotationVector(q) - eigen.angle() * eigen.axis()).cwiseAbs().maxCoeff(), 4e-15);
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Eigen::AngleAxisd eigenR(R);
    EXPECT_LT((rotationVector(R) - eigenR.angle() * eigenR.axis()).cwiseAbs().maxCoeff(), 4e-15);
  }
}

TEST(Rotation, EdgeCases) {
  EXPECT_EQ(rotationVector(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero());
  EXPECT_EQ(quaternionAngle(Eigen::Quaterniond::Identity()), 0.0);
  // Tiny angles: |v| below epsilon takes the rescaled norm, as Eigen does.
  for (double angle : {1e-300, 1e-20, 1e-10, 1e-5}) {
    const Eigen::Vector3d a = Eigen::Vector3d(1, 2, -2) / 3.0;
    const Eigen::Quaterniond q = axisAngleQuaternion(a, angle);
    EXPECT_NEAR(quaternionAngle(q) / angle, 1.0, 1e-15) << angle;
    EXPECT_LT((rotationVector(q) / angle - a).cwiseAbs().maxCoeff(), 1e-15) << angle;
  }
  // Half turn, and w < 0 (the same rotation as -q).
  const Eigen::Quaterniond half = axisAngleQuaternion(Eigen::Vector3d::UnitZ(), kPi);
  EXPECT_NEAR(quaternionAngle(half), kPi, 1e-15);
  const Eigen::Quaterniond q = axisAngleQuaternion(Eigen::Vector3d::UnitY(), 0.7);
  const Eigen::Quaterniond minusQ(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_LT((rotationVector(minusQ) - rotationVector(q)).norm(), 1e-16);
  EXPECT_NEAR(rotationVector(minusQ).y(), 0.7, 1e-15);
}

}  // namespace
}  // namespace syncarm::model::test
