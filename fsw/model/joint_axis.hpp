#pragma once
// Revolute joints specialized to their axis (internal to fsw/model), as
// Pinocchio's JointModelRX/RY/RZ are to JointModelRevoluteUnaligned.
//
// The recursive passes are written once, against a joint object J, and run
// with one of two kinds of J (detail::withJoint picks it per joint):
//   AnyAxis     joint about any unit axis s: the reference formulas;
//   UnitAxis<K> joint about sigma e_K whose placement has no rotation, so
//               S = [sigma e_K; 0] is a signed unit column and liMi.R a
//               rotation about e_K (4 entries besides R(K, K) are zero).
// UnitAxis<K> computes the same sums as AnyAxis with their terms that are
// products with an exact 0 dropped and products with an exact +-1 taken as
// the element: every sum keeps its remaining terms (at most two, so their
// order cannot matter) and no product by 1 rounds, so the results are the
// same doubles (only the sign of an exact zero result may differ). No FMA
// contraction is involved: the top-level CMakeLists.txt compiles every
// target with -ffp-contract=off (add_compile_options), so a*b + c stays two
// roundings on every ISA, aarch64 and a SYNCARM_ARCH with FMA included (that
// one also gets -fno-tree-slp-vectorize: GCC 12's SLP vectorizer fuses even
// under -ffp-contract=off; tests/cross/check_no_fma.sh scans the objects).
// tests/unit/fsw/model/test_joint_axis.cpp checks the two kinds equal to the
// bit on random states; tests/bench/model times both (docs/model.md).

#include "fsw/core/det_math.hpp"
#include "fsw/model/robot_model.hpp"

namespace syncarm::model::detail {

/// Joint about an arbitrary unit axis s (motion subspace S = [s; 0]).
struct AnyAxis {
  const Eigen::Vector3d& s;

  /// liMi.R = placement.R * Rot(s, q).
  void setRotation(Eigen::Matrix3d& R, const Transform& placement, double q) const {
    R.noalias() = placement.R * axisRotation(s, q);
  }
  /// s . x (S' f for a force f with angular part x).
  double dot(const Eigen::Vector3d& x) const { return s.dot(x); }
  /// x += s qd.
  void addTo(Eigen::Ref<Eigen::Vector3d> x, double qd) const { x += s * qd; }
  /// M S for a 6x6 M: the first three columns times s.
  Vector6 column(const Matrix6& M) const { return M.leftCols<3>() * s; }
  /// v x (S qd): the velocity-product acceleration of the joint.
  Vector6 crossMotionS(const Vector6& v, double qd) const {
    Vector6 sqd = Vector6::Zero();
    sqd.head<3>() = s * qd;
    return crossMotion(v, sqd);
  }
  /// A * X.R (the body's pose from its parent's).
  Transform compose(const Transform& A, const Transform& X) const { return A * X; }
  Vector6 motionToChild(const Transform& X, const Vector6& m) const { return X.motionToChild(m); }
  Vector6 forceToParent(const Transform& X, const Vector6& f) const { return X.forceToParent(f); }
};

/// Joint about sigma e_K (sigma = +-1), placement rotation the identity.
template <int K>
struct UnitAxis {
  static_assert(K >= 0 && K < 3);
  static constexpr int kA = (K + 1) % 3;  ///< the rotation's plane is (kA, kB)
  static constexpr int kB = (K + 2) % 3;
  double sigma;

  /// axisRotation(sigma e_K, q) with its zero terms dropped (same bits).
  void setRotation(Eigen::Matrix3d& R, const Transform& /*identity*/, double q) const {
    double s = 0.0;
    double c = 0.0;
    det::sincos(q, s, c);
    const double t = 1.0 - c;
    R.setZero();
    R(K, K) = t * sigma * sigma + c;
    R(kA, kA) = 0.0 + c;
    R(kB, kB) = 0.0 + c;
    R(kA, kB) = 0.0 - s * sigma;
    R(kB, kA) = 0.0 + s * sigma;
  }
  double dot(const Eigen::Vector3d& x) const { return sigma * x(K); }
  void addTo(Eigen::Ref<Eigen::Vector3d> x, double qd) const { x(K) += sigma * qd; }
  Vector6 column(const Matrix6& M) const { return M.col(K) * sigma; }
  Vector6 crossMotionS(const Vector6& v, double qd) const {
    const double x = sigma * qd;
    Vector6 out;
    out(K) = 0.0;
    out(kA) = v(kB) * x;
    out(kB) = 0.0 - v(kA) * x;
    out(3 + K) = 0.0;
    out(3 + kA) = v(3 + kB) * x;
    out(3 + kB) = 0.0 - v(3 + kA) * x;
    return out;
  }
  /// R x (kTranspose: R' x) with R a rotation about e_K.
  template <bool kTranspose>
  static Eigen::Vector3d rotate(const Eigen::Matrix3d& R, const Eigen::Vector3d& x) {
    const auto e = [&R](int i, int j) { return kTranspose ? R(j, i) : R(i, j); };
    Eigen::Vector3d out;
    out(K) = R(K, K) * x(K);
    out(kA) = e(kA, kA) * x(kA) + e(kA, kB) * x(kB);
    out(kB) = e(kB, kA) * x(kA) + e(kB, kB) * x(kB);
    return out;
  }
  Transform compose(const Transform& A, const Transform& X) const {
    Transform out;
    for (int i = 0; i < 3; ++i) {
      out.R(i, K) = A.R(i, K) * X.R(K, K);
      out.R(i, kA) = A.R(i, kA) * X.R(kA, kA) + A.R(i, kB) * X.R(kB, kA);
      out.R(i, kB) = A.R(i, kA) * X.R(kA, kB) + A.R(i, kB) * X.R(kB, kB);
    }
    out.p = A.R * X.p + A.p;
    return out;
  }
  Vector6 motionToChild(const Transform& X, const Vector6& m) const {
    Vector6 out;
    out.head<3>() = rotate<true>(X.R, m.head<3>());
    out.tail<3>() = rotate<true>(X.R, m.tail<3>() + m.head<3>().cross(X.p));
    return out;
  }
  Vector6 forceToParent(const Transform& X, const Vector6& f) const {
    Vector6 out;
    out.tail<3>() = rotate<false>(X.R, f.tail<3>());
    out.head<3>() = rotate<false>(X.R, f.head<3>());
    out.head<3>() += X.p.cross(out.tail<3>());
    return out;
  }
};

/// Adds the articulated inertia Ia of child body i, expressed in its parent's
/// frame (the congruence X* Ia X^-1 in 3x3 blocks, RBDA §7.3), to IAp. The
/// same for every kind of joint: with -O3 Eigen's vectorized 3x3 products
/// are as fast as the sparse ones of a rotation about e_k (measured).
inline void addArticulatedToParent(const Transform& X, const Matrix6& Ia, Matrix6& IAp) {
  const Eigen::Matrix3d A = X.R * Ia.topLeftCorner<3, 3>() * X.R.transpose();
  const Eigen::Matrix3d B = X.R * Ia.topRightCorner<3, 3>() * X.R.transpose();
  const Eigen::Matrix3d D = X.R * Ia.bottomRightCorner<3, 3>() * X.R.transpose();
  const Eigen::Matrix3d P = skew(X.p);
  const Eigen::Matrix3d BP = B * P;
  const Eigen::Matrix3d PD = P * D;
  const Eigen::Matrix3d PDP = PD * P;
  const Eigen::Matrix3d BPD = B + PD;
  // Entry by entry IAp + (A - BP - BP' - PD P) etc.: the sums of building
  // the 6x6 block matrix first and adding it, without the temporary.
  IAp.topLeftCorner<3, 3>() += A - BP - BP.transpose() - PDP;
  IAp.topRightCorner<3, 3>() += BPD;
  IAp.bottomLeftCorner<3, 3>() += BPD.transpose();
  IAp.bottomRightCorner<3, 3>() += D;
}

/// Calls f(J) with joint i's kind of joint object (model.jointKind[i]).
template <class F>
inline void withJoint(const RobotModel& model, int i, F&& f) {
  const double sigma = model.axisSign[i];
  switch (model.jointKind[i]) {
    case JointKind::kAxisX: f(UnitAxis<0>{sigma}); return;
    case JointKind::kAxisY: f(UnitAxis<1>{sigma}); return;
    case JointKind::kAxisZ: f(UnitAxis<2>{sigma}); return;
    case JointKind::kGeneric: break;
  }
  f(AnyAxis{model.axis[i]});
}

}  // namespace syncarm::model::detail
