#pragma once
// Payloads of the mission's LET ports (trivially copyable, fixed size, SI,
// SPEC §2 conventions) and their conversions to the GNC types.
//   sim -> fsw  NavSample      every tick (external input, lockstep)
//   guidance -> control  RateCommand  every 0.3 s (LET: seen at the next guidance release)
//   control -> sim  TorqueCommand  every tick (lockstep egress)

#include <cstdint>

#include "fsw/gnc/controller.hpp"
#include "fsw/gnc/ee_state.hpp"
#include "fsw/gnc/gnc_config.hpp"

namespace syncarm::app {

inline constexpr int kDof = 6 + gnc::kArmJoints;  ///< 13 generalized velocities

/// Navigation state of one tick: the robot's measured state and the desired EE state.
struct NavSample {
  double r0[3];                ///< m, base CoM in I
  double q0[4];                ///< q_IB, scalar first [w, x, y, z]
  double qm[gnc::kArmJoints];  ///< rad
  double u[kDof];              ///< [w0 (B), r0dot (I), qmdot]
  double desR[9];              ///< desired R_I,EE, row-major
  double desP[3];              ///< m, desired EE origin in I
  double desW[3];              ///< rad/s, in I
  double desV[3];              ///< m/s, in I
};

/// Joint-rate command of one agent step, rad/s (not yet clipped).
struct RateCommand {
  double qmdot[gnc::kArmJoints];
  double valid;  ///< 1 once guidance produced a command, 0 for the initial value
};

/// Generalized force for the plant, [n0 (B), f0 (I), taum], N m / N.
struct TorqueCommand {
  double tau[kDof];
};

/// Packs a robot state and a desired EE state. Any thread.
NavSample toNav(const gnc::RobotState& x, const gnc::EeState& desired) noexcept;
/// Unpacks the robot state into `x` (qm and u resized to 7 and 13). Any thread.
void fromNav(const NavSample& n, gnc::RobotState& x) noexcept;
/// Unpacks the desired EE state. Any thread.
gnc::EeState desiredFromNav(const NavSample& n) noexcept;

}  // namespace syncarm::app
