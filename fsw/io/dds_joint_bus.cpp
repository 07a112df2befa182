#include "fsw/io/dds_joint_bus.hpp"

#include <cmath>
#include <cstring>

namespace syncarm::io {

int checkJointState(const syncarm_msg_JointState& s, std::uint32_t runId, const JointRange& range,
                    std::uint32_t& badJoints) noexcept {
  badJoints = 0;
  if (s.run_id != runId) return events::kWrongRun;
  int reason = 0;
  for (std::size_t i = 0; i < 7; ++i) {
    const double q = s.qm[i], qd = s.qmdot[i];
    if (!std::isfinite(q) || !std::isfinite(qd)) {
      reason = events::kNonFinite;
    } else if (q < range.lower[i] || q > range.upper[i] || std::fabs(qd) > range.rate[i]) {
      if (reason == 0) reason = events::kOutOfRange;
    } else {
      continue;
    }
    badJoints |= 1U << i;
  }
  return reason;
}

IoStatus DdsJointBus::prepare(DdsDomain& d, const Topics& t, std::uint32_t runId) noexcept {
  if (d.events() != nullptr) m_events = d.events();
  m_runId = runId;
  if (const IoStatus s = m_reader.prepare(d, t.joint, QosProfile::kStream, true);
      s != IoStatus::kOk) {
    return s;
  }
  m_out.run_id = runId;
  return m_writer.prepare(d, t.torques, QosProfile::kStream, m_out);
}

IoStatus DdsJointBus::sendTorques(const JointCommand& cmd) noexcept {
  m_out.run_id = m_runId;
  m_out.episode = cmd.episode;
  m_out.tick = cmd.tick;
  std::memcpy(m_out.tau, cmd.tau.data(), sizeof(m_out.tau));
  return m_writer.write(m_out);
}

bool DdsJointBus::accept(const syncarm_msg_JointState& s, JointMeasurement& out) noexcept {
  std::uint32_t bad = 0;
  const int reason = checkJointState(s, m_runId, m_range, bad);
  if (reason != 0) {
    ++m_rejected;
    if (m_events != nullptr) {
      m_events->report(events::kSampleRejected, exec::Severity::kWarningLo, events::kTopicJoint,
                       reason);
    }
    if (reason == events::kWrongRun || m_onBad == BadSample::kDrop) return false;
  }
  for (std::size_t i = 0; i < 7; ++i) {
    if ((bad & (1U << i)) != 0) continue;  // keeps its last good value
    m_lastQm[i] = s.qm[i];
    m_lastQmdot[i] = s.qmdot[i];
  }
  m_badJoints = static_cast<std::uint8_t>(bad);
  out.episode = s.episode;
  out.tick = s.tick;
  out.flags = s.flags;
  out.missing = bad;
  out.qm = m_lastQm;
  out.qmdot = m_lastQmdot;
  return true;
}

IoStatus DdsJointBus::pollStates(JointMeasurement& out) noexcept {
  bool got = false;
  const int n =
      m_reader.take([&](const syncarm_msg_JointState& s) { got = accept(s, out) || got; });
  if (n < 0) return IoStatus::kDdsError;
  return got ? IoStatus::kOk : IoStatus::kTimeout;
}

}  // namespace syncarm::io
