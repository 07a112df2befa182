#include "fsw/app/control_task.hpp"

#include "fsw/app/app_events.hpp"

namespace syncarm::app {

gnc::Status ControlTask::configure(const ControlConfig& c) {
  if (c.model == nullptr || c.events == nullptr || c.model->n != gnc::kArmJoints ||
      c.staleLimit == 0 || !(c.controlPeriod > 0.0)) {
    return gnc::Status::kBadArgument;
  }
  m_config = c;
  m_state.q = model::Configuration::zero(*c.model);
  m_state.u = model::VectorU::Zero(gnc::kDof);
  m_control.tau = model::VectorU::Zero(gnc::kDof);
  m_control.accelCmd = model::VectorU::Zero(gnc::kDof);
  return m_loop.configure(*c.model, c.gains, c.limits, c.controlPeriod);
}

void ControlTask::resetEpisode(const NavFrame& n) {
  m_loop.reset(m_state);
  m_status.episode = n.episode;
  m_config.events->report(events::kEpisodeStart, exec::Severity::kActivityHi,
                          static_cast<std::int32_t>(n.episode), 0);
  m_started = true;
}

void ControlTask::hold(exec::TaskContext& ctx, HoldReason why) {
  if (ctx.mode() == exec::Mode::kHold) return;
  ctx.requestMode(exec::Mode::kHold);
  m_status.holdRequest = static_cast<std::uint8_t>(why);
}

void ControlTask::stale(exec::TaskContext& ctx) {
  m_actuatorOut.out().valid = 0;  // no command is sent on stale data
  if (m_inEpisode) {
    // The bus named first: its fault explains the missing tick (no joint answers).
    if (navIn.get().jointFault != 0) hold(ctx, HoldReason::kJointBus);
    ++m_status.navAge;
    ++m_status.navStaleTicks;
    if (m_status.navAge == m_config.staleLimit) {
      m_config.events->report(events::kNavStale, exec::Severity::kWarningHi,
                              static_cast<std::int32_t>(m_status.navAge),
                              static_cast<std::int32_t>(m_lastFreshTick));
      hold(ctx, HoldReason::kNavStale);
    }
  }
  m_statusOut.write(m_status);
}

void ControlTask::command(exec::TaskContext& ctx, const NavFrame& n) {
  const RateCommand& r = ratesIn.get();
  // A command from a later tick than this one is of another episode with the
  // same number (a restarted simulator counts from 1 again): not followed.
  const bool follow =
      ctx.mode() == exec::Mode::kSync && r.valid != 0 && r.episode == n.episode && r.tick <= n.tick;
  const gnc::ArmVector cmd = follow
                                 ? gnc::ArmVector(Eigen::Map<const gnc::ArmVector>(r.qmdot.data()))
                                 : gnc::ArmVector::Zero();
  const gnc::Status cs = m_loop.tick(m_state, cmd, n.tick, m_control);
  ActuatorFrame& out = m_actuatorOut.out();
  out.episode = n.episode;
  out.tick = n.tick;
  out.valid = cs == gnc::Status::kOk ? 1 : 0;
  for (int i = 0; i < gnc::kDof; ++i) {
    out.tau[static_cast<std::size_t>(i)] = out.valid != 0 ? m_control.tau(i) : 0.0;
  }
  if (cs != gnc::Status::kOk) {
    m_config.events->report(events::kControlRejected, exec::Severity::kWarningHi,
                            static_cast<std::int32_t>(cs), static_cast<std::int32_t>(n.tick));
  }
}

void ControlTask::step(exec::TaskContext& ctx) noexcept {
  if (ctx.mode() != exec::Mode::kHold) m_status.holdRequest = 0;  // a HOLD it caused has ended
  const NavFrame& n = navIn.get();
  if (n.seq == 0 || n.seq == m_lastSeq) {
    stale(ctx);
    return;
  }
  m_lastSeq = n.seq;
  if ((n.flags & kNavIdle) != 0) {  // between episodes: nothing to control
    m_inEpisode = false;
    m_actuatorOut.out().valid = 0;
    m_statusOut.write(m_status);
    return;
  }
  m_status.navAge = 0;
  m_lastFreshTick = n.tick;
  readState(n, m_state);
  if (!m_started || n.episode != m_status.episode || n.tick == 0) resetEpisode(n);
  m_inEpisode = (n.flags & kNavLastTick) == 0;
  if (n.jointFault != 0) hold(ctx, HoldReason::kJointBus);  // the nav input reported the event
  m_status.episodeTick = n.tick;
  command(ctx, n);
  const gnc::SaturationCounters& sc = m_loop.counters();
  m_status.satBaseTorque = static_cast<std::uint32_t>(sc.baseTorqueTicks);
  m_status.satBaseForce = static_cast<std::uint32_t>(sc.baseForceTicks);
  m_status.satJointTorque = static_cast<std::uint32_t>(sc.jointTorqueTicks);
  m_status.satComponents = static_cast<std::uint32_t>(sc.clampedComponents);
  m_statusOut.write(m_status);
}

}  // namespace syncarm::app
