#include "fsw/app/nav_input.hpp"

#include <cmath>
#include <cstring>

#include "fsw/io/io_events.hpp"

namespace syncarm::app {

namespace ev = io::events;

namespace {

double norm2(const double* v) noexcept { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; }

bool within(const double* v, double bound) noexcept { return norm2(v) <= bound * bound; }

// |q|^2 within 1 +- kNavUnitTolerance.
bool unitQuaternion(const double* q) noexcept {
  const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return n2 >= 1.0 - kNavUnitTolerance && n2 <= 1.0 + kNavUnitTolerance;
}

// Row-major R: R R^T = I within kNavUnitTolerance per element, det R > 0.
bool isRotation(const double* r) noexcept {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double dot =
          r[3 * i] * r[3 * j] + r[3 * i + 1] * r[3 * j + 1] + r[3 * i + 2] * r[3 * j + 2];
      const double want = i == j ? 1.0 : 0.0;
      if (!(std::fabs(dot - want) <= kNavUnitTolerance)) return false;
    }
  }
  const double det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
                     r[2] * (r[3] * r[7] - r[4] * r[6]);
  return det > 0.0;
}

}  // namespace

int checkNavState(const syncarm_msg_NavState& s, std::uint32_t runId) noexcept {
  if (s.run_id != runId) return ev::kWrongRun;
  if (!io::allFinite(s.r0, 3) || !io::allFinite(s.q0, 4) || !io::allFinite(s.w0, 3) ||
      !io::allFinite(s.r0dot, 3) || !io::allFinite(s.ee_R, 9) || !io::allFinite(s.ee_p, 3) ||
      !io::allFinite(s.ee_w, 3) || !io::allFinite(s.ee_v, 3) || !io::allFinite(s.target_q, 4) ||
      !io::allFinite(s.target_w, 3)) {
    return ev::kNonFinite;
  }
  if (!within(s.r0, kNavMaxPosition) || !within(s.ee_p, kNavMaxPosition) ||
      !within(s.w0, kNavMaxRate) || !within(s.ee_w, kNavMaxRate) ||
      !within(s.r0dot, kNavMaxSpeed) || !within(s.ee_v, kNavMaxSpeed) ||
      !within(s.target_w, kNavMaxRate)) {
    return ev::kOutOfRange;
  }
  if (!unitQuaternion(s.q0) || !unitQuaternion(s.target_q)) return ev::kBadQuaternion;
  return isRotation(s.ee_R) ? 0 : ev::kBadRotation;
}

int checkNavOrder(std::uint32_t episode, std::uint32_t tick, bool haveLast,
                  std::uint32_t lastEpisode, std::uint32_t lastTick) noexcept {
  const bool older = haveLast && episode == lastEpisode && tick != 0 && tick < lastTick;
  return older ? ev::kTickBackwards : 0;
}

io::JointRange jointRangeOf(const model::RobotModel& m) noexcept {
  io::JointRange r;
  for (int i = 0; i < 7 && i < m.n; ++i) {
    const model::JointLimits& l = m.limits[static_cast<std::size_t>(i + 1)];  // body i+1: joint i+1
    const auto j = static_cast<std::size_t>(i);
    if (l.lower < l.upper) {  // URDF: lower = upper (0, 0) means no position limit
      r.lower[j] = l.lower;
      r.upper[j] = l.upper;
    }
    if (l.velocity > 0.0) r.rate[j] = l.velocity;
  }
  return r;
}

io::IoStatus NavInput::prepare(io::DdsDomain& d, const io::Topics& t, std::uint32_t runId,
                               io::JointBus& bus) noexcept {
  m_bus = &bus;
  m_runId = runId;
  return m_reader.prepare(d, t.nav, io::QosProfile::kStream, true);
}

bool NavInput::accept(const syncarm_msg_NavState& s) noexcept {
  int reason = checkNavState(s, m_runId);
  if (reason == 0) {
    reason = checkNavOrder(s.episode, s.tick, m_haveAccepted, m_acceptedEpisode, m_acceptedTick);
  }
  if (reason != 0) {
    ++m_navRejected;
    m_events.report(ev::kSampleRejected, exec::Severity::kWarningLo, ev::kTopicNav, reason);
    return false;
  }
  m_nav = s;
  m_haveNav = true;
  m_haveAccepted = true;
  m_acceptedEpisode = s.episode;
  m_acceptedTick = s.tick;
  return true;
}

void NavInput::poll() noexcept {
  (void)m_reader.take([&](const syncarm_msg_NavState& s) { (void)accept(s); });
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
  std::memcpy(f.targetQ.data(), m_nav.target_q, sizeof(m_nav.target_q));
  std::memcpy(f.targetW.data(), m_nav.target_w, sizeof(m_nav.target_w));
  f.qm = m_joint.qm;
  f.qmdot = m_joint.qmdot;
  f.jointMissing = m_joint.missing;
  if (m_joint.missing != 0) ++m_jointMissingTicks;
  markJointBus(f);
}

void NavInput::markJointBus(NavFrame& f) noexcept {
  f.jointFault = m_bus->faulted() ? 1U : 0U;
  if (f.jointFault != 0 && !m_busFaultReported) {
    m_events.report(ev::kJointBusFault, exec::Severity::kWarningHi,
                    static_cast<std::int32_t>(m_joint.missing), static_cast<std::int32_t>(f.tick));
  }
  m_busFaultReported = f.jointFault != 0;
  const bool silent = m_bus->busSilent();  // the whole bus, not one drive: its own event
  if (silent && !m_busSilentReported) {
    m_events.report(ev::kJointBusSilent, exec::Severity::kWarningHi,
                    static_cast<std::int32_t>(m_bus->faultBits()), static_cast<std::int32_t>(f.tick));
  }
  m_busSilentReported = silent;
}

}  // namespace syncarm::app
