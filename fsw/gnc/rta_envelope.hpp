#pragma once
// The run-time assurance envelope (issue 28 item 4; fsw/gnc/README.md, "Run-
// time assurance"): one joint-rate command checked one guidance step ahead.
// The predicted state after one agent step dt at the command:
//   qm'   = qm + dt cmd                 (the arm at the commanded rates)
//   r0'   = r0 + dt r0dot,  q_IB' = q_IB (x) exp(dt w0 / 2)    (w0 in B)
//   q_IT' = q_IT (x) exp(dt w_T / 2)                            (w_T in T)
// (the base and the target propagated by their current rates; the target's
// CoM is I's origin, SPEC §2). At that state: the flight clearance monitor's
// certified lower bound against the keep-out margin, sigma_min of J_m, the
// distance of each joint angle to its URDF position limits; and the command
// itself finite and within the rate limit. Pure and allocation-free after
// configure(); rotations by det::sincos (STYLE 7c).

#include <array>
#include <cstdint>
#include <optional>

#include "fsw/exec/rate_group_table.hpp"
#include "fsw/gnc/clearance.hpp"
#include "fsw/gnc/controller.hpp"
#include "fsw/gnc/rta_config.hpp"
#include "fsw/model/target_rotation.hpp"

namespace syncarm::gnc {

/// Everything the guard needs at init besides the laws; defaults: the
/// flight table's rows (FlightConfig::clearance, rta, singularityThreshold,
/// limits.jointRateCmd) and the guidance period (SPEC §4: 0.3 s).
struct RtaSetup {
  ClearanceGeometry clearance;  ///< the monitor's geometry and keep-out margin, m
  RtaParams params;             ///< the guard's own parameters
  /// The terminating threshold on sigma_min; params.sigmaMin must exceed it.
  double singularityThreshold = config::defaultSi(config::FlightKey::kSingularityThreshold);
  /// rad/s: |cmd_i| above it is out of range (joint_rate_cmd_max_deg_s).
  double rateLimit = config::defaultSi(config::FlightKey::kJointRateCmdMax);
  /// s: the prediction horizon, one agent step (30 ticks of 10 ms).
  double stepS = exec::periodS(exec::kGuidancePeriodTicks);
  /// The monitor's pair groups the guard checks (PairGroup bits): all of
  /// them, the self pairs too (the elbow pair that overlaps by construction
  /// is the contract's allowed pair, out of the table: fsw/gnc/README.md).
  unsigned groups = kGroupAll;
};

/// Extra margins a command must keep (zero: the checks; the return margins:
/// the hysteresis of the switch back to the primary).
struct RtaExtra {
  double clearance = 0.0;  ///< m
  double sigma = 0.0;      ///< mixed
  double joint = 0.0;      ///< rad
};

/// The prediction of one agent step and its checks.
class RtaEnvelope {
 public:
  /// model: the controller's 7-joint model (kept by reference). Statuses:
  /// kOk; kBadArgument (not 7 joints; a non-finite or negative parameter;
  /// sigmaMin not above the singularity threshold; a dwell or growth count
  /// of 0; dt or the rate limit not > 0; a joint whose limits leave no room
  /// inside the margins; the monitor refusing the geometry).
  [[nodiscard]] Status configure(const model::RobotModel& model, const RtaSetup& setup);

  /// The RtaCheck bits (of kRtaClearance, kRtaSigma, kRtaJoints, kRtaOutput,
  /// kRtaPredict) that `cmd` (rad/s) fires at the state x and the target
  /// state `target`, each with the margin `extra` added to its threshold,
  /// and every margin into `m`. With kRtaOutput fired (a non-finite
  /// command) nothing is predicted and the other margins are 0. Not
  /// configured: kRtaPredict. Guidance thread; no allocation.
  std::uint32_t check(const RobotState& x, const model::TargetState& target, const ArmVector& cmd,
                      const RtaExtra& extra, RtaMargins& m);

  /// The predicted configuration and target pose of the last check (for
  /// tests and telemetry).
  const model::Configuration& predicted() const { return m_q; }
  const model::Transform& predictedTarget() const { return m_oMt; }
  /// The monitor's result at the last prediction.
  const ClearanceResult& clearance() const { return m_result; }
  const RtaSetup& setup() const { return m_setup; }

 private:
  double jointMargin() const;

  const model::RobotModel* m_model = nullptr;
  std::optional<model::RobotData> m_data;  ///< the predicted state's kinematics
  ClearanceMonitor m_monitor;
  ClearanceResult m_result;
  RtaSetup m_setup;
  model::Configuration m_q;                             ///< the predicted configuration
  model::Transform m_oMt;                               ///< the predicted target pose in I
  std::array<double, kArmJoints> m_lower{}, m_upper{};  ///< rad, URDF limits (+-inf: none)
  double m_rateBound = 0.0;  ///< rad/s: the rate limit, float32 rounding allowed
};

/// The rotation exp(phi / 2) as a unit quaternion (phi: rotation vector,
/// rad): det::sincos of |phi| / 2; the identity for phi = 0.
Eigen::Quaterniond rotationQuaternion(const Eigen::Vector3d& phi);

}  // namespace syncarm::gnc
