#pragma once
// The rows of the flight table (fsw/config/flight.cfg, STYLE §7e): one row
// per key — name, type, range, unit, default, the FlightConfig field it
// fills and what it means. The parser and its error texts
// (flight_config.cpp), the key table of README.md (checked by
// tests/unit/fsw/config/test_flight_table_doc.cpp) and the in-code defaults
// of the parameter structs (gnc::ControllerGains, gnc::ActuatorLimits,
// gnc::SuccessThresholds, gnc::RtaParams, the singularity threshold, the nav stale limit)
// all come from these rows; no other list of the keys exists.
//
// A leaf header: it names FlightConfig's fields only as tokens, expanded in
// flight_config.cpp, so fsw/gnc may include it for its defaults.

#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/core/units.hpp"
#include "fsw/exec/rate_group_table.hpp"

namespace syncarm::config {


/// SPEC §3: the joint-rate command cap, deg/s. The bound and the default of
/// joint_rate_cmd_max_deg_s; in rad/s (maxSi), the largest action scale a
/// policy image may carry (nn::kMaxActionScale).
inline constexpr double kJointRateCapDegS = 3.0;

/// SPEC §4: one episode, s. The bound of success_hold_s (a longer hold
/// never succeeds) and the scenario's default episode_s (sim/config).
inline constexpr double kEpisodeS = 420.0;

/// Agent steps of one episode: kEpisodeS over the guidance period (30
/// ticks of 10 ms), 1400.
inline constexpr std::int64_t kEpisodeSteps =
    static_cast<std::int64_t>(kEpisodeS * 1e9) /
    (exec::kMinorFrameNs * static_cast<std::int64_t>(exec::kGuidancePeriodTicks));

/// What a key's value is, in the file.
enum class KeyType : std::uint8_t {
  kReal,     ///< a decimal number, SI
  kDegrees,  ///< a decimal number in degrees; stored as x * core::kRadPerDeg (rad)
  kTicks,    ///< a whole number of control ticks
  kPath,     ///< a file path, relative to the table's folder or absolute
  kCount,    ///< a whole number of something else (agent steps); >= 1 like a tick count
  kFlag,     ///< a switch: 0 (off) or 1 (on); the one type whose value may be 0
};

/// Whether a key must be given.
enum class Need : std::uint8_t {
  kRequired,  ///< absent: kMissingKey
  kOptional,  ///< absent: the row's default
};

// The rows. Columns: enumerator, key, type, largest value (file units; every
// value is > 0, a tick count or count >= 1; a flag is 0 or 1, its largest
// value 1), unit (file units), default (file units:
// what an optional key takes when absent, and every in-code default; the
// shipped table holds it too), need, the FlightConfig field, meaning.
// clang-format off
#define SYNCARM_FLIGHT_KEYS(X)                                                                     \
  X(kBaseKp, "base_kp", kReal, 100.0, "1/s^2", 0.4, kRequired, gains.baseKp,                       \
    "base Kp, attitude and position (paper Table 1, SPEC §5)")                                     \
  X(kBaseKd, "base_kd", kReal, 100.0, "1/s", 0.3, kRequired, gains.baseKd,                         \
    "base Kd (Table 1)")                                                                           \
  X(kArmKp, "arm_kp", kReal, 100.0, "1/s^2", 2.5, kRequired, gains.armKp, "arm Kp (Table 1)")      \
  X(kArmKd, "arm_kd", kReal, 100.0, "1/s", 1.25, kRequired, gains.armKd, "arm Kd (Table 1)")       \
  X(kBaseTorqueMax, "base_torque_max_Nm", kReal, 1000.0, "N m", 20.0, kRequired,                   \
    limits.baseTorque, "base torque limit, per axis of n0 in B (SPEC §3)")                         \
  X(kBaseForceMax, "base_force_max_N", kReal, 1000.0, "N", 50.0, kRequired, limits.baseForce,      \
    "base force limit, per axis of f0 in I (SPEC §3)")                                             \
  /* The drives' RPDO1 torque is int32 µN m (fsw/canopen/canopen_defs.hpp): < 2147 N m. */         \
  X(kJointTorqueMax, "joint_torque_max_Nm", kReal, 2000.0, "N m", 100.0, kRequired,                \
    limits.jointTorque, "joint torque limit, per joint (SPEC §3)")                                 \
  X(kJointRateCmdMax, "joint_rate_cmd_max_deg_s", kDegrees, kJointRateCapDegS, "deg/s",            \
    kJointRateCapDegS, kRequired, limits.jointRateCmd,                                             \
    "joint-rate command limit, per joint; the policy's action scale (SPEC §3)")                    \
  X(kSuccessPosition, "success_position_m", kReal, 1.0, "m", 0.05, kRequired,                      \
    thresholds.position, "success: r~_ax and r~_tx each below (SPEC §6)")                          \
  X(kSuccessAngle, "success_angle_deg", kDegrees, 180.0, "deg", 5.0, kRequired,                    \
    thresholds.angle, "success: theta~ below (SPEC §6)")                                           \
  X(kSuccessHold, "success_hold_s", kReal, kEpisodeS, "s", 30.0, kRequired, thresholds.hold,       \
    "success: both held this long, consecutive (SPEC §6); at most one episode")                    \
  X(kSingularityThreshold, "singularity_threshold", kReal, 1.0, "mixed", 0.01, kRequired,          \
    singularityThreshold,                                                                          \
    "singular arm: sigma_min of J_m below (SPEC §4; fsw/gnc/singularity.hpp)")                     \
  X(kNavStaleLimit, "nav_stale_limit_ticks", kTicks, 100.0, "ticks", 3.0, kRequired,               \
    navStaleLimitTicks, "ticks without fresh nav before HOLD (fsw/app/control_task.hpp)")          \
  X(kGuidanceDeadline, "guidance_deadline_ticks", kTicks,                                          \
    static_cast<double>(exec::kGuidancePeriodTicks), "ticks",                                      \
    static_cast<double>(exec::kDefaultGuidanceDeadline), kOptional, guidanceDeadlineTicks,         \
    "LET deadline D of the guidance rate group (SPEC §7, fsw/exec/rate_group_table.hpp)")          \
  /* The clearance monitor (fsw/gnc/clearance.hpp): keep-out margin and the geometry it */       \
  /* assumes (fsw/gnc/README.md, "Clearance monitor"); optional, the shipped table holds them. */ \
  X(kClearanceKeepOut, "clearance_keep_out_m", kReal, 1.0, "m", 0.03, kOptional,                  \
    clearance.keepOut, "keep-out margin: clearance below it violates (fsw/gnc/clearance.hpp)")     \
  X(kLinkRadius, "link_radius_m", kReal, 0.5, "m", 0.06, kOptional, clearance.linkRadius,          \
    "arm link cylinders' radius, joint i to joint i+1 (SPEC §3)")                                  \
  X(kToolRadius, "tool_radius_m", kReal, 0.5, "m", 0.08, kOptional, clearance.toolRadius,          \
    "tool cylinder's radius, on the last link, ending at the EE tip")                              \
  X(kToolLength, "tool_length_m", kReal, 1.0, "m", 0.10, kOptional, clearance.toolLength,          \
    "tool cylinder's length along x_EE, ending at the EE tip")                                     \
  X(kBaseSizeX, "base_size_x_m", kReal, 10.0, "m", 1.5, kOptional, clearance.baseX,                \
    "servicer base box along X_B, centred on the base CoM (SPEC §3)")                              \
  X(kBaseSizeY, "base_size_y_m", kReal, 10.0, "m", 1.2, kOptional, clearance.baseY,                \
    "servicer base box along Y_B (ours: SPEC §3 gives only X)")                                    \
  X(kBaseSizeZ, "base_size_z_m", kReal, 10.0, "m", 1.2, kOptional, clearance.baseZ,                \
    "servicer base box along Z_B (ours)")                                                          \
  X(kTargetRadius, "target_radius_m", kReal, 10.0, "m", 0.5, kOptional, clearance.targetRadius,    \
    "target body cylinder's radius, axis z_T, centred on the target CoM (SPEC §3)")                \
  X(kTargetHeight, "target_height_m", kReal, 10.0, "m", 0.8, kOptional, clearance.targetHeight,    \
    "target body cylinder's height along z_T (faces at +-height/2)")                               \
  X(kPanelWidth, "panel_width_m", kReal, 10.0, "m", 1.0, kOptional, clearance.panelWidth,          \
    "each solar panel along x_T, centred on x_T = 0 (SPEC §3)")                                    \
  X(kPanelInner, "panel_inner_m", kReal, 10.0, "m", 0.5, kOptional, clearance.panelInner,          \
    "panels' inner edge, at y_T = +-inner (SPEC §3)")                                                         \
  X(kPanelOuter, "panel_outer_m", kReal, 20.0, "m", 2.0, kOptional, clearance.panelOuter,          \
    "panels' outer edge, at y_T = +-outer (SPEC §3)")                                                         \
  X(kPanelThickness, "panel_thickness_m", kReal, 1.0, "m", 0.02, kOptional,                        \
    clearance.panelThickness, "panels' thickness along z_T, centred on z_T = 0 (ours)")            \
  /* Run-time assurance (fsw/gnc/rta_guidance.hpp, fsw/gnc/README.md "Run-time assurance"): */    \
  /* the guard over the policy, DLS the recovery; optional, the shipped table holds them. */      \
  X(kRtaEnabled, "rta_enabled", kFlag, 1.0, "", 0.0, kOptional, rta.enabled,                       \
    "run-time assurance on (1) or off (0): off, guidance is the primary law alone")               \
  X(kRtaSigmaMin, "rta_sigma_min", kReal, 1.0, "mixed", 0.02, kOptional, rta.sigmaMin,             \
    "RTA: predicted sigma_min of J_m below it violates; > singularity_threshold")                 \
  X(kRtaJointMargin, "rta_joint_margin_deg", kDegrees, 90.0, "deg", 2.0, kOptional,                \
    rta.jointMargin, "RTA: predicted joint angle nearer a URDF limit than this violates")         \
  X(kRtaRecoveryClearance, "rta_recovery_clearance_m", kReal, 1.0, "m", 0.01, kOptional,          \
    rta.recoveryClearance,                                                                         \
    "RTA: the recovery's command keeps this predicted clearance (<= the keep-out) or does no worse than stopping") \
  X(kRtaDwell, "rta_dwell_steps", kCount, 1000.0, "steps", 10.0, kOptional, rta.dwellSteps,        \
    "RTA: agent steps the recovery law flies at least, once switched in")                          \
  X(kRtaMaxReturns, "rta_max_returns", kCount, 1000.0, "returns", 3.0, kOptional, rta.maxReturns,   \
    "RTA: the policy returns at most this often per episode; then the recovery flies to its end")  \
  X(kRtaReturnClearance, "rta_return_clearance_m", kReal, 1.0, "m", 0.02, kOptional,               \
    rta.returnClearance, "RTA hysteresis: the primary returns only with this more clearance")     \
  X(kRtaReturnSigma, "rta_return_sigma", kReal, 1.0, "mixed", 0.005, kOptional, rta.returnSigma,   \
    "RTA hysteresis: ... and this much more sigma_min than rta_sigma_min")                         \
  X(kRtaReturnJoint, "rta_return_joint_deg", kDegrees, 90.0, "deg", 1.0, kOptional,                \
    rta.returnJoint, "RTA hysteresis: ... and this much more joint margin")                        \
  X(kRtaGrowthSteps, "rta_growth_steps", kCount, 1400.0, "steps", 20.0, kOptional,                 \
    rta.growthSteps, "RTA: the EE error growing this many agent steps in a row violates")          \
  X(kRtaGrowthPosition, "rta_growth_position_m", kReal, 1.0, "m", 0.001, kOptional,                \
    rta.growthPosition, "RTA: a step grows the error when norm(r~) rises by more than this")     \
  X(kRtaGrowthAngle, "rta_growth_angle_deg", kDegrees, 180.0, "deg", 0.1, kOptional,               \
    rta.growthAngle, "RTA: ... or theta~ by more than this")                                       \
  X(kUrdf, "urdf", kPath, 0.0, "", 0.0, kRequired, urdfPath,                                       \
    "the controller's model (URDF), relative to the table's folder or absolute")
// clang-format on

/// Index of each key's row in kFlightKeys.
enum class FlightKey : std::uint8_t {
#define SYNCARM_KEY_ENUM(id, name, type, max, unit, dflt, need, field, meaning) id,
  SYNCARM_FLIGHT_KEYS(SYNCARM_KEY_ENUM)
#undef SYNCARM_KEY_ENUM
      kCount
};

/// Keys of the table.
inline constexpr std::size_t kFlightKeyCount = static_cast<std::size_t>(FlightKey::kCount);

/// One key of the table. Strings are static.
struct KeyRow {
  const char* name;     ///< the key, as written in the file
  KeyType type;         ///< what its value is
  double max;           ///< largest value, file units (> 0 always; ticks >= 1)
  const char* unit;     ///< of the value in the file; "" for a path
  double defaultValue;  ///< file units; optional keys take it when absent
  Need need;            ///< required or optional
  const char* field;    ///< the FlightConfig member it fills, e.g. "gains.baseKp"
  const char* meaning;  ///< one line for the docs
};

/// The table's rows, in file order of the shipped table.
inline constexpr std::array<KeyRow, kFlightKeyCount> kFlightKeys{{
#define SYNCARM_KEY_ROW(id, name, type, max, unit, dflt, need, field, meaning) \
  {name, KeyType::type, max, unit, dflt, Need::need, #field, meaning},
    SYNCARM_FLIGHT_KEYS(SYNCARM_KEY_ROW)
#undef SYNCARM_KEY_ROW
}};

/// The row of `k`.
constexpr const KeyRow& keyRow(FlightKey k) noexcept {
  return kFlightKeys[static_cast<std::size_t>(k)];
}

/// A value of row `r` in file units -> SI (degrees -> rad; the rest as is).
constexpr double toSi(const KeyRow& r, double x) noexcept {
  return r.type == KeyType::kDegrees ? x * core::kRadPerDeg : x;
}

/// The default of `k` in SI units: bit for bit what the parser stores for
/// the file's default.
constexpr double defaultSi(FlightKey k) noexcept {
  return toSi(keyRow(k), keyRow(k).defaultValue);
}

/// The default of the tick count (or count) `k`.
constexpr std::uint32_t defaultTicks(FlightKey k) noexcept {
  return static_cast<std::uint32_t>(keyRow(k).defaultValue);
}

/// The default of the count `k` (agent steps ...).
constexpr std::uint32_t defaultCount(FlightKey k) noexcept { return defaultTicks(k); }

/// The default of the flag `k`.
constexpr bool defaultFlag(FlightKey k) noexcept { return keyRow(k).defaultValue != 0.0; }

/// The largest value of `k` in SI units.
constexpr double maxSi(FlightKey k) noexcept {
  return toSi(keyRow(k), keyRow(k).max);
}

/// The rows are consistent (cFE-style table verification at compile time):
/// every number key's default is inside its range, a tick count's (or
/// count's) a whole number; a flag's range is 0..1 and its default 0 or 1;
/// a path has neither.
constexpr bool rowsAreValid() noexcept {
  for (const KeyRow& r : kFlightKeys) {
    if (r.type == KeyType::kPath) {
      if (r.max != 0.0 || r.defaultValue != 0.0) return false;
      continue;
    }
    if (r.type == KeyType::kFlag) {
      if (r.max != 1.0 || (r.defaultValue != 0.0 && r.defaultValue != 1.0)) return false;
      continue;
    }
    if (!(r.defaultValue > 0.0) || r.defaultValue > r.max) return false;
    if ((r.type == KeyType::kTicks || r.type == KeyType::kCount) &&
        (r.defaultValue < 1.0 ||
         r.defaultValue != static_cast<double>(static_cast<std::uint32_t>(r.defaultValue))))
      return false;
  }
  return true;
}
static_assert(rowsAreValid(), "a flight table row's default is outside its range");

}  // namespace syncarm::config
