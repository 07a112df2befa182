// The drives' joints over DDS to the simulator (lockstep).
#include "hil/bridge/sim_joints.hpp"

#include "fsw/exec/rt_thread.hpp"

namespace syncarm::hil::bridge {
namespace {
bool sameTick(const io::JointMeasurement& a, std::uint32_t episode, std::uint32_t tick) {
  return a.episode == episode && a.tick == tick;
}
}  // namespace

bool SimJoints::take() noexcept {
  io::JointMeasurement m;
  if (m_sim.pollStates(m) != io::IoStatus::kOk) {
    return m_haveNext;
  }
  if (m_havePublished && sameTick(m, m_cmd.episode, m_cmd.tick)) {
    (void)m_sim.sendTorques(m_cmd);  // the sim resent the tick: our torques were lost
    ++m_counters.republished;
  } else if (!(m_haveLast && sameTick(m, m_last.episode, m_last.tick))) {
    m_next = m;
    m_haveNext = true;
  }
  return m_haveNext;
}

void SimJoints::pump() noexcept { (void)take(); }

bool SimJoints::step(std::span<const double> tau, std::span<double> q,
                     std::span<double> qd) noexcept {
  if (m_torqueDue) {
    m_cmd.episode = m_last.episode;
    m_cmd.tick = m_last.tick;
    for (std::size_t i = 0; i < co::kNodes; ++i) m_cmd.tau[i] = tau[i];
    (void)m_sim.sendTorques(m_cmd);  // a lost sample is recovered by the sim's resend
    m_havePublished = true;
    m_torqueDue = false;
    ++m_counters.published;
    if ((m_last.flags & 1U) != 0) {
      ++m_counters.episodes;
      return false;  // the episode's last tick: no state follows this SYNC
    }
  }
  const std::int64_t deadline = exec::monotonicNs() + m_waitNs;
  while (!take()) {
    const std::int64_t left = deadline - exec::monotonicNs();
    if (left <= 0 || m_dds.wait(left) == io::IoStatus::kDdsError) {
      ++m_counters.timeouts;
      return false;
    }
  }
  m_last = m_next;
  m_haveNext = false;
  m_haveLast = true;
  m_torqueDue = true;
  ++m_counters.states;
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    q[i] = m_last.qm[i];
    qd[i] = m_last.qmdot[i];
  }
  return true;
}

}  // namespace syncarm::hil::bridge
