#pragma once
// Rotations from angles and angles from rotations, in the one place every
// trajectory path takes them from (issue 16): the formulas of Eigen's
// AngleAxis (which calls libm) with syncarm::det's sin, cos and atan2, so the
// bits are the same on every CPU. tests/unit/fsw/model/test_rotation.cpp
// checks them against Eigen::AngleAxisd.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "fsw/core/det_math.hpp"

namespace syncarm::model {

/// Rotation matrix by angle q (rad) about the unit axis a (Rodrigues;
/// Eigen's AngleAxis::toRotationMatrix up to its order of products).
inline Eigen::Matrix3d axisRotation(const Eigen::Vector3d& a, double q) {
  double s = 0.0;
  double c = 0.0;
  det::sincos(q, s, c);
  const double t = 1.0 - c;
  Eigen::Matrix3d r;
  r << t * a.x() * a.x() + c, t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y(),
      t * a.x() * a.y() + s * a.z(), t * a.y() * a.y() + c, t * a.y() * a.z() - s * a.x(),
      t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), t * a.z() * a.z() + c;
  return r;
}

/// Unit quaternion of the rotation by `angle` (rad) about the unit `axis`:
/// [cos(angle/2), sin(angle/2) axis] (Eigen's Quaternion(AngleAxis)).
inline Eigen::Quaterniond axisAngleQuaternion(const Eigen::Vector3d& axis, double angle) {
  double s = 0.0;
  double c = 0.0;
  det::sincos(0.5 * angle, s, c);
  Eigen::Quaterniond q;
  q.w() = c;
  q.vec() = s * axis;
  return q;
}

/// |v| of a quaternion's vector part, rescaled below epsilon so that its
/// square cannot underflow (Eigen's AngleAxis takes stableNorm there).
inline double vectorNorm(const Eigen::Quaterniond& q) {
  const double n = q.vec().norm();
  if (n >= Eigen::NumTraits<double>::epsilon()) return n;
  const double scale = q.vec().cwiseAbs().maxCoeff();
  return scale > 0.0 ? scale * (q.vec() / scale).norm() : 0.0;
}

/// The rotation angle in [0, pi] of a unit quaternion q: 2 atan2(|v|, |w|)
/// (well conditioned at every angle, unlike 2 acos(w)).
inline double quaternionAngle(const Eigen::Quaterniond& q) {
  return 2.0 * det::atan2(vectorNorm(q), std::abs(q.w()));
}

/// Rotation vector (unit axis times angle in [0, pi], rad) of a unit
/// quaternion; zero for the identity. Eigen's AngleAxis(Quaternion): the
/// axis is v / |v| with the sign of w.
inline Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) {
  const double n = vectorNorm(q);
  if (n == 0.0) return Eigen::Vector3d::Zero();
  const double angle = 2.0 * det::atan2(n, std::abs(q.w()));
  return (q.vec() / (q.w() < 0.0 ? -n : n)) * angle;
}

/// Rotation vector of a rotation matrix (through Eigen's Quaternion(R):
/// square roots only).
inline Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  return rotationVector(Eigen::Quaterniond(R));
}

}  // namespace syncarm::model
