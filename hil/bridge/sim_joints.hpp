#pragma once
// The drives' joints in the SIL: the simulator over DDS (JointState in,
// JointTorques out, through fsw/io's DdsJointBus, whose roles are exactly
// these). Lockstep (docs/icd/can.md §Timing): at SYNC(k+1) the torque
// latched from RPDO1 is published as JointTorques(k), then the drives wait
// for JointState(k+1) and answer with it; at a tick-opening SYNC with no
// torque due (an episode's first) they only wait. After an episode's last
// tick (JointState.flags bit 0) no state follows: that SYNC gets no answer.
// A resend of the tick answered last (the sim lost our torques) is answered
// again with the same torques, in step() and in pump() between SYNCs.

#include <cstdint>

#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/joint_bus.hpp"
#include "hil/bridge/drive_set.hpp"

namespace syncarm::hil::bridge {

struct SimJointsCounters {
  std::uint64_t states = 0;      ///< JointStates handed to the drives
  std::uint64_t published = 0;   ///< JointTorques published (first sends)
  std::uint64_t republished = 0;  ///< answers to the sim's resends
  std::uint64_t timeouts = 0;    ///< SYNCs left unanswered: no state within the wait
  std::uint64_t episodes = 0;    ///< last ticks seen
};

class SimJoints final : public JointIo {
 public:
  /// `sim`: a DdsJointBus prepared on `dds` (its reader attached to the
  /// domain's waitset). `stateWaitNs`: the most one SYNC waits for the state.
  SimJoints(io::DdsDomain& dds, io::JointBus& sim, std::int64_t stateWaitNs) noexcept
      : m_dds(dds), m_sim(sim), m_waitNs(stateWaitNs) {}

  bool step(std::span<const double> tau, std::span<double> q,
            std::span<double> qd) noexcept override;

  /// Between SYNCs: takes what the sim sent; answers a resend, keeps a new state.
  void pump() noexcept;

  /// The state handed to the drives last (valid once counters().states > 0).
  [[nodiscard]] const io::JointMeasurement& last() const noexcept { return m_last; }
  [[nodiscard]] const SimJointsCounters& counters() const noexcept { return m_counters; }

 private:
  /// One take: true when a state newer than the last is now in m_next.
  bool take() noexcept;

  io::DdsDomain& m_dds;
  io::JointBus& m_sim;
  std::int64_t m_waitNs;
  io::JointMeasurement m_last{};  ///< handed out last
  io::JointMeasurement m_next{};  ///< received, not yet handed out (m_haveNext)
  bool m_haveLast = false, m_haveNext = false;
  bool m_torqueDue = false;  ///< m_last's torques not yet published
  io::JointCommand m_cmd{};  ///< published last (m_havePublished)
  bool m_havePublished = false;
  SimJointsCounters m_counters;
};

}  // namespace syncarm::hil::bridge
