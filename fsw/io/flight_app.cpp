#include "fsw/io/flight_app.hpp"

#include <cstdio>
#include <cstring>

#include "fsw/exec/rt_thread.hpp"

namespace syncarm::io {
namespace {

/// The SIL's rate-group table: the flight table's divisors, offsets,
/// priorities and budgets, with overruns counted and logged only (kLog). On a
/// shared ground host the execution times are not the flight computer's; a
/// HOLD on a host hiccup would make SIL results depend on the machine's load.
constexpr std::array<exec::RateGroupSpec, 4> kSilRateGroups{{
    {"control", 1, 0, 80, 2'000, exec::OverrunPolicy::kLog},
    {"guidance", 30, 0, 60, 20'000, exec::OverrunPolicy::kLog},
    {"health", 10, 3, 70, 1'000, exec::OverrunPolicy::kLog},
    {"telemetry", 100, 7, 50, 5'000, exec::OverrunPolicy::kLog},
}};
static_assert(exec::isValidTable(kSilRateGroups));

constexpr std::int64_t kJobWaitNs = 1'000'000'000;
constexpr std::int64_t kIdleWaitNs = 50'000'000;

}  // namespace

FlightApp::FlightApp() noexcept
    : m_clock(m_log),
      m_ex(m_log),
      m_tableEvents(m_log),
      m_guidance(m_tables),
      m_gnc(m_navPort, m_actPort, m_statusPort),
      m_tmTask(m_statusPort, m_ex.telemetryPort(), m_tmPort),
      m_tc(0, m_ex, m_tables, m_log) {}

int FlightApp::init(const FlightOptions& o) noexcept {
  m_o = o;
  if (o.jointBus != nullptr) m_bus = o.jointBus;
  m_tc.setRunId(o.runId);
  tables::TableService::Config tc{o.keys, o.storePath, &m_tableEvents};
  if (m_tables.configure(tc) != tables::TableStatus::kOk) {
    std::fprintf(stderr, "syncarm-fsw: table service: no trusted key or bad store path\n");
    return 2;
  }
  const tables::TableStatus boot = m_tables.boot();
  std::fprintf(stderr, "syncarm-fsw: boot image: %s (active version %u)\n", tables::toString(boot),
               m_tables.activeVersion());
  gnc::DlsParams dls = o.dls;
  dls.rateLimit = o.gnc.limits.jointRateCmd;
  if (m_guidance.dls.configure(*o.gnc.model, dls) != gnc::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: DLS guidance: bad model\n");
    return 2;
  }
  GncTaskConfig g = o.gnc;
  g.policy = o.policy;
  g.guidance = o.policy ? static_cast<gnc::GuidanceLaw*>(&m_guidance.policy) : &m_guidance.dls;
  g.tables = &m_tables;
  g.events = &m_log;
  if (m_gnc.configure(g) != gnc::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: GNC task: bad configuration\n");
    return 2;
  }
  const exec::ExecConfig ec{kSilRateGroups, exec::Threading::kSingle, false};
  bool ok = m_ex.configure(ec, m_clock) == exec::Status::kOk;
  ok = ok && m_ex.addExternalInput(m_navPort) == exec::Status::kOk;
  ok = ok && m_ex.addTask(exec::kControl, m_gnc) == exec::Status::kOk;
  ok = ok && m_ex.addInput(exec::kControl, m_gnc.navIn) == exec::Status::kOk;
  ok = ok && m_ex.addOutput(exec::kControl, m_actPort) == exec::Status::kOk;
  ok = ok && m_ex.addOutput(exec::kControl, m_statusPort) == exec::Status::kOk;
  ok = ok && m_ex.addTask(exec::kTelemetry, m_tmTask) == exec::Status::kOk;
  ok = ok && m_ex.addInput(exec::kTelemetry, m_tmTask.gncIn) == exec::Status::kOk;
  ok = ok && m_ex.addInput(exec::kTelemetry, m_tmTask.healthIn) == exec::Status::kOk;
  ok = ok && m_ex.addOutput(exec::kTelemetry, m_tmPort) == exec::Status::kOk;
  if (!ok) {
    std::fprintf(stderr, "syncarm-fsw: executive configuration refused\n");
    return 2;
  }
  // DDS entities, in the ICD's order (docs/icd/dds.md).
  if (m_dds.prepare(o.domainId, &m_log) != IoStatus::kOk ||
      m_topics.create(m_dds) != IoStatus::kOk ||
      m_navReader.prepare(m_dds, m_topics.nav, QosProfile::kStream, true) != IoStatus::kOk ||
      (o.jointBus == nullptr && m_ddsBus.prepare(m_dds, m_topics, o.runId) != IoStatus::kOk) ||
      m_wrenchWriter.prepare(m_dds, m_topics.wrench, QosProfile::kStream) != IoStatus::kOk ||
      m_tcReader.prepare(m_dds, m_topics.tc, QosProfile::kCommand, true) != IoStatus::kOk ||
      m_ackWriter.prepare(m_dds, m_topics.ack, QosProfile::kCommand) != IoStatus::kOk ||
      m_tmWriter.prepare(m_dds, m_topics.telemetry, QosProfile::kTelemetry) != IoStatus::kOk) {
    std::fprintf(stderr, "syncarm-fsw: DDS set-up failed on domain %u (see Cyclone's message)\n",
                 o.domainId);
    return 3;
  }
  if (m_ex.start() != exec::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: executive start failed\n");
    return 2;
  }
  return 0;
}

void FlightApp::handleTelecommands() noexcept {
  (void)m_tcReader.take([&](const syncarm_msg_Telecommand& tc) {
    const TcResult r = m_tc.handle(tc, m_ack);
    if (!r.reply) return;
    if (r.modeCommanded) m_holdCommanded = r.mode == exec::Mode::kHold;
    if (r.shutdown) m_shutdown = true;
    (void)m_ackWriter.write(m_ack);  // a failure is logged; the ground resends
  });
}

void FlightApp::pollSensors() noexcept {
  (void)m_navReader.take([&](const syncarm_msg_NavState& s) {
    int reason = 0;
    if (s.run_id != m_o.runId)
      reason = events::kWrongRun;
    else if (!allFinite(s.r0, 3) || !allFinite(s.q0, 4) || !allFinite(s.w0, 3) ||
             !allFinite(s.r0dot, 3) || !allFinite(s.ee_R, 9) || !allFinite(s.ee_p, 3) ||
             !allFinite(s.ee_w, 3) || !allFinite(s.ee_v, 3)) {
      reason = events::kNonFinite;
    } else {
      const double n2 =
          s.q0[0] * s.q0[0] + s.q0[1] * s.q0[1] + s.q0[2] * s.q0[2] + s.q0[3] * s.q0[3];
      if (n2 < 0.98 || n2 > 1.02) reason = events::kBadQuaternion;
    }
    if (reason != 0) {
      ++m_navRejected;
      m_log.report(events::kSampleRejected, exec::Severity::kWarningLo, events::kTopicNav, reason);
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
  JointMeasurement j;
  if (m_bus->pollStates(j) == IoStatus::kOk) {
    m_joint = j;
    m_haveJoint = true;
  }
}

void FlightApp::sendCommands(const ActuatorFrame& a, bool resend) noexcept {
  if (a.valid == 0) return;
  m_wrench.run_id = m_o.runId;
  m_wrench.episode = a.episode;
  m_wrench.tick = a.tick;
  for (int i = 0; i < 3; ++i) {
    m_wrench.n0[i] = a.tau[static_cast<std::size_t>(i)];
    m_wrench.f0[i] = a.tau[static_cast<std::size_t>(3 + i)];
  }
  (void)m_wrenchWriter.write(m_wrench);  // failure logged; the sim resends the tick
  JointCommand jc;
  jc.episode = a.episode;
  jc.tick = a.tick;
  jc.last = (m_nav.flags & 1U) != 0;
  for (std::size_t i = 0; i < 7; ++i) jc.tau[i] = a.tau[6 + i];
  (void)(resend ? m_bus->resendTorques(jc) : m_bus->sendTorques(jc));  // as above
}

HoldReason FlightApp::holdReason() const noexcept {
  if (m_ex.mode() != exec::Mode::kHold) return HoldReason::kNone;
  if (m_holdCommanded) return HoldReason::kCommand;
  const std::uint8_t g = m_statusPort.published().holdRequest;
  if (g != 0) return static_cast<HoldReason>(g);
  const exec::GroupHealth& h = m_ex.health(exec::kControl);
  if (h.watchdogTrips > 0) return HoldReason::kWatchdog;
  return h.deadlineMisses > 0 ? HoldReason::kDeadlineMiss : HoldReason::kOverrun;
}

void FlightApp::publishTelemetry(const syncarm_msg_Telemetry& base) noexcept {
  m_tm = base;
  m_tm.run_id = m_o.runId;
  m_tm.seq = ++m_tmSeq;
  m_tm.mode = static_cast<std::uint8_t>(m_ex.mode());
  m_tm.hold_reason = static_cast<std::uint8_t>(holdReason());
  m_tm.nav_rejected = m_navRejected;
  m_tm.joint_rejected = m_bus->rejected();
  m_tm.joint_missing = m_jointMissingTicks;
  m_tm.joint_faults = m_bus->faultBits();
  m_tm.tc_accepted = m_tc.accepted();
  m_tm.tc_rejected = m_tc.rejected();
  (void)m_tmWriter.write(m_tm);  // failure logged; telemetry is best effort
}

void FlightApp::processTick(bool fresh) noexcept {
  if (fresh) {
    NavFrame& f = m_navPort.out();
    f.seq = ++m_navSeq;
    f.episode = m_nav.episode;
    f.tick = m_nav.tick;
    f.flags = m_nav.flags;
    std::memcpy(f.r0.data(), m_nav.r0, sizeof(m_nav.r0));
    std::memcpy(f.q0.data(), m_nav.q0, sizeof(m_nav.q0));
    std::memcpy(f.w0.data(), m_nav.w0, sizeof(m_nav.w0));
    std::memcpy(f.r0dot.data(), m_nav.r0dot, sizeof(m_nav.r0dot));
    f.qm = m_joint.qm;
    f.qmdot = m_joint.qmdot;
    f.jointMissing = m_joint.missing;
    if (m_joint.missing != 0) ++m_jointMissingTicks;
    f.jointFault = m_bus->faulted() ? 1U : 0U;
    if (f.jointFault != 0 && !m_busFaultReported) {
      m_log.report(events::kJointBusFault, exec::Severity::kWarningHi,
                   static_cast<std::int32_t>(m_joint.missing), static_cast<std::int32_t>(f.tick));
    }
    m_busFaultReported = f.jointFault != 0;
    std::memcpy(f.eeR.data(), m_nav.ee_R, sizeof(m_nav.ee_R));
    std::memcpy(f.eeP.data(), m_nav.ee_p, sizeof(m_nav.ee_p));
    std::memcpy(f.eeW.data(), m_nav.ee_w, sizeof(m_nav.ee_w));
    std::memcpy(f.eeV.data(), m_nav.ee_v, sizeof(m_nav.ee_v));
  }
  const std::uint64_t k = m_execTick++;
  if (m_clock.release(k) != exec::Status::kOk) {
    m_shutdown = true;  // the executive stopped: nothing more can run
    return;
  }
  if (m_ex.waitForJob(exec::kControl, kJobWaitNs) == exec::Status::kOk && fresh) {
    m_lastCommands = m_actPort.pending();
    sendCommands(m_lastCommands, false);
  }
  const bool lastTick = fresh && (m_nav.flags & 1U) != 0;
  if (exec::isReleaseTick(kSilRateGroups[exec::kTelemetry], k) &&
      m_ex.waitForJob(exec::kTelemetry, kJobWaitNs) == exec::Status::kOk) {
    publishTelemetry(m_tmPort.pending());
  }
  if (m_ex.mode() != m_lastMode || lastTick) {
    // An extra frame at a mode change and at the end of an episode, from the
    // control job's egress (its status of this tick) and the executive's health.
    syncarm_msg_Telemetry t = m_tmPort.published();
    fillTelemetry(m_statusPort.pending(), m_ex.telemetryPort().published(), t);
    publishTelemetry(t);
  }
  m_lastMode = m_ex.mode();
  m_lastActivityNs = exec::monotonicNs();
}

int FlightApp::run() noexcept {
  m_lastActivityNs = exec::monotonicNs();
  while (!m_shutdown) {
    const IoStatus w = m_dds.wait(m_inEpisode ? m_o.staleTimeoutNs : kIdleWaitNs);
    if (w == IoStatus::kDdsError) return 3;
    handleTelecommands();
    pollSensors();
    const bool pair =
        m_haveNav && m_haveJoint && m_nav.episode == m_joint.episode && m_nav.tick == m_joint.tick;
    const bool repeat =
        m_haveNav && m_answered && m_nav.episode == m_lastEpisode && m_nav.tick == m_lastTick;
    if (repeat) {
      // A resend of the tick we answered: our reply was lost. The nav alone
      // tells (a CAN joint bus answers each SYNC once, never a resend).
      sendCommands(m_lastCommands, true);
      m_haveNav = false;
      if (pair) m_haveJoint = false;
      m_lastActivityNs = exec::monotonicNs();
    } else if (pair) {
      m_answered = true;
      m_lastEpisode = m_nav.episode;
      m_lastTick = m_nav.tick;
      m_inEpisode = (m_nav.flags & 1U) == 0;
      m_haveNav = m_haveJoint = false;
      processTick(true);
    } else if (m_inEpisode && exec::monotonicNs() - m_lastActivityNs >= m_o.staleTimeoutNs) {
      processTick(false);  // the sim went silent: a tick on stale data
    }
  }
  (void)m_ex.stop();  // shutting down: nothing to do on failure
  return 0;
}

}  // namespace syncarm::io
