#pragma once
// Sizes and parameter types of the GNC component (SPEC §3, §5, §6). All
// numbers come from the scenario configuration at init; none is a constant
// here except the interface sizes that SPEC §6 fixes.

#include <Eigen/Core>

namespace syncarm::gnc {

/// Arm joints the guidance interface is built for (SPEC §3, §6).
inline constexpr int kArmJoints = 7;
/// Observation size (SPEC §6, paper Eq. 9).
inline constexpr int kObservationSize = 32;
/// Generalized size for the 7-joint arm.
inline constexpr int kDof = 6 + kArmJoints;

using ArmVector = Eigen::Matrix<double, kArmJoints, 1>;
using Observation = Eigen::Matrix<double, kObservationSize, 1>;
using ArmJacobian = Eigen::Matrix<double, 6, kArmJoints>;

/// Expected failures of the GNC functions (STYLE §7-8).
enum class Status {
  kOk = 0,
  kNotConfigured,  ///< a step before configure()
  kBadArgument,    ///< a size or value out of range (e.g. NaN state)
  kSingular,       ///< the arm Jacobian is below the singularity threshold
};

/// Table 1 gains (paper §3.2): scalar, the same for every base / arm DoF.
struct ControllerGains {
  double baseKp = 0.4;  ///< 1/s^2
  double baseKd = 0.3;  ///< 1/s
  double armKp = 2.5;   ///< 1/s^2
  double armKd = 1.25;  ///< 1/s
};

/// Actuator limits (SPEC §3); each component is clamped to +/- the limit.
struct ActuatorLimits {
  double baseTorque = 20.0;                   ///< N m, per axis of n0 (B)
  double baseForce = 50.0;                    ///< N, per axis of f0 (I)
  double jointTorque = 100.0;                 ///< N m, per joint
  double jointRateCmd = 0.05235987755982988;  ///< rad/s (3 deg/s), per joint
};

/// Success thresholds (SPEC §6, paper §4.1).
struct SuccessThresholds {
  double position = 0.05;              ///< m, on r~_ax and r~_tx each
  double angle = 0.08726646259971647;  ///< rad (5 deg), on theta~
  double hold = 30.0;                  ///< s, consecutive
};

}  // namespace syncarm::gnc
