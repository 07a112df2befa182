#pragma once
// Spatial algebra in 3-D pieces (Featherstone, RBDA ch. 2), ordered
// [angular; linear] like SPART's twists. A motion vector is [w; v] with v the
// velocity of the frame's origin; a force vector is [n; f] with n the moment
// about the frame's origin. All inline: the algorithms are built from these.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fsw/model/config.hpp"
#include "fsw/model/rotation.hpp"  // axisRotation

namespace syncarm::model {

/// Skew-symmetric matrix [a]x with [a]x b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// Pose of a child frame in a parent frame: x_parent = R x_child + p.
struct Transform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  /// Composition: (this * b) maps b's child frame into this one's parent.
  Transform operator*(const Transform& b) const { return {R * b.R, R * b.p + p}; }
  /// Inverse pose: parent expressed in child.
  Transform inverse() const { return {R.transpose(), -(R.transpose() * p)}; }

  /// Motion vector from the parent frame to the child frame.
  Vector6 motionToChild(const Vector6& m) const {
    Vector6 out;
    out.head<3>().noalias() = R.transpose() * m.head<3>();
    out.tail<3>().noalias() = R.transpose() * (m.tail<3>() + m.head<3>().cross(p));
    return out;
  }
  /// Force vector from the child frame to the parent frame.
  Vector6 forceToParent(const Vector6& f) const {
    Vector6 out;
    out.tail<3>().noalias() = R * f.tail<3>();
    out.head<3>().noalias() = R * f.head<3>();
    out.head<3>() += p.cross(out.tail<3>());
    return out;
  }
  /// Motion vector from the child frame to the parent frame.
  Vector6 motionToParent(const Vector6& m) const {
    Vector6 out;
    out.head<3>().noalias() = R * m.head<3>();
    out.tail<3>().noalias() = R * m.tail<3>();
    out.tail<3>() += p.cross(out.head<3>());
    return out;
  }
};

/// Motion cross product v x m (RBDA eq. 2.31).
inline Vector6 crossMotion(const Vector6& v, const Vector6& m) {
  Vector6 out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

/// Force cross product v x* f (RBDA eq. 2.32).
inline Vector6 crossForce(const Vector6& v, const Vector6& f) {
  Vector6 out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

/// 6x6 matrix of the motion cross product, (v x) m = crossMotion(v, m).
inline Matrix6 crossMotionMatrix(const Vector6& v) {
  Matrix6 x = Matrix6::Zero();
  x.topLeftCorner<3, 3>() = skew(v.head<3>());
  x.bottomRightCorner<3, 3>() = skew(v.head<3>());
  x.bottomLeftCorner<3, 3>() = skew(v.tail<3>());
  return x;
}

/// Rigid-body inertia about a frame's origin, in that frame: mass m, first
/// moment h = m c (c the centre of mass) and rotational inertia Io about the
/// origin. Linear in the body, so composite inertias are plain sums.
struct Inertia {
  double m = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Io = Eigen::Matrix3d::Zero();

  /// From mass, centre of mass c and inertia Ic about c (all in this frame).
  static Inertia fromCom(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& Ic) {
    const Eigen::Matrix3d cx = skew(c);
    return {m, m * c, Ic - m * cx * cx};
  }

  Inertia& operator+=(const Inertia& b) {
    m += b.m;
    h += b.h;
    Io += b.Io;
    return *this;
  }

  /// Momentum I v of a motion v = [w; v]: [Io w + h x v; m v - h x w].
  Vector6 operator*(const Vector6& v) const {
    Vector6 out;
    out.head<3>().noalias() = Io * v.head<3>();
    out.head<3>() += h.cross(v.tail<3>());
    out.tail<3>() = m * v.tail<3>() - h.cross(v.head<3>());
    return out;
  }

  /// This inertia, given in a child frame, expressed in the parent of X.
  Inertia toParent(const Transform& X) const {
    const Eigen::Vector3d hr = X.R * h;
    const Eigen::Matrix3d px = skew(X.p);
    const Eigen::Matrix3d hx = skew(hr);
    Inertia out;
    out.m = m;
    out.h = hr + m * X.p;
    out.Io.noalias() = X.R * Io * X.R.transpose();
    out.Io -= hx * px + px * hx + m * px * px;
    return out;
  }

  /// The 6x6 spatial inertia matrix, [angular; linear] ordering.
  Matrix6 matrix() const {
    Matrix6 M;
    const Eigen::Matrix3d hx = skew(h);
    M.topLeftCorner<3, 3>() = Io;
    M.topRightCorner<3, 3>() = hx;
    M.bottomLeftCorner<3, 3>() = hx.transpose();
    M.bottomRightCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
    return M;
  }
};

}  // namespace syncarm::model
