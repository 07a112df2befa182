#pragma once
// The synchronized base trajectory q0* of SPEC §5 / paper Eq. 14: the base
// CoM held at its initial position, the attitude spinning at a constant body
// rate w0* (in B). Closed form in t, so it never drifts.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace syncarm::gnc {

/// Desired base state at one instant.
struct BaseReference {
  Eigen::Vector3d r0 = Eigen::Vector3d::Zero();            ///< m, in I
  Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();  ///< q_IB*
  Eigen::Vector3d w0 = Eigen::Vector3d::Zero();            ///< rad/s, in B*
  Eigen::Vector3d r0dot = Eigen::Vector3d::Zero();         ///< m/s, in I (held: 0)
};

class BaseTrajectory {
 public:
  /// r0: held position (I, m); q0: attitude at t = 0 (q_IB); w0: body rate (B, rad/s).
  void configure(const Eigen::Vector3d& r0, const Eigen::Quaterniond& q0,
                 const Eigen::Vector3d& w0);

  /// q0*(t) = q0*(0) (x) exp(w0 t / 2): a rotation about the fixed body axis.
  [[nodiscard]] BaseReference at(double t) const;

 private:
  Eigen::Vector3d m_r0 = Eigen::Vector3d::Zero();
  Eigen::Quaterniond m_q0 = Eigen::Quaterniond::Identity();
  Eigen::Vector3d m_w0 = Eigen::Vector3d::Zero();
};

}  // namespace syncarm::gnc
