#pragma once
// Building blocks shared by the recursive algorithms (internal to fsw/model).

#include "fsw/model/algorithms.hpp"
#include "fsw/model/joint_axis.hpp"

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
    withJoint(model, i, [&](const auto& J) {
      data.v[i] = J.motionToChild(data.liMi[i], data.v[i - 1]);
      J.addTo(data.v[i].head<3>(), u[5 + i]);
    });
  }
}

}  // namespace syncarm::model::detail
