#pragma once
// End-effector states (SPEC §2, §6): the measured one from the model's
// kinematics and the desired one fixed to the target's capture point.

#include <Eigen/Core>

#include "fsw/gnc/controller.hpp"

namespace syncarm::gnc {

/// An EE pose and twist, all in I.
struct EeState {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< R_I,EE
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< m, EE origin in I
  Eigen::Vector3d w = Eigen::Vector3d::Zero();      ///< rad/s, in I
  Eigen::Vector3d v = Eigen::Vector3d::Zero();      ///< m/s, of the EE origin, in I
};

/// The measured EE state: pose by forwardKinematics, twist Jee u (SPEC §2).
/// Also leaves data.Jee filled for the caller.
EeState measureEe(const model::RobotModel& model, model::RobotData& data, const RobotState& x);

/// EE pose errors (SPEC §6): r~ = R_IB^T (p* - p) in B, its axial part
/// |r~_x| and transverse part |(r~_y, r~_z)| (m), and theta~ (rad), the
/// axis-angle of DCM~ = R_EE^T R*.
struct EeErrors {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  double rNorm = 0.0;
  double rAx = 0.0;
  double rTx = 0.0;
  double theta = 0.0;
};

/// Rotation angle (rad, in [0, pi]) of a rotation matrix, robust near 0 and pi.
double rotationAngle(const Eigen::Matrix3d& R);

/// Errors of the measured EE state against the desired one, base attitude q_IB.
EeErrors eeErrors(const Eigen::Quaterniond& qIB, const EeState& ee, const EeState& desired);

}  // namespace syncarm::gnc
