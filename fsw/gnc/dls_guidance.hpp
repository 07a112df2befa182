#pragma once
// Classical guidance baseline (issue 3): damped-least-squares resolved-rate
// control on the full 6-D EE pose error, plus a null-space term that climbs
// the manipulability gradient (keeps away from singularities).
//
//   xi      = [w*; v*] - J_b u0 + [k_rot R_EE log(DCM~); k_pos (p* - p)]  (in I)
//   lambda2 = lambda0^2 + lambda_max^2 (1 - (sigma_min / eps)^2) if sigma_min < eps
//   qmdot   = J_m^T (J_m J_m^T + lambda2 I)^-1 xi
//             + (I - J_m^+ J_m) k_null grad_qm log(manipulability)
// then scaled uniformly so that every |qmdot_i| <= the rate limit (the
// direction is kept). J_b, J_m: base and arm blocks of J_EE (SPEC §2).
// References: Nakamura & Hanafusa 1986 (damping), Yoshikawa 1985
// (manipulability), Siciliano et al., Robotics, §3.7 (redundancy).

#include <optional>

#include "fsw/config/flight_keys.hpp"
#include "fsw/gnc/guidance.hpp"
#include "fsw/gnc/singularity.hpp"

namespace syncarm::gnc {

struct DlsParams {
  double kPos = 0.2;                       ///< 1/s, position error gain
  double kRot = 0.2;                       ///< 1/s, attitude error gain
  double lambda0 = 1e-3;                   ///< always-on damping (Jacobian units)
  double lambdaMax = 0.05;                 ///< damping at sigma_min = 0
  double epsilon = 0.05;                   ///< sigma_min below which damping grows
  double kNull = 0.002;                    ///< rad/s per unit of grad log(manipulability)
  double fdStep = 1e-5;                    ///< rad, finite-difference step of the gradient
  /// rad/s (3 deg/s): the flight table's joint_rate_cmd_max_deg_s default.
  double rateLimit = config::defaultSi(config::FlightKey::kJointRateCmdMax);
};

class DlsGuidance final : public GuidanceLaw {
 public:
  /// model: the controller's 7-joint model (kept by reference).
  /// Statuses: kOk; kBadArgument (not 7 joints, non-positive limit).
  [[nodiscard]] Status configure(const model::RobotModel& model, const DlsParams& params);
  /// Statuses: kOk; kNotConfigured; kBadArgument (non-finite input).
  [[nodiscard]] Status step(const GuidanceInput& in, ArmVector& qmdotCmd) override;

  /// sigma_min of the last step (see singularity.hpp).
  double lastSigmaMin() const { return m_sigmaMin; }

 private:
  Eigen::Matrix<double, 6, 1> taskTwist(const GuidanceInput& in, const model::Jacobian6U& J) const;
  ArmVector nullSpaceGradient(const model::Configuration& q, double logW0);

  const model::RobotModel* m_model = nullptr;
  std::optional<model::RobotData> m_data;
  DlsParams m_params;
  model::Configuration m_probe;  ///< scratch configuration for the gradient
  double m_sigmaMin = 0.0;
};

}  // namespace syncarm::gnc
