#include "fsw/io/gnc_task.hpp"

#include "fsw/gnc/observation.hpp"
#include "fsw/gnc/singularity.hpp"
#include "fsw/io/io_events.hpp"

namespace syncarm::io {
namespace {

Eigen::Quaterniond quat(const std::array<double, 4>& q) {
  return {q[0], q[1], q[2], q[3]};
}

gnc::EeState desiredOf(const NavFrame& n) {
  gnc::EeState d;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) d.R(r, c) = n.eeR[static_cast<std::size_t>(3 * r + c)];
    d.p(r) = n.eeP[static_cast<std::size_t>(r)];
    d.w(r) = n.eeW[static_cast<std::size_t>(r)];
    d.v(r) = n.eeV[static_cast<std::size_t>(r)];
  }
  return d;
}

}  // namespace

gnc::Status GncTask::configure(const GncTaskConfig& c) {
  if (c.model == nullptr || c.guidance == nullptr || c.ticksPerStep == 0 || c.staleLimit == 0 ||
      c.model->n != gnc::kArmJoints) {
    return gnc::Status::kBadArgument;
  }
  m_c = c;
  m_data.emplace(*c.model);
  if (const gnc::Status s = m_controller.configure(*c.model, c.gains, c.limits);
      s != gnc::Status::kOk) {
    return s;
  }
  if (const gnc::Status s = m_monitor.configure(c.thresholds, c.controlPeriod * c.ticksPerStep);
      s != gnc::Status::kOk) {
    return s;
  }
  m_x.q = model::Configuration::zero(*c.model);
  m_x.u = model::VectorU::Zero(gnc::kDof);
  m_s.guidance = c.policy ? 1 : 0;
  return gnc::Status::kOk;
}

void GncTask::resetEpisode(const NavFrame& n) {
  m_base.configure(m_x.q.r0, m_x.q.q0, m_x.u.head<3>());
  m_integrator.reset(m_x.q.qm.head<gnc::kArmJoints>());
  m_monitor.reset();
  m_controller.resetCounters();
  m_c.guidance->reset();
  m_s.episode = n.episode;
  m_s.imageSwitchTick = 0xFFFFFFFFu;
  m_s.guidanceFaults = 0;
  if (m_c.events != nullptr) {
    m_c.events->report(events::kEpisodeStart, exec::Severity::kActivityHi,
                       static_cast<std::int32_t>(n.episode), 0);
  }
  m_started = true;
}

void GncTask::hold(exec::TaskContext& ctx, HoldReason why) {
  if (ctx.mode() != exec::Mode::kHold) {
    ctx.requestMode(exec::Mode::kHold);
    m_s.holdRequest = static_cast<std::uint8_t>(why);
  }
}

void GncTask::stale(exec::TaskContext& ctx) {
  ++m_s.navAge;
  ++m_s.navStaleTicks;
  m_out.out().valid = 0;  // no command is sent on stale data
  if (m_s.navAge == m_c.staleLimit) {
    if (m_c.events != nullptr) {
      m_c.events->report(events::kNavStale, exec::Severity::kWarningHi,
                         static_cast<std::int32_t>(m_s.navAge),
                         static_cast<std::int32_t>(m_lastFreshTick));
    }
    hold(ctx, HoldReason::kNavStale);
  }
  m_status.write(m_s);
}

void GncTask::guidanceBoundary(exec::TaskContext& ctx, const NavFrame& n, double t) {
  if (m_c.tables != nullptr) {
    const std::uint32_t before = m_c.tables->activeVersion();
    m_c.tables->onGuidanceRelease();
    m_s.imageVersion = m_c.tables->activeVersion();
    if (m_s.imageVersion != before) m_s.imageSwitchTick = n.tick;
  }
  const gnc::EeState measured = gnc::measureEe(*m_c.model, *m_data, m_x);
  const gnc::EeState desired = desiredOf(n);
  const gnc::EeErrors e = gnc::eeErrors(m_x.q.q0, measured, desired);
  const gnc::Observation obs = gnc::buildObservation(m_x, measured, desired);
  m_s.sigmaMin = gnc::sigmaMin(gnc::armJacobian(m_data->Jee));
  if (n.tick > 0)
    m_s.inside = m_monitor.update(t, e) ? 1 : 0;  // the runner samples after each step
  const gnc::SuccessReport& r = m_monitor.report();
  m_s.rAx = e.rAx;
  m_s.rTx = e.rTx;
  m_s.theta = e.theta;
  m_s.firstEntry = r.firstEntryTime;
  m_s.longestInside = r.longestInside;
  m_s.totalInside = r.totalInside;
  gnc::ArmVector cmd = gnc::ArmVector::Zero();
  if (ctx.mode() == exec::Mode::kSync) {
    const gnc::GuidanceInput in{obs, m_x, desired, measured, t};
    const gnc::Status gs = m_c.guidance->step(in, cmd);
    if (gs != gnc::Status::kOk) {
      cmd.setZero();
      if (m_c.policy && gs == gnc::Status::kNotConfigured) {
        hold(ctx, HoldReason::kNoPolicy);
      } else {
        ++m_s.guidanceFaults;
        if (m_c.events != nullptr) {
          m_c.events->report(events::kGuidanceFault, exec::Severity::kWarningLo,
                             static_cast<std::int32_t>(gs), static_cast<std::int32_t>(n.tick));
        }
      }
    }
  }
  const double lim = m_c.limits.jointRateCmd;
  m_integrator.setCommand(cmd, lim);
}

void GncTask::step(exec::TaskContext& ctx) noexcept {
  const NavFrame& n = navIn.get();
  if (n.seq == 0 || n.seq == m_lastSeq) {
    stale(ctx);
    return;
  }
  m_lastSeq = n.seq;
  m_s.navAge = 0;
  m_lastFreshTick = n.tick;
  for (int i = 0; i < 3; ++i) {
    m_x.q.r0(i) = n.r0[static_cast<std::size_t>(i)];
    m_x.u(i) = n.w0[static_cast<std::size_t>(i)];
    m_x.u(3 + i) = n.r0dot[static_cast<std::size_t>(i)];
  }
  m_x.q.q0 = quat(n.q0);
  for (int i = 0; i < gnc::kArmJoints; ++i) {
    m_x.q.qm(i) = n.qm[static_cast<std::size_t>(i)];
    m_x.u(6 + i) = n.qmdot[static_cast<std::size_t>(i)];
  }
  if (!m_started || n.episode != m_s.episode || n.tick == 0) resetEpisode(n);
  if (n.jointFault != 0) hold(ctx, HoldReason::kJointBus);  // FlightApp reported the event
  m_s.episodeTick = n.tick;
  const double t = static_cast<double>(n.tick) * m_c.controlPeriod;
  if (n.tick % m_c.ticksPerStep == 0) guidanceBoundary(ctx, n, t);
  if (ctx.mode() != exec::Mode::kSync) m_integrator.setCommand(gnc::ArmVector::Zero(), m_c.limits.jointRateCmd);
  ActuatorFrame& out = m_out.out();
  const gnc::Status cs = m_controller.step(m_x, m_base.at(t), m_integrator.qmStar(),
                                           m_integrator.qmdotStar(), m_control);
  out.episode = n.episode;
  out.tick = n.tick;
  out.valid = cs == gnc::Status::kOk ? 1 : 0;
  for (int i = 0; i < gnc::kDof; ++i) {
    out.tau[static_cast<std::size_t>(i)] = out.valid != 0 ? m_control.tau(i) : 0.0;
  }
  m_integrator.advance(m_c.controlPeriod);
  const gnc::SaturationCounters& sc = m_controller.counters();
  m_s.satBaseTorque = static_cast<std::uint32_t>(sc.baseTorqueTicks);
  m_s.satBaseForce = static_cast<std::uint32_t>(sc.baseForceTicks);
  m_s.satJointTorque = static_cast<std::uint32_t>(sc.jointTorqueTicks);
  m_s.satComponents = static_cast<std::uint32_t>(sc.clampedComponents);
  m_status.write(m_s);
}

}  // namespace syncarm::io
