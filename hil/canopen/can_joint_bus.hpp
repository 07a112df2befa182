#pragma once
// fsw/io's JointBus over the CANopen master (SPEC §8): the FSW side of the
// CAN joint path. One SYNC per tick: sendTorques() sends the tick's RPDO1s
// and the SYNC that closes it; pollStates() collects the TPDO1s answering
// the last SYNC once (a second collect in the same tick would count the
// same silence twice) and stamps them with the (episode, tick) that SYNC
// opened. faulted() is the master's HOLD condition (node lost, heartbeat
// lost, EMCY, bus-off). No heap, no exceptions.
//
// Not yet wired into syncarm-fsw (FlightApp holds a DdsJointBus); see
// hil/bridge/README.md for what the SIL-over-CAN integration still needs.

#include <cstdint>

#include "fsw/io/joint_bus.hpp"
#include "hil/canopen/master.hpp"

namespace syncarm::hil::canopen {

class CanJointBus final : public io::JointBus {
 public:
  /// `tpdoWaitUs`: the most pollStates() waits for each missing TPDO1.
  CanJointBus(Master& master, std::int64_t tpdoWaitUs) noexcept
      : m_master(master), m_waitUs(tpdoWaitUs) {}

  /// Configures the master, starts every node (NMT) and sends SYNC(0),
  /// opening tick 0 of `episode`. Returns kOk, or kDdsError when the bus
  /// refused (port error or bus-off; the joint bus has no other transport
  /// error code): see master().portStatus() and faulted().
  io::IoStatus start(std::uint32_t episode) noexcept;

  /// RPDO1s with cmd.tau (control word "enable operation"), then the SYNC
  /// opening tick cmd.tick + 1 of cmd.episode. Returns kOk, kDdsError (as above).
  io::IoStatus sendTorques(const io::JointCommand& cmd) noexcept override;

  /// When all seven TPDO1s answering the last SYNC are in: `out` stamped with
  /// the (episode, tick) it opened, kOk. Otherwise kTimeout (and, on a later
  /// call in the same tick, kTimeout without waiting again). kDdsError for a
  /// port failure.
  io::IoStatus pollStates(io::JointMeasurement& out) noexcept override;

  /// Frames from outside refused (unknown COB-ID, wrong DLC, bad value, malformed).
  std::uint32_t rejected() const noexcept override;

  /// True while the master reports a fault: the FSW goes HOLD.
  [[nodiscard]] bool faulted() const noexcept { return m_master.faulted(); }
  [[nodiscard]] const Master& master() const noexcept { return m_master; }

 private:
  Master& m_master;
  std::int64_t m_waitUs;
  std::uint64_t m_sync = 0;     ///< tick of the last SYNC on the bus (master's count)
  std::uint32_t m_episode = 0;  ///< stamp of the tick the last SYNC opened
  std::uint32_t m_tick = 0;
  bool m_collected = false;  ///< collect() already ran for the last SYNC
  bool m_delivered = false;  ///< its measurement was handed out
};

}  // namespace syncarm::hil::canopen
