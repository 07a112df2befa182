#pragma once
// Shared helpers for the GNC tests: the servicer model and a synchronized state.

#include <gtest/gtest.h>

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

}  // namespace syncarm::gnc::test
