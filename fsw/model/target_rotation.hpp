#pragma once
// Torque-free rotation of the rigid target (paper Eq. 3, Euler's equations in
// principal axes): I wdot + w x (I w) = 0, with the attitude q_IT (Hamilton,
// T-frame vectors to I) integrated alongside. Pure maths; no allocation.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace syncarm::model {

/// Attitude and body rate of the target.
struct TargetState {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< q_IT
  Eigen::Vector3d w = Eigen::Vector3d::Zero();            ///< rad/s, in T
};

/// Time derivative of the body rate, in T (rad/s^2). I: principal moments, kg m^2.
Eigen::Vector3d eulerRate(const Eigen::Vector3d& I, const Eigen::Vector3d& w);

/// One classical RK4 step of length dt (s) of Eq. 3 and the attitude
/// kinematics qdot = q (x) [0, w] / 2; the quaternion is renormalized.
TargetState stepTargetRk4(const Eigen::Vector3d& I, const TargetState& s, double dt);

/// Angular momentum in I (kg m^2/s): conserved by the exact flow.
Eigen::Vector3d targetAngularMomentum(const Eigen::Vector3d& I, const TargetState& s);

/// Rotational kinetic energy (J): conserved by the exact flow.
double targetKineticEnergy(const Eigen::Vector3d& I, const TargetState& s);

/// Time derivative of q_IB for a body rate w given in the body frame.
Eigen::Vector4d quaternionRate(const Eigen::Quaterniond& q, const Eigen::Vector3d& w);

}  // namespace syncarm::model
