// Recursive Newton-Euler inverse dynamics (RBDA §5.3) on a floating base.

#include "fsw/model/passes.hpp"

namespace syncarm::model {

const VectorU& rnea(const RobotModel& model, RobotData& data, const Configuration& q,
                    const VectorU& u, const VectorU& udot) {
  detail::velocityPass(model, data, q, u);
  const Eigen::Matrix3d& R0 = data.oMi[0].R;
  // Base acceleration in B: d/dt of [w0; R0^T r0dot].
  Vector6& a0 = data.a[0];
  a0.head<3>() = udot.head<3>();
  a0.tail<3>().noalias() = R0.transpose() * udot.segment<3>(3);
  a0.tail<3>() -= data.v[0].head<3>().cross(data.v[0].tail<3>());
  data.f[0] = model.inertia[0] * a0 + crossForce(data.v[0], model.inertia[0] * data.v[0]);
  for (int i = 1; i <= model.n; ++i) {
    detail::withJoint(model, i, [&](const auto& J) {
      data.a[i] = J.motionToChild(data.liMi[i], data.a[i - 1]) + J.crossMotionS(data.v[i], u[5 + i]);
      J.addTo(data.a[i].head<3>(), udot[5 + i]);
      const Inertia& I = model.inertia[i];
      data.f[i] = I * data.a[i] + crossForce(data.v[i], I * data.v[i]);
    });
  }
  for (int i = model.n; i >= 1; --i) {
    detail::withJoint(model, i, [&](const auto& J) {
      data.tau[5 + i] = J.dot(data.f[i].head<3>());
      data.f[i - 1] += J.forceToParent(data.liMi[i], data.f[i]);
    });
  }
  data.tau.head<3>() = data.f[0].head<3>();
  data.tau.segment<3>(3).noalias() = R0 * data.f[0].tail<3>();
  return data.tau;
}

const VectorU& nonlinearEffects(const RobotModel& model, RobotData& data, const Configuration& q,
                                const VectorU& u) {
  // udot = 0 in SPART's coordinates; the base's body-frame bias -w0 x v0 stays.
  VectorU zero = VectorU::Zero(model.dof());
  return rnea(model, data, q, u, zero);
}

}  // namespace syncarm::model
