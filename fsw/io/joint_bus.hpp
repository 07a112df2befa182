#pragma once
// The joint bus (SPEC §8): how the FSW talks to the seven joint drives.
// Torque set-points out, joint measurements in, one exchange per tick. Two
// transports: DDS straight to the simulator (dds_joint_bus.hpp) and CANopen
// over SocketCAN / CAN-over-UDP to the drives (fsw/canopen/can_joint_bus.hpp).
#include <array>
#include <cstdint>

#include "fsw/io/io_status.hpp"

namespace syncarm::io {

/// Joint measurements of one tick (encoder positions and rates).
struct JointMeasurement {
  std::uint32_t episode = 0;
  std::uint32_t tick = 0;
  std::uint32_t flags = 0;        ///< bit 0: the episode's last tick (DDS only; CAN: 0)
  std::uint32_t missing = 0;      ///< bit i: joint i did not answer this tick (value kept)
  std::array<double, 7> qm{};     ///< rad
  std::array<double, 7> qmdot{};  ///< rad/s
};

/// Torque set-points of one tick.
struct JointCommand {
  std::uint32_t episode = 0;
  std::uint32_t tick = 0;       ///< the measurement tick it answers
  bool last = false;            ///< tick is the episode's last: no measurement follows
  std::array<double, 7> tau{};  ///< N m (already saturated)
};

class JointBus {
 public:
  /// A new episode's first measurement (episode, tick) is due: a bus that
  /// cycles on its own (CAN: NMT start + the SYNC opening `tick`) starts it.
  virtual IoStatus beginEpisode(std::uint32_t /*episode*/, std::uint32_t /*tick*/) noexcept {
    return IoStatus::kOk;
  }
  /// Sends one tick's set-points. Returns kOk or kDdsError / a transport error.
  virtual IoStatus sendTorques(const JointCommand& cmd) noexcept = 0;
  /// The peer asked for tick `cmd.tick` again (our reply was lost). DDS sends
  /// it again; a SYNC-driven bus must not (a second SYNC is a new tick).
  virtual IoStatus resendTorques(const JointCommand& cmd) noexcept { return sendTorques(cmd); }
  /// Newest valid measurement received since the last call, into `out`.
  /// Returns kOk (out filled), kTimeout (nothing new), or a transport error.
  /// Invalid measurements are dropped, counted and reported.
  virtual IoStatus pollStates(JointMeasurement& out) noexcept = 0;
  /// Measurements dropped as invalid since boot.
  virtual std::uint32_t rejected() const noexcept = 0;
  /// True while the drives or the bus report a fault (the FSW holds).
  virtual bool faulted() const noexcept { return false; }
  /// Which: bit i drive i+1 in fault, bit 7 the bus is off or silent (telemetry joint_faults).
  virtual std::uint8_t faultBits() const noexcept { return 0; }
  /// True while the whole bus is silent (no drive heard; its own event).
  virtual bool busSilent() const noexcept { return false; }
  /// True while an answer is being collected that pollStates() will deliver
  /// soon: the caller polls again without a long wait (CAN: a SYNC is open).
  virtual bool awaitingStates() const noexcept { return false; }

 protected:
  ~JointBus() = default;
};

}  // namespace syncarm::io
