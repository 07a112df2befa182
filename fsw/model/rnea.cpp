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
    Vector6 sqd = Vector6::Zero();
    sqd.head<3>() = model.axis[i] * u[5 + i];
    data.a[i] = data.liMi[i].motionToChild(data.a[i - 1]) + crossMotion(data.v[i], sqd);
    data.a[i].head<3>() += model.axis[i] * udot[5 + i];
    const Inertia& I = model.inertia[i];
    data.f[i] = I * data.a[i] + crossForce(data.v[i], I * data.v[i]);
  }
  for (int i = model.n; i >= 1; --i) {
    data.tau[5 + i] = model.axis[i].dot(data.f[i].head<3>());
    data.f[i - 1] += data.liMi[i].forceToParent(data.f[i]);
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
