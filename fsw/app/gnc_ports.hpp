#pragma once
// Payloads of the GNC components' LET ports (trivially copyable, plain
// arrays: ports memcpy them; SI units, SPEC §2 conventions):
//   nav input -> guidance, control  NavFrame       every tick (external input)
//   guidance  -> control            RateCommand    every agent step, at release + D
//   control   -> egress             ActuatorFrame  every tick (lockstep egress)
//   control, guidance -> telemetry  ControlStatus, GuidanceStatus
// The adapters at the edge (DDS, CAN, the in-process plant) convert to and
// from these; no component sees a DDS or simulator type.
#include <array>
#include <cstdint>

#include "fsw/gnc/ee_state.hpp"
#include "fsw/model/target_rotation.hpp"

namespace syncarm::app {

/// NavFrame::flags bits.
inline constexpr std::uint32_t kNavLastTick = 1U;  ///< the episode's last tick
inline constexpr std::uint32_t kNavIdle = 2U;      ///< no episode runs (alignment padding)
inline constexpr std::uint32_t kNavStale = 4U;     ///< released on the last frame: nothing new came

/// The sensor data of one tick (nav state + joint states), written before
/// release(k) by whoever drives the lockstep clock (an external input).
struct NavFrame {
  std::uint64_t seq = 0;      ///< fresh samples received since boot (0: none yet)
  std::uint32_t episode = 0;  ///< episode counter of the lockstep peer
  std::uint32_t tick = 0;     ///< tick within the episode
  std::uint32_t flags = 0;    ///< kNavLastTick, kNavIdle, kNavStale
  std::array<double, 3> r0{}, w0{}, r0dot{};
  std::array<double, 4> q0{1.0, 0.0, 0.0, 0.0};  ///< q_IB, [w, x, y, z]
  std::array<double, 7> qm{}, qmdot{};
  std::uint32_t jointMissing = 0;  ///< bit i: joint i did not answer this tick (last value kept)
  std::uint32_t jointFault = 0;    ///< 1: the joint bus reports a drive or bus fault
  std::array<double, 9> eeR{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< desired R_I,EE*, row-major
  std::array<double, 3> eeP{}, eeW{}, eeV{};
  std::array<double, 4> targetQ{1.0, 0.0, 0.0, 0.0};  ///< q_IT, [w, x, y, z] (NavState target_q)
  std::array<double, 3> targetW{};                    ///< rad/s, in T (NavState target_w)
};

/// Why the FSW is in HOLD (telemetry hold_reason).
enum class HoldReason : std::uint8_t {
  kNone = 0,
  kCommand = 1,
  kNavStale = 2,
  kOverrun = 3,
  kDeadlineMiss = 4,
  kWatchdog = 5,
  kNoPolicy = 6,
  kGuidanceFault = 7,
  kJointBus = 8,  ///< a joint drive lost / in EMCY / not operational, or bus-off
  kRta = 9,       ///< run-time assurance: neither the policy nor DLS stays in the envelope
};

/// The guidance job's joint-rate command (rad/s, not yet clipped: the
/// control task's integrator clips). Control uses it only within its episode.
struct RateCommand {
  std::uint32_t episode = 0;
  std::uint32_t tick = 0;   ///< episode tick of the guidance release it answers
  std::uint32_t valid = 0;  ///< 0: no command yet (the arm holds)
  std::array<double, 7> qmdot{};
};

/// The control job's command output of one tick.
struct ActuatorFrame {
  std::uint32_t episode = 0;
  std::uint32_t tick = 0;
  std::uint32_t valid = 0;       ///< 0: no command (stale nav): send nothing
  std::array<double, 13> tau{};  ///< [n0 (B), f0 (I), taum], saturated
};

/// Control state for telemetry, every tick.
struct ControlStatus {
  std::uint32_t episode = 0;
  std::uint32_t episodeTick = 0;
  std::uint32_t navAge = 0;         ///< ticks since the last fresh nav sample
  std::uint32_t navStaleTicks = 0;  ///< ticks run on stale nav, since boot
  std::uint8_t holdRequest = 0;     ///< HoldReason of the HOLD control caused, while it lasts
  std::uint32_t satBaseTorque = 0, satBaseForce = 0, satJointTorque = 0, satComponents = 0;
};

/// The run-time assurance guard's essentials of one agent step
/// (gnc::RtaReport, fsw/gnc/rta_config.hpp), for telemetry: the mode, the
/// checks the policy's command fired and their margins, the switch counts
/// of the episode. All 0 when the guard is not in the loop (rta_enabled 0,
/// or DLS guidance).
struct RtaStatus {
  std::uint8_t enabled = 0;  ///< 1: the guard flies the policy
  std::uint8_t mode = 0;     ///< gnc::RtaMode: 0 primary, 1 recovery, 2 hold
  std::uint32_t fired = 0;   ///< gnc::RtaCheck bits of the policy's command
  std::uint32_t toRecovery = 0, toPrimary = 0, toHold = 0;  ///< switches this episode
  std::uint32_t pair = 0;  ///< the clearance monitor's closest pair (policy's command)
  /// Margins of the policy's command (gnc::RtaMargins; positive: inside):
  /// m, sigma_min (mixed units), rad, rad/s (-inf: a non-finite command).
  double clearance = 0.0, sigma = 0.0, joint = 0.0, rate = 0.0;
};

/// Guidance state for telemetry, every agent step: the score of the state
/// at the release (the end of the previous step) and the policy in use.
struct GuidanceStatus {
  std::uint32_t episode = 0;
  std::uint32_t guidanceFaults = 0;
  std::uint32_t imageVersion = 0;
  std::uint32_t imageSwitchTick = 0xFFFFFFFFu;  ///< episode tick of the last swap
  std::uint8_t holdRequest = 0;                 ///< HoldReason of the HOLD guidance caused, while it lasts
  std::uint8_t inside = 0;
  std::uint8_t guidance = 0;  ///< 0 dls, 1 policy
  double rAx = 0.0, rTx = 0.0, theta = 0.0, sigmaMin = 0.0;
  double firstEntry = -1.0, longestInside = 0.0, totalInside = 0.0;
  RtaStatus rta;  ///< the run-time assurance guard's last step (all 0 when it is off)
};

/// The robot state of a frame into `x` (qm and u sized 7 and 13; no heap).
void readState(const NavFrame& n, gnc::RobotState& x) noexcept;
/// The desired EE state of a frame.
gnc::EeState readDesired(const NavFrame& n) noexcept;
/// The target's attitude q_IT and body rate (in T) of a frame.
model::TargetState readTarget(const NavFrame& n) noexcept;
/// A frame's state part from a robot state, desired EE state and target
/// state (the in-process plant's nav input; seq, episode, tick and flags
/// untouched).
void writeState(const gnc::RobotState& x, const gnc::EeState& desired,
                const model::TargetState& target, NavFrame& n) noexcept;

}  // namespace syncarm::app
