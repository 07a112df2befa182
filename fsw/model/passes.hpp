#pragma once
// Building blocks shared by the recursive algorithms (internal to fsw/model).

#include "fsw/model/algorithms.hpp"

namespace syncarm::model::detail {

/// Base twist in B, [w0; R0^T r0dot] (body-frame origin at the base CoM).
inline Vector6 baseTwist(const RobotData& data, const VectorU& u) {
  Vector6 v0;
  v0.head<3>() = u.head<3>();
  v0.tail<3>().noalias() = data.oMi[0].R.transpose() * u.segment<3>(3);
  return v0;
}

/// Forward kinematics plus every body's twist in its own frame (data.v).
inline void velocityPass(const RobotModel& model, RobotData& data, const Configuration& q,
                         const VectorU& u) {
  forwardKinematics(model, data, q);
  data.v[0] = baseTwist(data, u);
  for (int i = 1; i <= model.n; ++i) {
    data.v[i] = data.liMi[i].motionToChild(data.v[i - 1]);
    data.v[i].head<3>() += model.axis[i] * u[5 + i];
  }
}

/// Articulated inertia Ia of a child, expressed in the parent of X (the
/// congruence X* Ia X^-1, done in 3x3 blocks).
inline Matrix6 articulatedToParent(const Transform& X, const Matrix6& Ia) {
  const Eigen::Matrix3d A = X.R * Ia.topLeftCorner<3, 3>() * X.R.transpose();
  const Eigen::Matrix3d B = X.R * Ia.topRightCorner<3, 3>() * X.R.transpose();
  const Eigen::Matrix3d D = X.R * Ia.bottomRightCorner<3, 3>() * X.R.transpose();
  const Eigen::Matrix3d P = skew(X.p);
  const Eigen::Matrix3d BP = B * P;
  const Eigen::Matrix3d PD = P * D;
  Matrix6 out;
  out.topLeftCorner<3, 3>() = A - BP - BP.transpose() - PD * P;
  out.topRightCorner<3, 3>() = B + PD;
  out.bottomLeftCorner<3, 3>() = out.topRightCorner<3, 3>().transpose();
  out.bottomRightCorner<3, 3>() = D;
  return out;
}

}  // namespace syncarm::model::detail
