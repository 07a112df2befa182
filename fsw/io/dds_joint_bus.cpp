#include "fsw/io/dds_joint_bus.hpp"

#include <cstring>

namespace syncarm::io {

IoStatus DdsJointBus::prepare(DdsDomain& d, const Topics& t, std::uint32_t runId) noexcept {
  m_domain = &d;
  m_runId = runId;
  if (const IoStatus s = m_reader.prepare(d, t.joint, QosProfile::kStream, true);
      s != IoStatus::kOk) {
    return s;
  }
  return m_writer.prepare(d, t.torques, QosProfile::kStream);
}

IoStatus DdsJointBus::sendTorques(const JointCommand& cmd) noexcept {
  m_out.run_id = m_runId;
  m_out.episode = cmd.episode;
  m_out.tick = cmd.tick;
  std::memcpy(m_out.tau, cmd.tau.data(), sizeof(m_out.tau));
  return m_writer.write(m_out);
}

IoStatus DdsJointBus::pollStates(JointMeasurement& out) noexcept {
  bool got = false;
  const int n = m_reader.take([&](const syncarm_msg_JointState& s) {
    int reason = 0;
    if (s.run_id != m_runId)
      reason = events::kWrongRun;
    else if (!allFinite(s.qm, 7) || !allFinite(s.qmdot, 7))
      reason = events::kNonFinite;
    if (reason != 0) {
      ++m_rejected;
      if (m_domain->events() != nullptr) {
        m_domain->events()->report(events::kSampleRejected, exec::Severity::kWarningLo,
                                   events::kTopicJoint, reason);
      }
      return;
    }
    out.episode = s.episode;
    out.tick = s.tick;
    out.flags = s.flags;
    out.missing = 0;
    std::memcpy(out.qm.data(), s.qm, sizeof(s.qm));
    std::memcpy(out.qmdot.data(), s.qmdot, sizeof(s.qmdot));
    got = true;
  });
  if (n < 0) return IoStatus::kDdsError;
  return got ? IoStatus::kOk : IoStatus::kTimeout;
}

}  // namespace syncarm::io
