#pragma once
// Sizes and parameter types of the GNC component (SPEC §3, §5, §6). All
// numbers come from the flight table at init (fsw/config); the parameter
// structs' defaults are its rows' defaults (fsw/config/flight_keys.hpp), so
// none is a constant here except the interface sizes that SPEC §6 fixes.

#include <Eigen/Core>

#include "fsw/config/flight_keys.hpp"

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
  /// Run-time assurance: neither the primary's nor the recovery's command
  /// stays in the envelope (fsw/gnc/rta_guidance.hpp); the command is zero
  /// and the executive goes to HOLD.
  kHold,
};

/// Table 1 gains (paper §3.2): scalar, the same for every base / arm DoF.
/// Defaults: the flight table's rows (base_kp ...).
struct ControllerGains {
  double baseKp = config::defaultSi(config::FlightKey::kBaseKp);  ///< 1/s^2 (0.4)
  double baseKd = config::defaultSi(config::FlightKey::kBaseKd);  ///< 1/s (0.3)
  double armKp = config::defaultSi(config::FlightKey::kArmKp);    ///< 1/s^2 (2.5)
  double armKd = config::defaultSi(config::FlightKey::kArmKd);    ///< 1/s (1.25)
};

/// Actuator limits (SPEC §3); each component is clamped to +/- the limit.
/// Defaults: the flight table's rows (base_torque_max_Nm ...).
struct ActuatorLimits {
  /// N m, per axis of n0 (B).
  double baseTorque = config::defaultSi(config::FlightKey::kBaseTorqueMax);
  /// N, per axis of f0 (I).
  double baseForce = config::defaultSi(config::FlightKey::kBaseForceMax);
  /// N m, per joint.
  double jointTorque = config::defaultSi(config::FlightKey::kJointTorqueMax);
  /// rad/s (3 deg/s), per joint.
  double jointRateCmd = config::defaultSi(config::FlightKey::kJointRateCmdMax);
};

/// Success thresholds (SPEC §6, paper §4.1). Defaults: the flight table's
/// rows (success_position_m ...).
struct SuccessThresholds {
  /// m, on r~_ax and r~_tx each.
  double position = config::defaultSi(config::FlightKey::kSuccessPosition);
  double angle = config::defaultSi(config::FlightKey::kSuccessAngle);  ///< rad (5 deg), on theta~
  double hold = config::defaultSi(config::FlightKey::kSuccessHold);    ///< s, consecutive
};

}  // namespace syncarm::gnc
