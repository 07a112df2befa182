#include "fsw/app/nav_input.hpp"

#include <cstring>

#include "fsw/io/io_events.hpp"

namespace syncarm::app {

namespace ev = io::events;

int checkNavState(const syncarm_msg_NavState& s, std::uint32_t runId) noexcept {
  if (s.run_id != runId) return ev::kWrongRun;
  if (!io::allFinite(s.r0, 3) || !io::allFinite(s.q0, 4) || !io::allFinite(s.w0, 3) ||
      !io::allFinite(s.r0dot, 3) || !io::allFinite(s.ee_R, 9) || !io::allFinite(s.ee_p, 3) ||
      !io::allFinite(s.ee_w, 3) || !io::allFinite(s.ee_v, 3)) {
    return ev::kNonFinite;
  }
  const double n2 = s.q0[0] * s.q0[0] + s.q0[1] * s.q0[1] + s.q0[2] * s.q0[2] + s.q0[3] * s.q0[3];
  return n2 < 0.98 || n2 > 1.02 ? ev::kBadQuaternion : 0;
}

io::IoStatus NavInput::prepare(io::DdsDomain& d, const io::Topics& t, std::uint32_t runId,
                               io::JointBus& bus) noexcept {
  m_bus = &bus;
  m_runId = runId;
  return m_reader.prepare(d, t.nav, io::QosProfile::kStream, true);
}

void NavInput::poll() noexcept {
  (void)m_reader.take([&](const syncarm_msg_NavState& s) {
    const int reason = checkNavState(s, m_runId);
    if (reason != 0) {
      ++m_navRejected;
      m_events.report(ev::kSampleRejected, exec::Severity::kWarningLo, ev::kTopicNav, reason);
      return;
    }
    m_nav = s;
    m_haveNav = true;
  });
  // A bus that cycles on its own (CAN) opens a new episode's first tick.
  if (m_haveNav && m_nav.episode != m_busEpisode) {
    m_busEpisode = m_nav.episode;
    (void)m_bus->beginEpisode(m_nav.episode, m_nav.tick);  // a failure shows as faulted()
  }
  io::JointMeasurement j;
  if (m_bus->pollStates(j) == io::IoStatus::kOk) {
    m_joint = j;
    m_haveJoint = true;
  }
}

bool NavInput::pairReady() const noexcept {
  return m_haveNav && m_haveJoint && m_nav.episode == m_joint.episode &&
         m_nav.tick == m_joint.tick;
}

bool NavInput::navIs(std::uint32_t episode, std::uint32_t tick) const noexcept {
  return m_haveNav && m_nav.episode == episode && m_nav.tick == tick;
}

void NavInput::consume(bool joint) noexcept {
  m_haveNav = false;
  if (joint) m_haveJoint = false;
}

void NavInput::fill(NavFrame& f) noexcept {
  f.episode = m_nav.episode;
  f.tick = m_nav.tick;
  f.flags = m_nav.flags & kNavLastTick;
  std::memcpy(f.r0.data(), m_nav.r0, sizeof(m_nav.r0));
  std::memcpy(f.q0.data(), m_nav.q0, sizeof(m_nav.q0));
  std::memcpy(f.w0.data(), m_nav.w0, sizeof(m_nav.w0));
  std::memcpy(f.r0dot.data(), m_nav.r0dot, sizeof(m_nav.r0dot));
  std::memcpy(f.eeR.data(), m_nav.ee_R, sizeof(m_nav.ee_R));
  std::memcpy(f.eeP.data(), m_nav.ee_p, sizeof(m_nav.ee_p));
  std::memcpy(f.eeW.data(), m_nav.ee_w, sizeof(m_nav.ee_w));
  std::memcpy(f.eeV.data(), m_nav.ee_v, sizeof(m_nav.ee_v));
  f.qm = m_joint.qm;
  f.qmdot = m_joint.qmdot;
  f.jointMissing = m_joint.missing;
  if (m_joint.missing != 0) ++m_jointMissingTicks;
  f.jointFault = m_bus->faulted() ? 1U : 0U;
  if (f.jointFault != 0 && !m_busFaultReported) {
    m_events.report(ev::kJointBusFault, exec::Severity::kWarningHi,
                    static_cast<std::int32_t>(m_joint.missing), static_cast<std::int32_t>(f.tick));
  }
  m_busFaultReported = f.jointFault != 0;
}

}  // namespace syncarm::app
