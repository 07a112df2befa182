#include "fsw/app/guidance_task.hpp"

#include "fsw/app/app_events.hpp"

namespace syncarm::app {

gnc::Status GuidanceTask::configure(const GuidanceConfig& c) {
  if (c.model == nullptr || c.law == nullptr || c.events == nullptr ||
      c.model->n != gnc::kArmJoints) {
    return gnc::Status::kBadArgument;
  }
  if (const gnc::Status s = m_scorer.configure(c.scoring); s != gnc::Status::kOk) return s;
  m_config = c;
  m_modelData.emplace(*c.model);
  m_state.q = model::Configuration::zero(*c.model);
  m_state.u = model::VectorU::Zero(gnc::kDof);
  m_status.guidance = c.policy ? 1 : 0;
  m_status.rta = RtaStatus{};
  m_status.rta.enabled = c.rta != nullptr ? 1 : 0;
  return gnc::Status::kOk;
}

void GuidanceTask::swapPoint(const NavFrame& n) {
  if (m_config.tables == nullptr) return;
  const std::uint32_t before = m_config.tables->activeVersion();
  m_config.tables->onGuidanceRelease();
  m_status.imageVersion = m_config.tables->activeVersion();
  if (m_status.imageVersion != before) m_status.imageSwitchTick = n.tick;
}

void GuidanceTask::resetEpisode(const NavFrame& n, const gnc::EeErrors& e) {
  m_config.law->reset();
  m_scorer.reset(e);
  m_status.episode = n.episode;
  m_status.guidanceFaults = 0;
  m_status.inside = 0;
  const std::uint8_t rtaEnabled = m_status.rta.enabled;
  m_status.rta = RtaStatus{};  // the law's reset() reset the guard too
  m_status.rta.enabled = rtaEnabled;
  m_started = true;
}

void GuidanceTask::score(const NavFrame& n, const gnc::Sensing& s) {
  m_status.sigmaMin = s.sigmaMin;
  const gnc::EeErrors& e = s.errors;
  if (!m_started || n.episode != m_status.episode || n.tick == 0) {
    resetEpisode(n, e);
  } else {
    m_status.inside = m_scorer.step(e, m_status.sigmaMin).inside ? 1 : 0;
  }
  const gnc::SuccessReport& r = m_scorer.report();
  m_status.rAx = e.rAx;
  m_status.rTx = e.rTx;
  m_status.theta = e.theta;
  m_status.firstEntry = r.firstEntryTime;
  m_status.longestInside = r.longestInside;
  m_status.totalInside = r.totalInside;
}

void GuidanceTask::runLaw(exec::TaskContext& ctx, const NavFrame& n, const gnc::Sensing& s,
                          const gnc::EeState& desired) {
  RateCommand& out = m_ratesOut.out();
  out.episode = n.episode;
  out.tick = n.tick;
  out.valid = 0;
  if (ctx.mode() != exec::Mode::kSync) return;  // control holds the arm anyway
  const double t = static_cast<double>(n.tick) * m_config.scoring.controlPeriod;
  gnc::ArmVector cmd;
  const model::TargetState target = readTarget(n);
  const gnc::Status st = gnc::guide(*m_config.law, s, m_state, desired, target, t, cmd);
  if (st != gnc::Status::kOk) {
    if (m_config.policy && st == gnc::Status::kNotConfigured) {
      if (ctx.mode() != exec::Mode::kHold) ctx.requestMode(exec::Mode::kHold);
      m_status.holdRequest = static_cast<std::uint8_t>(HoldReason::kNoPolicy);
    } else if (st == gnc::Status::kHold) {  // the RTA guard: no command stays in the envelope
      if (ctx.mode() != exec::Mode::kHold) ctx.requestMode(exec::Mode::kHold);
      m_status.holdRequest = static_cast<std::uint8_t>(HoldReason::kRta);
    } else {
      ++m_status.guidanceFaults;
      m_config.events->report(events::kGuidanceFault, exec::Severity::kWarningLo,
                              static_cast<std::int32_t>(st), static_cast<std::int32_t>(n.tick));
    }
  }
  reportRta(n);
  for (int i = 0; i < gnc::kArmJoints; ++i) out.qmdot[static_cast<std::size_t>(i)] = cmd(i);
  out.valid = 1;
}

void GuidanceTask::reportRta(const NavFrame& n) {
  if (m_config.rta == nullptr) return;
  const gnc::RtaReport& r = m_config.rta->report();
  RtaStatus& st = m_status.rta;
  const auto tick = static_cast<std::int32_t>(n.tick);
  // One step can switch twice (the policy out, DLS failing too: HOLD), so
  // each counter that grew is an event, not just the final mode.
  if (r.toRecovery != st.toRecovery) {
    m_config.events->report(events::kRtaToRecovery, exec::Severity::kWarningLo,
                            static_cast<std::int32_t>(r.primaryFired), tick);
  }
  if (r.toPrimary != st.toPrimary) {
    m_config.events->report(events::kRtaToPrimary, exec::Severity::kActivityHi,
                            static_cast<std::int32_t>(r.toPrimary), tick);
  }
  if (r.toHold != st.toHold) {
    m_config.events->report(events::kRtaToHold, exec::Severity::kWarningHi,
                            static_cast<std::int32_t>(r.recoveryFired), tick);
  }
  st.mode = static_cast<std::uint8_t>(r.mode);
  st.fired = r.primaryFired;
  st.toRecovery = r.toRecovery;
  st.toPrimary = r.toPrimary;
  st.toHold = r.toHold;
  st.pair = r.primary.pair;
  st.clearance = r.primary.clearance;
  st.sigma = r.primary.sigma;
  st.joint = r.primary.joint;
  st.rate = r.primary.rate;
}

void GuidanceTask::step(exec::TaskContext& ctx) noexcept {
  if (ctx.mode() != exec::Mode::kHold) m_status.holdRequest = 0;  // a HOLD it caused has ended
  const NavFrame& n = navIn.get();
  swapPoint(n);
  const bool fresh = n.seq != 0 && n.seq != m_lastSeq && (n.flags & (kNavIdle | kNavStale)) == 0;
  m_lastSeq = n.seq;
  if (!fresh) {  // nothing new to act on: no command (control holds the arm)
    m_ratesOut.out().valid = 0;
    m_statusOut.write(m_status);
    return;
  }
  readState(n, m_state);
  const gnc::EeState desired = readDesired(n);
  const gnc::Sensing s = gnc::sense(*m_config.model, *m_modelData, m_state, desired);
  score(n, s);
  runLaw(ctx, n, s, desired);
  m_statusOut.write(m_status);
}

}  // namespace syncarm::app
