#pragma once
// fsw/io's JointBus over the CANopen master (SPEC §8): the FSW side of the
// CAN joint path. One SYNC per tick: sendTorques() sends the tick's RPDO1s
// and the SYNC that closes it; pollStates() collects the TPDO1s answering
// the last SYNC once (a second collect in the same tick would count the
// same silence twice) and stamps them with the (episode, tick) that SYNC
// opened. A tick whose collection window closed with joints missing is still
// delivered (their last values, `missing` bits set): the bus keeps cycling,
// so the master can count the silence and faulted() rises in 2 ticks.
// faulted() is the master's HOLD condition (node lost, heartbeat lost, EMCY,
// bus-off, bus silent). No heap, no exceptions. Timing: docs/icd/can.md §Timing.

#include <cstdint>

#include "fsw/canopen/master.hpp"
#include "fsw/io/joint_bus.hpp"

namespace syncarm::canopen {

class CanJointBus final : public io::JointBus {
 public:
  /// `tpdoWaitUs`: the most pollStates() waits for each missing TPDO1.
  CanJointBus(Master& master, std::int64_t tpdoWaitUs) noexcept
      : m_master(master), m_waitUs(tpdoWaitUs) {}

  /// Configures the master, starts every node (NMT) and sends the SYNC
  /// opening `tick` of `episode`. The SYNC counter runs on across episodes
  /// (the heartbeat consumer counts SYNCs). Returns kOk, or kDdsError when
  /// the bus refused (port error or bus-off; the joint bus has no other
  /// transport error code): see master().portStatus() and faulted().
  io::IoStatus start(std::uint32_t episode, std::uint32_t tick = 0) noexcept;
  io::IoStatus beginEpisode(std::uint32_t episode, std::uint32_t tick) noexcept override {
    return start(episode, tick);
  }

  /// RPDO1s with cmd.tau (control word "enable operation"), then the SYNC
  /// closing tick cmd.tick (it opens cmd.tick + 1; after an episode's last
  /// tick it opens nothing: no answer is collected). Returns kOk, kDdsError (as above).
  io::IoStatus sendTorques(const io::JointCommand& cmd) noexcept override;
  /// The tick's SYNC is on the bus already; the drives answer only SYNCs.
  io::IoStatus resendTorques(const io::JointCommand&) noexcept override {
    return io::IoStatus::kOk;
  }

  /// Once per SYNC: the TPDO1s answering it, `out` stamped with the
  /// (episode, tick) it opened, kOk; joints that stayed silent through the
  /// window (no frame for `tpdoWaitUs`) keep their last value with their
  /// `missing` bit set. Each call waits at most kSliceUs: kTimeout while the
  /// window is open (the caller keeps serving the sim's resends meanwhile:
  /// a lost BaseWrench must not cost the tick's joints), or when there is
  /// nothing new (already delivered, or no SYNC open); kDdsError for a port failure.
  io::IoStatus pollStates(io::JointMeasurement& out) noexcept override;
  /// A SYNC's answer is being collected: poll again soon (within kSliceUs).
  [[nodiscard]] bool awaitingStates() const noexcept override { return m_open; }
  /// The longest one pollStates() call waits on the port.
  static constexpr std::int64_t kSliceUs = 2'000;

  /// Frames from outside refused (unknown COB-ID, wrong DLC, bad value,
  /// malformed, CAN FD skipped).
  std::uint32_t rejected() const noexcept override;

  /// True while the master reports a fault: the FSW goes HOLD.
  [[nodiscard]] bool faulted() const noexcept override { return m_master.faulted(); }
  /// Bit i: drive i+1 in fault; bit 7: the bus is off or silent.
  [[nodiscard]] std::uint8_t faultBits() const noexcept override;
  [[nodiscard]] bool busSilent() const noexcept override { return m_master.busSilent(); }
  [[nodiscard]] const Master& master() const noexcept { return m_master; }

 private:
  Master& m_master;
  std::int64_t m_waitUs;
  std::uint64_t m_sync = 0;     ///< tick of the last SYNC on the bus (master's count)
  bool m_started = false;       ///< a SYNC was ever sent
  std::uint32_t m_episode = 0;  ///< stamp of the tick the last SYNC opened
  std::uint32_t m_tick = 0;
  bool m_open = false;  ///< the last SYNC expects an answer not yet delivered
  bool m_collecting = false;        ///< beginCollect() done for the open SYNC
  std::int64_t m_lastHeardNs = 0;   ///< monotonic time of the window's last frame (or its start)
  std::uint64_t m_rxAtLastHeard = 0;
};

}  // namespace syncarm::canopen
