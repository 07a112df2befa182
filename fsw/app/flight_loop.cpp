#include "fsw/app/flight_loop.hpp"

#include "fsw/exec/rt_thread.hpp"

namespace syncarm::app {
namespace {

constexpr std::int64_t kIdleWaitNs = 50'000'000;

}  // namespace

void FlightLoop::handleTelecommands() noexcept {
  const TcOutcome o = m_p.telecommandInput.poll();
  if (o.modeCommanded) m_p.core.reportModeCommand(o.mode);
  if (o.shutdown) m_shutdown = true;
}

void FlightLoop::afterTick(const TickOutcome& t) noexcept {
  if (!t.released) {
    m_shutdown = true;  // the executive stopped: nothing more can run
    return;
  }
  if (t.commands != nullptr) {
    m_lastCommands = *t.commands;
    m_lastWasLast = t.lastTick;
    m_p.commandOutput.send(m_lastCommands, t.lastTick, false);
  }
  if (const syncarm_msg_Telemetry* frame = m_p.core.telemetry(); frame != nullptr) {
    m_p.telemetryOutput.publish(*frame);
  }
  m_lastActivityNs = exec::monotonicNs();
}

void FlightLoop::alignEpisodeStart(std::uint32_t episodeTick) noexcept {
  while (!m_shutdown && !m_p.core.inGuidancePhase(episodeTick)) afterTick(m_p.core.releaseIdle());
}

void FlightLoop::onPair() noexcept {
  const syncarm_msg_NavState& n = m_p.navInput.nav();
  const bool newEpisode = !m_answered || n.episode != m_lastEpisode || n.tick == 0;
  if (newEpisode) alignEpisodeStart(n.tick);
  m_answered = true;
  m_lastEpisode = n.episode;
  m_lastTick = n.tick;
  m_inEpisode = (n.flags & kNavLastTick) == 0;
  afterTick(m_p.core.releaseFresh());
  m_p.navInput.consume(true);
}

int FlightLoop::run(std::int64_t staleTimeoutNs) noexcept {
  m_lastActivityNs = exec::monotonicNs();
  while (!m_shutdown) {
    // A CAN joint bus collecting its drives' answers waits on its own port
    // (in slices): DDS is only looked at, so a resend is answered meanwhile.
    const std::int64_t waitNs = m_p.navInput.bus().awaitingStates() ? 0
                                : m_inEpisode                       ? staleTimeoutNs
                                                                    : kIdleWaitNs;
    const io::IoStatus w = m_p.dds.wait(waitNs);
    if (w == io::IoStatus::kDdsError) return 3;
    handleTelecommands();
    m_p.navInput.poll();
    const bool pair = m_p.navInput.pairReady();
    if (m_answered && m_p.navInput.navIs(m_lastEpisode, m_lastTick)) {
      // A resend of the tick we answered: our reply was lost. The nav alone
      // tells (a CAN joint bus answers each SYNC once, never a resend). It is
      // no fresh nav: a sim that only resends (it never gets the joint bus's
      // torques: a dead bridge) is stale like a silent one.
      m_p.commandOutput.send(m_lastCommands, m_lastWasLast, true);
      m_p.navInput.consume(pair);
    } else if (pair) {
      onPair();  // a fresh tick: the stale clock starts again
    }
    if (m_inEpisode && exec::monotonicNs() - m_lastActivityNs >= staleTimeoutNs) {
      afterTick(m_p.core.reportNavTimeout());  // the sim went silent: a tick on stale data
    }
  }
  m_p.core.stop();
  return 0;
}

}  // namespace syncarm::app
