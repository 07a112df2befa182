// The convective inertia matrix C(q, u) with dH/dt - 2C skew-symmetric.
//
// C_F = sum_i J_i' (I_i dJ_i + B_i J_i) over bodies, with J_i body i's
// Jacobian in its own frame and B_i = (v x* I + I v x + (I v) xbar*) / 2 the
// skew-symmetric factor of v x* I v (Echeandia & Wensing, "Numerical methods
// to compute the Coriolis matrix and Christoffel symbols for rigid-body
// systems", JCND 2021). Mapped to SPART's coordinates with T = diag(1, R0', 1):
// C_S = T' (C_F T + H_F dT).

#include "fsw/model/passes.hpp"

namespace syncarm::model {
namespace {

/// Matrix of f xbar*: (f xbar*) x = x x* f.
Matrix6 crossForceBarMatrix(const Vector6& f) {
  Matrix6 m = Matrix6::Zero();
  m.topLeftCorner<3, 3>() = -skew(f.head<3>());
  m.topRightCorner<3, 3>() = -skew(f.tail<3>());
  m.bottomLeftCorner<3, 3>() = -skew(f.tail<3>());
  return m;
}

/// Adds body i's share to C_F and H_F (both in Featherstone's base coordinates).
void addBody(const Inertia& inertia, const Vector6& v, const Jacobian6U& J, const Jacobian6U& Jd,
             MatrixU& C, MatrixU& H) {
  const Matrix6 I = inertia.matrix();
  const Matrix6 vx = crossMotionMatrix(v);
  const Matrix6 B = 0.5 * (-vx.transpose() * I + I * vx + crossForceBarMatrix(I * v));
  const Jacobian6U IJ = I * J;
  C.noalias() += J.transpose() * (I * Jd + B * J);
  H.noalias() += J.transpose() * IJ;
}

}  // namespace

const MatrixU& coriolisMatrix(const RobotModel& model, RobotData& data, const Configuration& q,
                              const VectorU& u) {
  detail::velocityPass(model, data, q, u);
  const int nv = model.dof();
  MatrixU& C = data.C;
  MatrixU& H = data.H;
  C.setZero();
  H.setZero();
  Jacobian6U& J = data.Jbody;
  Jacobian6U& Jd = data.JbodyDot;
  J.setZero();
  Jd.setZero();
  J.leftCols<6>().setIdentity();
  addBody(model.inertia[0], data.v[0], J, Jd, C, H);
  for (int i = 1; i <= model.n; ++i) {
    Vector6 sqd = Vector6::Zero();
    sqd.head<3>() = model.axis[i] * u[5 + i];
    for (int k = 0; k < 5 + i; ++k) {
      J.col(k) = data.liMi[i].motionToChild(J.col(k));
      // d/dt of the body-to-body motion transform is -(S qd) x X.
      Jd.col(k) = data.liMi[i].motionToChild(Jd.col(k)) - crossMotion(sqd, J.col(k));
    }
    J.col(5 + i) = data.S[i];
    addBody(model.inertia[i], data.v[i], J, Jd, C, H);
  }
  // To SPART's coordinates: columns 3..5 times R0' (and + H_F dT), rows 3..5 times R0.
  const Eigen::Matrix3d& R0 = data.oMi[0].R;
  const Eigen::Matrix3d dRt = -skew(u.head<3>()) * R0.transpose();
  MatrixU HdT = MatrixU::Zero(nv, nv);
  HdT.middleCols<3>(3).noalias() = H.middleCols<3>(3) * dRt;
  C.middleCols<3>(3) = (C.middleCols<3>(3) * R0.transpose()).eval();
  C += HdT;
  C.middleRows<3>(3) = (R0 * C.middleRows<3>(3)).eval();
  H.middleCols<3>(3) = (H.middleCols<3>(3) * R0.transpose()).eval();
  H.middleRows<3>(3) = (R0 * H.middleRows<3>(3)).eval();
  return C;
}

}  // namespace syncarm::model
