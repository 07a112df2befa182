#pragma once
// Feedback-linearization controller of paper Eq. 8 / SPEC §5:
//   tau = H(q) [PD(q0* - q0); PD(qm* - qm)] + C(q, u) u,
// with Table 1's scalar gains, then actuator saturation (SPEC §3).
// The base PD acts on u's base part [w0 (B); r0dot (I)]: the attitude error is
// the vector part of the error quaternion q_e = q0^-1 (x) q0* (x 2, in B, the
// small-angle rotation vector), the position error r0* - r0 is in I. The arm
// PD has qmdot* (the guidance command) as velocity reference.
// H a + C u is evaluated as rnea(q, u, a) (the same quantity, one pass).
// Pure maths, no allocation after configure(), not thread-safe (one per thread).

#include <optional>

#include "fsw/gnc/base_trajectory.hpp"
#include "fsw/gnc/gnc_config.hpp"
#include "fsw/gnc/saturation.hpp"
#include "fsw/model/algorithms.hpp"

namespace syncarm::gnc {

/// Measured state of the robot the controller reads each tick.
struct RobotState {
  model::Configuration q;  ///< r0 (I), q0 = q_IB, qm (rad)
  model::VectorU u;        ///< [w0 (B), r0dot (I), qmdot], size 13
};

/// What one control tick produced (for telemetry and tests).
struct ControlOutput {
  model::VectorU tau;       ///< saturated generalized force (size 13)
  model::VectorU accelCmd;  ///< the PD accelerations fed to H (size 13)
  Eigen::Vector3d attitudeError = Eigen::Vector3d::Zero();  ///< rad, in B
  bool saturated = false;
};

class FeedbackLinearizationController {
 public:
  /// model: the controller's (nominal) model, kept by reference, must be a
  /// 7-joint chain and outlive the controller. Returns kBadArgument otherwise.
  [[nodiscard]] Status configure(const model::RobotModel& model, const ControllerGains& gains,
                                 const ActuatorLimits& limits);

  /// One 100 Hz tick: torques for the state x, the base reference and the arm
  /// reference (qm*, qmdot*). Writes out; allocates nothing.
  /// Statuses: kOk; kNotConfigured; kBadArgument (state of the wrong size / NaN).
  [[nodiscard]] Status step(const RobotState& x, const BaseReference& base, const ArmVector& qmStar,
                            const ArmVector& qmdotStar, ControlOutput& out);

  const SaturationCounters& counters() const { return m_counters; }
  void resetCounters() { m_counters = {}; }

 private:
  void pdAccelerations(const RobotState& x, const BaseReference& base, const ArmVector& qmStar,
                       const ArmVector& qmdotStar, ControlOutput& out) const;

  const model::RobotModel* m_model = nullptr;
  std::optional<model::RobotData> m_data;  ///< workspace, built at configure (no heap)
  ControllerGains m_gains;
  ActuatorLimits m_limits;
  SaturationCounters m_counters;
};

/// Attitude error of q0 relative to q0* (rad, in B): 2 sign(w) vec(q0^-1 (x) q0*).
Eigen::Vector3d attitudeError(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q0Star);

}  // namespace syncarm::gnc
