#pragma once
// Kinematics and dynamics of the free-flying robot (SPEC §2 conventions).
//
// Generalized velocity u = [w0 (B), r0dot (I), qmdot]; generalized force
// tau = [n0 (B, about the base CoM), f0 (I), taum]; H udot + C u = tau.
// Each algorithm reads a const RobotModel, writes the RobotData workspace and
// returns a reference into it; none allocates, none throws. No gravity (orbit).
// References: Featherstone, Rigid Body Dynamics Algorithms (RBDA), 2008;
// SPART (Virgili-Llop et al.) for the generalized coordinates.

#include "fsw/model/robot_data.hpp"
#include "fsw/model/robot_model.hpp"

namespace syncarm::model {

/// Forward kinematics: every body frame (data.oMi) and the EE frame
/// (returned, data.oMee), all in I.
const Transform& forwardKinematics(const RobotModel& model, RobotData& data,
                                   const Configuration& q);

/// EE Jacobian (6 x (6+n)): [w_EE; v_EE] in I = Jee u, v_EE being the
/// velocity of the EE frame's origin. Runs forwardKinematics.
const Jacobian6U& eeJacobian(const RobotModel& model, RobotData& data, const Configuration& q);

/// Generalized inertia matrix H(q), symmetric positive definite, by the
/// composite-rigid-body algorithm (RBDA §6.2). Runs forwardKinematics.
const MatrixU& crba(const RobotModel& model, RobotData& data, const Configuration& q);

/// Inverse dynamics tau = H udot + C u by recursive Newton-Euler (RBDA §5.3).
const VectorU& rnea(const RobotModel& model, RobotData& data, const Configuration& q,
                    const VectorU& u, const VectorU& udot);

/// The convective term C(q, u) u (rnea with udot = 0).
const VectorU& nonlinearEffects(const RobotModel& model, RobotData& data, const Configuration& q,
                                const VectorU& u);

/// The convective inertia matrix C(q, u) itself, factored so that
/// dH/dt - 2C is skew-symmetric (Echeandia & Wensing 2021); C u equals
/// nonlinearEffects. Also fills data.H.
const MatrixU& coriolisMatrix(const RobotModel& model, RobotData& data, const Configuration& q,
                              const VectorU& u);

/// Forward dynamics udot = H^-1 (tau - C u) by the articulated-body
/// algorithm for a floating base (RBDA §7.3, §9.2).
const VectorU& aba(const RobotModel& model, RobotData& data, const Configuration& q,
                   const VectorU& u, const VectorU& tau);

/// Total momentum and kinetic energy of the system, all in I.
struct Momentum {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< kg m/s
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< kg m^2/s, about I's origin
  double kineticEnergy = 0.0;                         ///< J
};

/// Linear and angular momentum and kinetic energy at (q, u).
Momentum momentum(const RobotModel& model, RobotData& data, const Configuration& q,
                  const VectorU& u);

}  // namespace syncarm::model
