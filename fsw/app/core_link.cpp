#include "fsw/app/core_link.hpp"

namespace syncarm::app {
namespace {

constexpr std::int64_t kJobWaitNs = 1'000'000'000;

}  // namespace

TickOutcome CoreLink::release(TickKind kind) noexcept {
  NavFrame& f = m_p.nav.out();
  if (kind == TickKind::kFresh) {
    m_p.navInput.fill(f);
    f.seq = ++m_navSeq;
  } else if (kind == TickKind::kIdle) {
    f.seq = ++m_navSeq;
    f.flags = kNavIdle;
  } else {
    f.flags |= kNavStale;  // same frame, same seq: control counts it, guidance skips it
    m_p.navInput.markJointBus(f);
  }
  TickOutcome out;
  if (m_p.clock.release(m_execTick++) != exec::Status::kOk) return out;  // the executive stopped
  out.released = true;
  const bool done = m_p.executive.waitForJob(exec::kControl, kJobWaitNs) == exec::Status::kOk;
  m_lastTick = kind == TickKind::kFresh && (f.flags & kNavLastTick) != 0;
  out.lastTick = m_lastTick;
  if (done && kind == TickKind::kFresh) out.commands = &m_p.actuators.pending();
  return out;
}

bool CoreLink::inGuidancePhase(std::uint32_t episodeTick) const noexcept {
  const std::uint64_t period = m_p.rateGroups[exec::kGuidance].divisor;
  return (m_execTick + period - episodeTick % period) % period == 0;
}

HoldReason CoreLink::holdReason() const noexcept {
  return app::holdReason(
      m_p.executive.mode(), m_holdCommanded, m_p.controlStatus.pending().holdRequest,
      m_p.guidanceStatus.pending().holdRequest, m_p.executive.health(exec::kControl));
}

EdgeCounters CoreLink::edgeCounters() const noexcept {
  EdgeCounters e;
  e.navRejected = m_p.navInput.navRejected();
  e.jointRejected = m_p.navInput.bus().rejected();
  e.jointMissing = m_p.navInput.jointMissingTicks();
  e.jointFaults = m_p.navInput.bus().faultBits();
  e.tcAccepted = m_p.telecommandInput.accepted();
  e.tcRejected = m_p.telecommandInput.rejected();
  return e;
}

const syncarm_msg_Telemetry* CoreLink::telemetry() noexcept {
  const exec::Mode mode = m_p.executive.mode();
  const HoldReason why = holdReason();
  const bool periodic = exec::isReleaseTick(m_p.rateGroups[exec::kTelemetry], m_execTick - 1) &&
                        m_p.executive.waitForJob(exec::kTelemetry, kJobWaitNs) == exec::Status::kOk;
  const bool changed = mode != m_lastMode || m_lastTick;
  m_lastMode = mode;
  if (changed) {
    // A mode change or an episode's end: the frame from this tick's jobs (one
    // thread: every job of the tick is done) and the health. It also stands
    // for the tick's periodic frame when one is due (one frame per tick).
    m_frame = m_p.telemetry.published();
    fillTelemetry(m_p.controlStatus.pending(), m_p.guidanceStatus.pending(),
                  m_p.executive.telemetryPort().published(), m_frame);
  } else if (periodic) {
    m_frame = m_p.telemetry.pending();
  } else {
    return nullptr;
  }
  stampTelemetry(mode, why, edgeCounters(), m_frame);
  return &m_frame;
}

void CoreLink::stop() noexcept {
  (void)m_p.executive.stop();  // shutting down: nothing to do on failure
}

}  // namespace syncarm::app
