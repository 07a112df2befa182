#pragma once
// The joint bus (SPEC §8): how the FSW talks to the seven joint drives.
// Torque set-points out, joint measurements in, one exchange per tick. The
// first transport is DDS straight to the simulator (dds_joint_bus.hpp); the
// CAN issue puts CANopen (SocketCAN / CAN-over-UDP) behind this interface.
#include <array>
#include <cstdint>

#include "fsw/io/io_status.hpp"

namespace syncarm::io {

/// Joint measurements of one tick (encoder positions and rates).
struct JointMeasurement {
  std::uint32_t episode = 0;
  std::uint32_t tick = 0;
  std::array<double, 7> qm{};     ///< rad
  std::array<double, 7> qmdot{};  ///< rad/s
};

/// Torque set-points of one tick.
struct JointCommand {
  std::uint32_t episode = 0;
  std::uint32_t tick = 0;       ///< the measurement tick it answers
  std::array<double, 7> tau{};  ///< N m (already saturated)
};

class JointBus {
 public:
  /// Sends one tick's set-points. Returns kOk or kDdsError / a transport error.
  virtual IoStatus sendTorques(const JointCommand& cmd) noexcept = 0;
  /// Newest valid measurement received since the last call, into `out`.
  /// Returns kOk (out filled), kTimeout (nothing new), or a transport error.
  /// Invalid measurements are dropped, counted and reported.
  virtual IoStatus pollStates(JointMeasurement& out) noexcept = 0;
  /// Measurements dropped as invalid since boot.
  virtual std::uint32_t rejected() const noexcept = 0;

 protected:
  ~JointBus() = default;
};

}  // namespace syncarm::io
