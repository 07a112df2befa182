#pragma once
// Shared helpers for the GNC tests: the servicer model and a synchronized state.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fsw/core/units.hpp"
#include "fsw/gnc/controller.hpp"
#include "fsw/model/urdf_loader.hpp"

namespace syncarm::gnc::test {

using core::kRadPerDeg;

/// The SPEC §3 servicer (tests run from the repository root).
inline model::RobotModel loadServicer() {
  model::RobotModel m;
  const model::LoadResult r = model::loadUrdfFile("sim/models/servicer.urdf", m);
  EXPECT_TRUE(r.ok()) << r.message.data();
  return m;
}

/// Eq. 15's configuration, base at [0, 0, -5] with X_B = z_I, spinning at w about X_B.
inline RobotState nominalState(double w = 0.0) {
  RobotState x;
  x.q.r0 = Eigen::Vector3d(0.0, 0.0, -5.0);
  x.q.q0 = Eigen::Quaterniond(Eigen::AngleAxisd(-0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()));
  x.q.qm = model::VectorJ::Zero(kArmJoints);
  x.q.qm << 0.0, 285.0 * kRadPerDeg, 0.0, 210.0 * kRadPerDeg, 0.0, 75.0 * kRadPerDeg, 0.0;
  x.u = model::VectorU::Zero(kDof);
  x.u(0) = w;
  return x;
}

/// A rotation whose z axis is `z` (unit): x from the I axis least along z.
inline Eigen::Matrix3d frameAlong(const Eigen::Vector3d& z) {
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace syncarm::gnc::test
