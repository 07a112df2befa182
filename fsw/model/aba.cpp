// Articulated-body forward dynamics on a floating base (RBDA §7.3 and the
// floating-base variant of §9.2), returned in SPART's coordinates.

#include <Eigen/Cholesky>

#include "fsw/model/passes.hpp"

namespace syncarm::model {
namespace {

/// Joint i's step of the backward pass (RBDA Table 7.1): U, D, u, then the
/// articulated inertia and bias force it passes to its parent.
template <class Joint>
void backwardStep(const Joint& J, RobotData& data, int i, const VectorU& u, const VectorU& tau) {
  data.a[i] = J.crossMotionS(data.v[i], u[5 + i]);  // velocity-product acceleration c_i
  data.U[i] = J.column(data.IA[i]);
  data.Dinv[i] = 1.0 / J.dot(data.U[i].template head<3>());
  data.uu[i] = tau[5 + i] - J.dot(data.pA[i].template head<3>());
  // In place: IA[i] and pA[i] become what the parent receives (Ia, pa).
  Matrix6& Ia = data.IA[i];
  Ia.noalias() -= data.Dinv[i] * data.U[i] * data.U[i].transpose();
  Vector6& pa = data.pA[i];
  pa.noalias() += Ia * data.a[i];
  pa += data.U[i] * (data.uu[i] * data.Dinv[i]);
  detail::addArticulatedToParent(data.liMi[i], Ia, data.IA[i - 1]);
  data.pA[i - 1] += J.forceToParent(data.liMi[i], pa);
}

}  // namespace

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
    detail::withJoint(model, i, [&](const auto& J) { backwardStep(J, data, i, u, tau); });
  }
  // Base: IA0 a0 = f0 - pA0, with f0 in B ([n0; R0^T f0]).
  Vector6 f0;
  f0.head<3>() = tau.head<3>();
  f0.tail<3>().noalias() = R0.transpose() * tau.segment<3>(3);
  data.a[0] = data.IA[0].llt().solve(f0 - data.pA[0]);
  // Forward pass: joint accelerations, base to tip.
  for (int i = 1; i <= model.n; ++i) {
    detail::withJoint(model, i, [&](const auto& J) {
      data.a[i] += J.motionToChild(data.liMi[i], data.a[i - 1]);
      const double qdd = (data.uu[i] - data.U[i].dot(data.a[i])) * data.Dinv[i];
      data.udot[5 + i] = qdd;
      J.addTo(data.a[i].head<3>(), qdd);
    });
  }
  const Vector6& v0 = data.v[0];
  data.udot.head<3>() = data.a[0].head<3>();
  data.udot.segment<3>(3).noalias() = R0 * (data.a[0].tail<3>() + v0.head<3>().cross(v0.tail<3>()));
  return data.udot;
}

}  // namespace syncarm::model
