#include "fsw/app/guidance_task.hpp"

#include "fsw/app/app_events.hpp"
#include "fsw/gnc/ee_state.hpp"
#include "fsw/gnc/observation.hpp"
#include "fsw/gnc/singularity.hpp"

namespace syncarm::app {

gnc::Status GuidanceTask::configure(const GuidanceConfig& c) {
  if (c.model == nullptr || c.law == nullptr || c.events == nullptr ||
      c.model->n != gnc::kArmJoints) {
    return gnc::Status::kBadArgument;
  }
  if (const gnc::Status s = m_scorer.configure(c.scoring); s != gnc::Status::kOk) return s;
  m_c = c;
  m_data.emplace(*c.model);
  m_x.q = model::Configuration::zero(*c.model);
  m_x.u = model::VectorU::Zero(gnc::kDof);
  m_s.guidance = c.policy ? 1 : 0;
  return gnc::Status::kOk;
}

exec::Status GuidanceTask::attach(exec::Executive& ex, std::size_t group) noexcept {
  return exec::firstError({ex.addTask(group, *this), ex.addInput(group, navIn),
                              ex.addOutput(group, m_rates), ex.addOutput(group, m_status)});
}

void GuidanceTask::swapPoint(const NavFrame& n) {
  if (m_c.tables == nullptr) return;
  const std::uint32_t before = m_c.tables->activeVersion();
  m_c.tables->onGuidanceRelease();
  m_s.imageVersion = m_c.tables->activeVersion();
  if (m_s.imageVersion != before) m_s.imageSwitchTick = n.tick;
}

void GuidanceTask::resetEpisode(const NavFrame& n, const gnc::EeErrors& e) {
  m_c.law->reset();
  m_scorer.reset(e);
  m_s.episode = n.episode;
  m_s.guidanceFaults = 0;
  m_s.inside = 0;
  m_started = true;
}

void GuidanceTask::score(const NavFrame& n, const gnc::EeErrors& e) {
  if (!m_started || n.episode != m_s.episode || n.tick == 0) {
    resetEpisode(n, e);
  } else {
    m_s.inside = m_scorer.step(e, m_s.sigmaMin).inside ? 1 : 0;
  }
  const gnc::SuccessReport& r = m_scorer.report();
  m_s.rAx = e.rAx;
  m_s.rTx = e.rTx;
  m_s.theta = e.theta;
  m_s.firstEntry = r.firstEntryTime;
  m_s.longestInside = r.longestInside;
  m_s.totalInside = r.totalInside;
}

void GuidanceTask::runLaw(exec::TaskContext& ctx, const NavFrame& n,
                          const gnc::GuidanceInput& in) {
  RateCommand& out = m_rates.out();
  out.episode = n.episode;
  out.tick = n.tick;
  out.valid = 0;
  if (ctx.mode() != exec::Mode::kSync) return;  // control holds the arm anyway
  gnc::ArmVector cmd;
  const gnc::Status st = m_c.law->step(in, cmd);
  if (st != gnc::Status::kOk) {
    cmd.setZero();
    if (m_c.policy && st == gnc::Status::kNotConfigured) {
      if (ctx.mode() != exec::Mode::kHold) ctx.requestMode(exec::Mode::kHold);
      m_s.holdRequest = static_cast<std::uint8_t>(HoldReason::kNoPolicy);
    } else {
      ++m_s.guidanceFaults;
      m_c.events->report(events::kGuidanceFault, exec::Severity::kWarningLo,
                         static_cast<std::int32_t>(st), static_cast<std::int32_t>(n.tick));
    }
  }
  for (int i = 0; i < gnc::kArmJoints; ++i) out.qmdot[static_cast<std::size_t>(i)] = cmd(i);
  out.valid = 1;
}

void GuidanceTask::step(exec::TaskContext& ctx) noexcept {
  if (ctx.mode() != exec::Mode::kHold) m_s.holdRequest = 0;  // a HOLD it caused has ended
  const NavFrame& n = navIn.get();
  swapPoint(n);
  const bool fresh =
      n.seq != 0 && n.seq != m_lastSeq && (n.flags & (kNavIdle | kNavStale)) == 0;
  m_lastSeq = n.seq;
  if (!fresh) {  // nothing new to act on: no command (control holds the arm)
    m_rates.out().valid = 0;
    m_status.write(m_s);
    return;
  }
  readState(n, m_x);
  const gnc::EeState desired = readDesired(n);
  const gnc::EeState measured = gnc::measureEe(*m_c.model, *m_data, m_x);
  const gnc::EeErrors e = gnc::eeErrors(m_x.q.q0, measured, desired);
  m_s.sigmaMin = gnc::sigmaMin(gnc::armJacobian(m_data->Jee));
  score(n, e);
  const gnc::Observation obs = gnc::buildObservation(m_x, measured, desired);
  const double t = static_cast<double>(n.tick) * m_c.scoring.controlPeriod;
  runLaw(ctx, n, gnc::GuidanceInput{obs, m_x, desired, measured, t});
  m_status.write(m_s);
}

}  // namespace syncarm::app
