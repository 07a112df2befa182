#include "fsw/app/flight_loop.hpp"

#include "fsw/exec/rt_thread.hpp"

namespace syncarm::app {
namespace {

constexpr std::int64_t kJobWaitNs = 1'000'000'000;
constexpr std::int64_t kIdleWaitNs = 50'000'000;

}  // namespace

EdgeCounters FlightLoop::edge() const noexcept {
  EdgeCounters e;
  e.navRejected = m_t.navInput.navRejected();
  e.jointRejected = m_t.bus->rejected();
  e.jointMissing = m_t.navInput.jointMissingTicks();
  e.jointFaults = m_t.bus->faultBits();
  e.tcAccepted = m_t.telecommands.accepted();
  e.tcRejected = m_t.telecommands.rejected();
  return e;
}

void FlightLoop::handleTelecommands() noexcept {
  const TcOutcome o = m_t.telecommands.poll();
  if (o.modeCommanded) m_holdCommanded = o.mode == exec::Mode::kHold;
  if (o.shutdown) m_shutdown = true;
}

void FlightLoop::publishTelemetry(bool lastTick) noexcept {
  const exec::Mode mode = m_t.core.exec.mode();
  const HoldReason why =
      holdReason(mode, m_holdCommanded, m_t.core.controlStatus.pending().holdRequest,
                 m_t.core.guidanceStatus.pending().holdRequest, m_t.core.exec.health(exec::kControl));
  const bool periodic = exec::isReleaseTick(m_t.core.table[exec::kTelemetry], m_execTick - 1) &&
                        m_t.core.exec.waitForJob(exec::kTelemetry, kJobWaitNs) == exec::Status::kOk;
  if (mode != m_lastMode || lastTick) {
    // A mode change or an episode's end: the frame from this tick's jobs (one
    // thread: every job of the tick is done) and the health. It is also the
    // tick's periodic frame when one is due: that one carries the status its
    // job latched at release (the previous tick's) and would go out stamped
    // with this tick's mode, one frame mixing two ticks.
    syncarm_msg_Telemetry t = m_t.core.telemetry.published();
    fillTelemetry(m_t.core.controlStatus.pending(), m_t.core.guidanceStatus.pending(),
                  m_t.core.exec.telemetryPort().published(), t);
    m_t.telemetryOutput.publish(t, mode, why, edge());
  } else if (periodic) {
    m_t.telemetryOutput.publish(m_t.core.telemetry.pending(), mode, why, edge());
  }
  m_lastMode = mode;
}

void FlightLoop::releaseTick(TickKind kind) noexcept {
  NavFrame& f = m_t.core.nav.out();
  if (kind == TickKind::kFresh) {
    m_t.navInput.fill(f);
    f.seq = ++m_navSeq;
  } else if (kind == TickKind::kIdle) {
    f.seq = ++m_navSeq;
    f.flags = kNavIdle;
  } else {
    f.flags |= kNavStale;  // same frame, same seq: control counts it, guidance skips it
    m_t.navInput.markJointBus(f);
  }
  if (m_t.core.clock.release(m_execTick++) != exec::Status::kOk) {
    m_shutdown = true;  // the executive stopped: nothing more can run
    return;
  }
  const bool done = m_t.core.exec.waitForJob(exec::kControl, kJobWaitNs) == exec::Status::kOk;
  const bool lastTick = kind == TickKind::kFresh && (f.flags & kNavLastTick) != 0;
  if (done && kind == TickKind::kFresh) {
    m_lastCommands = m_t.core.actuators.pending();
    m_lastWasLast = lastTick;
    m_t.commandOutput.send(m_lastCommands, lastTick, false);
  }
  publishTelemetry(lastTick);
  m_lastActivityNs = exec::monotonicNs();
}

void FlightLoop::alignEpisodeStart(std::uint32_t episodeTick) noexcept {
  const std::uint64_t period = m_t.core.table[exec::kGuidance].divisor;
  while (!m_shutdown && (m_execTick + period - episodeTick % period) % period != 0) {
    releaseTick(TickKind::kIdle);
  }
}

void FlightLoop::onPair() noexcept {
  const syncarm_msg_NavState& n = m_t.navInput.nav();
  const bool newEpisode = !m_answered || n.episode != m_lastEpisode || n.tick == 0;
  if (newEpisode) alignEpisodeStart(n.tick);
  m_answered = true;
  m_lastEpisode = n.episode;
  m_lastTick = n.tick;
  m_inEpisode = (n.flags & kNavLastTick) == 0;
  releaseTick(TickKind::kFresh);
  m_t.navInput.consume(true);
}

int FlightLoop::run() noexcept {
  m_lastActivityNs = exec::monotonicNs();
  while (!m_shutdown) {
    // A CAN joint bus collecting its drives' answers waits on its own port
    // (in slices): DDS is only looked at, so a resend is answered meanwhile.
    const std::int64_t waitNs = m_t.bus->awaitingStates() ? 0
                                : m_inEpisode             ? m_t.core.options.staleTimeoutNs
                                                          : kIdleWaitNs;
    const io::IoStatus w = m_t.dds.wait(waitNs);
    if (w == io::IoStatus::kDdsError) return 3;
    handleTelecommands();
    m_t.navInput.poll();
    const bool pair = m_t.navInput.pairReady();
    if (m_answered && m_t.navInput.navIs(m_lastEpisode, m_lastTick)) {
      // A resend of the tick we answered: our reply was lost. The nav alone
      // tells (a CAN joint bus answers each SYNC once, never a resend). It is
      // no fresh nav: a sim that only resends (it never gets the joint bus's
      // torques: a dead bridge) is stale like a silent one.
      m_t.commandOutput.send(m_lastCommands, m_lastWasLast, true);
      m_t.navInput.consume(pair);
    } else if (pair) {
      onPair();  // a fresh tick: the stale clock starts again
    }
    if (m_inEpisode &&
        exec::monotonicNs() - m_lastActivityNs >= m_t.core.options.staleTimeoutNs) {
      releaseTick(TickKind::kStale);  // the sim went silent: a tick on stale data
    }
  }
  (void)m_t.core.exec.stop();  // shutting down: nothing to do on failure
  return 0;
}

}  // namespace syncarm::app
