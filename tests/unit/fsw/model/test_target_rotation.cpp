// Torque-free target rotation (Eq. 3) against the analytic spin and the
// conservation of angular momentum (in I) and energy when tumbling.

#include "fsw/model/target_rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace syncarm::model {
namespace {

const Eigen::Vector3d kInertia(98.8, 48.8, 105.0);

TEST(TargetRotation, PureSpinAboutMajorAxisIsARotationAboutZ) {
  TargetState s;
  const double wT = 3.0 * M_PI / 180.0;
  s.w << 0, 0, wT;
  for (int k = 0; k < 42000; ++k) s = stepTargetRk4(kInertia, s, 0.01);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(wT * 420.0, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(s.q.angularDistance(expected), 1e-10);
  EXPECT_LT((s.w - Eigen::Vector3d(0, 0, wT)).norm(), 1e-15);
}

TEST(TargetRotation, TumblingConservesMomentumAndEnergy) {
  TargetState s;
  s.w << 0.02, -0.03, 0.05;
  const Eigen::Vector3d L0 = targetAngularMomentum(kInertia, s);
  const double E0 = targetKineticEnergy(kInertia, s);
  for (int k = 0; k < 42000; ++k) s = stepTargetRk4(kInertia, s, 0.01);
  EXPECT_LT((targetAngularMomentum(kInertia, s) - L0).norm() / L0.norm(), 1e-9);
  EXPECT_LT(std::abs(targetKineticEnergy(kInertia, s) - E0) / E0, 1e-9);
  EXPECT_GT(std::abs(s.w.x() - 0.02), 1e-4);  // the rate really changed in T
}

TEST(TargetRotation, EulerRateMatchesTheCrossProductForm) {
  const Eigen::Vector3d w(0.3, -0.2, 0.1);
  const Eigen::Vector3d Iw = kInertia.cwiseProduct(w);
  const Eigen::Vector3d expected = -(w.cross(Iw)).cwiseQuotient(kInertia);
  EXPECT_LT((eulerRate(kInertia, w) - expected).norm(), 1e-16);
}

}  // namespace
}  // namespace syncarm::model
