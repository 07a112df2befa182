// Articulated-body forward dynamics on a floating base (RBDA §7.3 and the
// floating-base variant of §9.2), returned in SPART's coordinates.

#include <Eigen/Cholesky>

#include "fsw/model/passes.hpp"

namespace syncarm::model {

const VectorU& aba(const RobotModel& model, RobotData& data, const Configuration& q,
                   const VectorU& u, const VectorU& tau) {
  detail::velocityPass(model, data, q, u);
  const Eigen::Matrix3d& R0 = data.oMi[0].R;
  for (int i = 0; i <= model.n; ++i) {
    const Inertia& I = model.inertia[i];
    data.IA[i] = I.matrix();
    data.pA[i] = crossForce(data.v[i], I * data.v[i]);
  }
  // Backward pass: articulated inertias and bias forces, tip to base.
  for (int i = model.n; i >= 1; --i) {
    const Eigen::Vector3d& s = model.axis[i];
    Vector6 sqd = Vector6::Zero();
    sqd.head<3>() = s * u[5 + i];
    data.a[i] = crossMotion(data.v[i], sqd);  // velocity-product acceleration c_i
    data.U[i].noalias() = data.IA[i].leftCols<3>() * s;
    data.Dinv[i] = 1.0 / s.dot(data.U[i].head<3>());
    data.uu[i] = tau[5 + i] - s.dot(data.pA[i].head<3>());
    Matrix6 Ia = data.IA[i];
    Ia.noalias() -= data.Dinv[i] * data.U[i] * data.U[i].transpose();
    Vector6 pa = data.pA[i];
    pa.noalias() += Ia * data.a[i];
    pa += data.U[i] * (data.uu[i] * data.Dinv[i]);
    data.IA[i - 1] += detail::articulatedToParent(data.liMi[i], Ia);
    data.pA[i - 1] += data.liMi[i].forceToParent(pa);
  }
  // Base: IA0 a0 = f0 - pA0, with f0 in B ([n0; R0^T f0]).
  Vector6 f0;
  f0.head<3>() = tau.head<3>();
  f0.tail<3>().noalias() = R0.transpose() * tau.segment<3>(3);
  data.a[0] = data.IA[0].llt().solve(f0 - data.pA[0]);
  // Forward pass: joint accelerations, base to tip.
  for (int i = 1; i <= model.n; ++i) {
    data.a[i] += data.liMi[i].motionToChild(data.a[i - 1]);
    const double qdd = (data.uu[i] - data.U[i].dot(data.a[i])) * data.Dinv[i];
    data.udot[5 + i] = qdd;
    data.a[i].head<3>() += model.axis[i] * qdd;
  }
  const Vector6& v0 = data.v[0];
  data.udot.head<3>() = data.a[0].head<3>();
  data.udot.segment<3>(3).noalias() = R0 * (data.a[0].tail<3>() + v0.head<3>().cross(v0.tail<3>()));
  return data.udot;
}

}  // namespace syncarm::model
