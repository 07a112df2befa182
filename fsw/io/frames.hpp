#pragma once
// Port payloads of the flight app (trivially copyable, plain arrays: LET
// ports memcpy them). The DDS adapters convert samples to and from these at
// the edge; the GNC task never sees a DDS type.
#include <array>
#include <cstdint>

namespace syncarm::io {

/// The sensor data of one tick (nav state + joint states), written by the
/// ingress adapter before release(k) (an external input of the executive).
struct NavFrame {
  std::uint64_t seq = 0;      ///< fresh samples received since boot (0: none yet)
  std::uint32_t episode = 0;  ///< sim episode counter
  std::uint32_t tick = 0;     ///< tick within the episode
  std::uint32_t flags = 0;    ///< NavState.flags
  std::array<double, 3> r0{}, w0{}, r0dot{};
  std::array<double, 4> q0{1.0, 0.0, 0.0, 0.0};  ///< [w, x, y, z]
  std::array<double, 7> qm{}, qmdot{};
  std::uint32_t jointMissing = 0;  ///< bit i: joint i did not answer this tick (last value kept)
  std::uint32_t jointFault = 0;    ///< 1: the joint bus reports a drive or bus fault
  std::array<double, 9> eeR{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< desired R_I,EE*, row-major
  std::array<double, 3> eeP{}, eeW{}, eeV{};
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
};

/// The control group's command output for one tick.
struct ActuatorFrame {
  std::uint32_t episode = 0;
  std::uint32_t tick = 0;
  std::uint32_t valid = 0;       ///< 0: no command (stale nav): send nothing
  std::array<double, 13> tau{};  ///< [n0 (B), f0 (I), taum], saturated
};

/// GNC state for telemetry, written by the control group every tick.
struct GncStatus {
  std::uint32_t episode = 0;
  std::uint32_t episodeTick = 0;
  std::uint32_t navAge = 0;         ///< ticks since the last fresh nav sample
  std::uint32_t navStaleTicks = 0;  ///< ticks run on stale nav, since boot
  std::uint32_t guidanceFaults = 0;
  std::uint32_t imageVersion = 0;
  std::uint32_t imageSwitchTick = 0xFFFFFFFFu;
  std::uint8_t holdRequest = 0;  ///< HoldReason of the last HOLD this task asked for
  std::uint8_t inside = 0;
  std::uint8_t guidance = 0;  ///< 0 dls, 1 policy
  std::uint8_t pad = 0;
  double rAx = 0.0, rTx = 0.0, theta = 0.0, sigmaMin = 0.0;
  double firstEntry = -1.0, longestInside = 0.0, totalInside = 0.0;
  std::uint32_t satBaseTorque = 0, satBaseForce = 0, satJointTorque = 0, satComponents = 0;
};

}  // namespace syncarm::io
