// The convective inertia matrix C(q, u) with dH/dt - 2C skew-symmetric.
//
// C_F = sum_i J_i' (I_i dJ_i + B_i J_i) over bodies, with J_i body i's
// Jacobian in its own frame and B_i = (v x* I + I v x + (I v) xbar*) / 2 the
// skew-symmetric factor of v x* I v (Echeandia & Wensing, "Numerical methods
// to compute the Coriolis matrix and Christoffel symbols for rigid-body
// systems", JCND 2021). Mapped to SPART's coordinates with T = diag(1, R0', 1):
// C_S = T' (C_F T + H_F dT).
//
// Written for scalar code (Eigen runs unvectorized, docs/determinism.md):
// no 6x6 matrix is formed. B_i x = (v x* (I x) + I (v x x) + x x* (I v)) / 2
// per column, so I dJ + B J = I (dJ + (v x J) / 2) + (v x* (I J) + J x* (I v)) / 2
// with I x from the mass, first moment and 3x3 inertia (Inertia::operator*).
// Body i's Jacobian has 6 + i nonzero leading columns (joints beyond i do not
// move it): every product runs over those only, and H_F, symmetric, over its
// lower triangle.

#include "fsw/model/passes.hpp"

namespace syncarm::model {
namespace {

/// Per-column scratch of one body: I J and I dJ + B J (fixed size, on the stack).
using Columns6 = Eigen::Matrix<double, 6, kMaxDof>;

/// Sum of the six products a(r) b(r) in row order.
double dot6(const double* a, const double* b) {
  double s = a[0] * b[0];
  for (int r = 1; r < 6; ++r) s += a[r] * b[r];
  return s;
}

/// Adds body i's share to C_F and the lower triangle of H_F (both in
/// Featherstone's base coordinates); k: the Jacobian's nonzero leading columns.
void addBody(const Inertia& inertia, const Vector6& v, const Jacobian6U& J, const Jacobian6U& Jd,
             int k, MatrixU& C, MatrixU& H) {
  const Vector6 Iv = inertia * v;
  Columns6 IJ;
  Columns6 F;
  for (int c = 0; c < k; ++c) {
    const Vector6 Jc = J.col(c);
    const Vector6 IJc = inertia * Jc;
    IJ.col(c) = IJc;
    const Vector6 a = Jd.col(c) + 0.5 * crossMotion(v, Jc);
    F.col(c) = inertia * a + 0.5 * (crossForce(v, IJc) + crossForce(Jc, Iv));
  }
  for (int c = 0; c < k; ++c) {
    const double* f = F.col(c).data();
    const double* ij = IJ.col(c).data();
    for (int r = 0; r < k; ++r) C(r, c) += dot6(J.col(r).data(), f);
    for (int r = c; r < k; ++r) H(r, c) += dot6(J.col(r).data(), ij);
  }
}

/// Body i's Jacobian and its derivative from body i-1's (first 5 + i columns),
/// plus its own joint's column S_i.
void propagateJacobian(const RobotModel& model, RobotData& data, const VectorU& u, int i) {
  Jacobian6U& J = data.Jbody;
  Jacobian6U& Jd = data.JbodyDot;
  const Transform& X = data.liMi[i];
  const Eigen::Vector3d w = model.axis[i] * u[5 + i];  // the joint's S qd (angular only)
  for (int k = 0; k < 5 + i; ++k) {
    const Vector6 Jk = X.motionToChild(J.col(k));
    J.col(k) = Jk;
    // d/dt of the body-to-body motion transform is -(S qd) x X.
    Vector6 Jdk = X.motionToChild(Jd.col(k));
    Jdk.head<3>() -= w.cross(Jk.head<3>());
    Jdk.tail<3>() -= w.cross(Jk.tail<3>());
    Jd.col(k) = Jdk;
  }
  J.col(5 + i) = data.S[i];
}

/// M.middleCols<3>(3) = M.middleCols<3>(3) * A, row by row (no temporary matrix).
void timesRightBase(MatrixU& M, const Eigen::Matrix3d& A) {
  for (int r = 0; r < M.rows(); ++r) {
    const Eigen::RowVector3d x = M.row(r).segment<3>(3);
    M.row(r).segment<3>(3).noalias() = x * A;
  }
}

/// M.middleRows<3>(3) = A * M.middleRows<3>(3), column by column.
void timesLeftBase(const Eigen::Matrix3d& A, MatrixU& M) {
  for (int c = 0; c < M.cols(); ++c) {
    const Eigen::Vector3d x = M.col(c).segment<3>(3);
    M.col(c).segment<3>(3).noalias() = A * x;
  }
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
  addBody(model.inertia[0], data.v[0], J, Jd, 6, C, H);
  for (int i = 1; i <= model.n; ++i) {
    propagateJacobian(model, data, u, i);
    addBody(model.inertia[i], data.v[i], J, Jd, 6 + i, C, H);
  }
  for (int c = 1; c < nv; ++c) {
    for (int r = 0; r < c; ++r) H(r, c) = H(c, r);
  }
  // To SPART's coordinates: columns 3..5 times R0' (and + H_F dT), rows 3..5 times R0.
  const Eigen::Matrix3d& R0 = data.oMi[0].R;
  const Eigen::Matrix3d R0t = R0.transpose();
  const Eigen::Matrix3d dRt = -skew(u.head<3>()) * R0t;
  for (int r = 0; r < nv; ++r) {
    const Eigen::RowVector3d c = C.row(r).segment<3>(3);
    const Eigen::RowVector3d h = H.row(r).segment<3>(3);
    C.row(r).segment<3>(3).noalias() = c * R0t;
    C.row(r).segment<3>(3).noalias() += h * dRt;
  }
  timesLeftBase(R0, C);
  timesRightBase(H, R0t);
  timesLeftBase(R0, H);
  return C;
}

}  // namespace syncarm::model
