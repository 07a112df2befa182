#pragma once
// The run-time assurance guard's parameters and its per-step report (issue
// 28 item 4; fsw/gnc/README.md, "Run-time assurance"). Defaults: the flight
// table's rows (fsw/config/flight_keys.hpp, rta_enabled ...). A leaf header
// (the flight table includes it for FlightConfig::rta).

#include <cstdint>

#include "fsw/config/flight_keys.hpp"

namespace syncarm::gnc {

/// The guard's switch, thresholds and timing, SI (rad, m), counts in agent
/// steps. The keep-out margin is the clearance monitor's
/// (ClearanceGeometry::keepOut, clearance_keep_out_m); the rate limit the
/// actuator limits' (joint_rate_cmd_max_deg_s).
struct RtaParams {
  /// Off: RtaGuidance is the primary law alone (its command and status, bit
  /// for bit; no check runs).
  bool enabled = config::defaultFlag(config::FlightKey::kRtaEnabled);
  /// sigma_min of J_m at the predicted configuration below it violates
  /// (mixed units, fsw/gnc/singularity.hpp); must exceed the terminating
  /// singularity threshold.
  double sigmaMin = config::defaultSi(config::FlightKey::kRtaSigmaMin);
  /// rad: a predicted joint angle nearer a URDF position limit than this violates.
  double jointMargin = config::defaultSi(config::FlightKey::kRtaJointMargin);
  /// m: the recovery's floor, at most the keep-out margin. A recovery
  /// command flies while its predicted clearance keeps it, or while it
  /// leaves the clearance no worse than the zero command would: the primary
  /// is switched out at the keep-out, and a step of DLS from there may not
  /// clear it again.
  double recoveryClearance = config::defaultSi(config::FlightKey::kRtaRecoveryClearance);
  /// Agent steps the recovery law flies at least once switched in.
  std::uint32_t dwellSteps = config::defaultCount(config::FlightKey::kRtaDwell);
  /// Returns to the primary per episode at most; then the recovery flies to
  /// the episode's end (reset()): a primary caught this often is not
  /// trusted again (>= 1).
  std::uint32_t maxReturns = config::defaultCount(config::FlightKey::kRtaMaxReturns);
  /// Hysteresis, m / mixed / rad: the primary returns only when its command
  /// keeps this much more clearance, sigma_min and joint margin.
  double returnClearance = config::defaultSi(config::FlightKey::kRtaReturnClearance);
  double returnSigma = config::defaultSi(config::FlightKey::kRtaReturnSigma);
  double returnJoint = config::defaultSi(config::FlightKey::kRtaReturnJoint);
  /// The EE error growing this many agent steps in a row violates.
  std::uint32_t growthSteps = config::defaultCount(config::FlightKey::kRtaGrowthSteps);
  /// A step grows the error when |r~| rises by more than growthPosition (m)
  /// or theta~ by more than growthAngle (rad) since the previous step.
  double growthPosition = config::defaultSi(config::FlightKey::kRtaGrowthPosition);
  double growthAngle = config::defaultSi(config::FlightKey::kRtaGrowthAngle);
};

/// Which law commands this step.
enum class RtaMode : std::uint8_t {
  kPrimary = 0,   ///< the primary's command (the policy)
  kRecovery = 1,  ///< the recovery's command (DLS)
  kHold = 2,      ///< neither is safe: zero command, Status::kHold, latched until reset()
};

/// The checks, a bit each (RtaReport::primaryFired, recoveryFired).
enum RtaCheck : std::uint32_t {
  kRtaClearance = 1u << 0,  ///< predicted clearance below the keep-out margin
  kRtaSigma = 1u << 1,      ///< predicted sigma_min below RtaParams::sigmaMin
  kRtaJoints = 1u << 2,     ///< a predicted joint angle within the margin of a limit
  kRtaOutput = 1u << 3,     ///< a non-finite command or |cmd_i| above the rate limit
  kRtaGrowth = 1u << 4,     ///< the EE error grew growthSteps steps in a row
  kRtaLawStatus = 1u << 5,  ///< the law returned a status other than kOk
  kRtaPredict = 1u << 6,    ///< the predicted state could not be evaluated (monitor status)
};

/// Each check's margin for one command (positive: inside the envelope).
struct RtaMargins {
  double clearance = 0.0;  ///< m: predicted clearance - keep-out margin
  double sigma = 0.0;      ///< predicted sigma_min - RtaParams::sigmaMin
  double joint = 0.0;      ///< rad: min over joints of the distance to a limit - jointMargin
  double rate = 0.0;       ///< rad/s: rate limit - max |cmd_i| (-inf when not finite)
  std::uint32_t pair = 0;  ///< index of the clearance monitor's closest pair
};

/// What one step of the guard did (a POD for telemetry and events).
struct RtaReport {
  RtaMode mode = RtaMode::kPrimary;  ///< whose command this step is
  bool switched = false;             ///< the mode changed at this step
  bool recoveryAsked = false;        ///< the recovery law ran this step
  std::uint32_t primaryFired = 0;    ///< RtaCheck bits of the primary's command
  std::uint32_t recoveryFired = 0;   ///< RtaCheck bits of the recovery's command
  RtaMargins primary;                ///< margins of the primary's command
  RtaMargins recovery;               ///< margins of the recovery's (valid if recoveryAsked)
  /// Margins of the zero command (valid if stopAsked): asked when the
  /// recovery's command fails only clearance or joints, the bar it must meet.
  RtaMargins stop;
  bool stopAsked = false;
  std::uint32_t growthRun = 0;       ///< steps in a row the EE error has grown (primary mode)
  std::uint32_t recoverySteps = 0;   ///< recovery commands since the last switch to recovery
  std::uint32_t toRecovery = 0;      ///< switches primary -> recovery since reset()
  std::uint32_t toPrimary = 0;       ///< switches recovery -> primary since reset()
  std::uint32_t toHold = 0;          ///< entries into HOLD since reset() (0 or 1: latched)
};

}  // namespace syncarm::gnc
