// JointBus over the CANopen master.
#include "fsw/canopen/can_joint_bus.hpp"

#include <algorithm>
#include <chrono>

namespace syncarm::canopen {
namespace {

std::int64_t monotonicNs() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

io::IoStatus CanJointBus::start(std::uint32_t episode, std::uint32_t tick) noexcept {
  if (m_master.configure() != MasterStatus::kOk ||
      m_master.sendNmt(NmtCommand::kStart, 0) != MasterStatus::kOk) {
    return io::IoStatus::kDdsError;
  }
  m_sync = m_started ? m_sync + 1 : 0;
  m_started = true;
  m_episode = episode;
  m_tick = tick;
  m_open = true;
  return m_master.sendSync(m_sync) == MasterStatus::kOk ? io::IoStatus::kOk
                                                        : io::IoStatus::kDdsError;
}

io::IoStatus CanJointBus::sendTorques(const io::JointCommand& cmd) noexcept {
  const MasterStatus t = m_master.sendTorques(cmd.tau, kCwEnable);
  if (t == MasterStatus::kBadArgument) {
    // Non-finite torques never reach the drives; zero torque keeps the lockstep going.
    const std::array<double, kNodes> zero{};
    (void)m_master.sendTorques(zero, kCwEnable);  // a failure shows in the SYNC below
  }
  m_episode = cmd.episode;
  m_tick = cmd.tick + 1;
  m_open = !cmd.last;
  m_started = true;
  const MasterStatus s = m_master.sendSync(++m_sync);
  return (s == MasterStatus::kOk && t != MasterStatus::kPortError && t != MasterStatus::kBusOff)
             ? io::IoStatus::kOk
             : io::IoStatus::kDdsError;
}

io::IoStatus CanJointBus::pollStates(io::JointMeasurement& out) noexcept {
  if (!m_open) {
    return io::IoStatus::kTimeout;  // nothing new until the next SYNC
  }
  const std::int64_t now = monotonicNs();
  if (!m_collecting) {
    m_master.beginCollect();
    m_collecting = true;
    m_lastHeardNs = now;
    m_rxAtLastHeard = m_master.counters().rxFrames;
  }
  const bool portFailed = m_master.gather(std::min(kSliceUs, m_waitUs)) == MasterStatus::kPortError;
  const std::int64_t after = monotonicNs();
  if (m_master.counters().rxFrames != m_rxAtLastHeard) {
    m_rxAtLastHeard = m_master.counters().rxFrames;
    m_lastHeardNs = after;
  }
  // The window ends when every drive answered or the bus was quiet for the
  // whole wait (collect()'s rule, in slices).
  const bool closed = m_master.answeredAll() || after - m_lastHeardNs >= m_waitUs * 1000;
  if (!portFailed && !closed) {
    return io::IoStatus::kTimeout;
  }
  m_open = false;
  m_collecting = false;
  if (portFailed) {
    return io::IoStatus::kDdsError;
  }
  (void)m_master.endCollect();  // its verdict shows in faulted() and the missing bits
  io::JointMeasurement m;
  m.episode = m_episode;
  m.tick = m_tick;
  for (std::size_t i = 0; i < kNodes; ++i) {
    const JointSample& j = m_master.joint(i);
    if (!j.fresh) {
      m.missing |= 1U << i;
    }
    m.qm[i] = j.position;
    m.qmdot[i] = j.velocity;
  }
  out = m;
  return io::IoStatus::kOk;
}

std::uint8_t CanJointBus::faultBits() const noexcept {
  std::uint8_t bits = (m_master.busOff() || m_master.busSilent()) ? 0x80 : 0;
  for (std::uint8_t n = 1; n <= kNodes; ++n) {
    if (m_master.health(n).faults != 0) bits |= static_cast<std::uint8_t>(1U << (n - 1));
  }
  return bits;
}

std::uint32_t CanJointBus::rejected() const noexcept {
  const MasterCounters& c = m_master.counters();
  return static_cast<std::uint32_t>(c.unknownCob + c.wrongDlc + c.badValue + c.malformed +
                                    c.unsupported);
}

}  // namespace syncarm::canopen
