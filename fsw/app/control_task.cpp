#include "fsw/app/control_task.hpp"

#include "fsw/app/app_events.hpp"

namespace syncarm::app {

gnc::Status ControlTask::configure(const model::RobotModel& model,
                                   const gnc::ControllerGains& gains,
                                   const gnc::ActuatorLimits& limits, double dt) {
  m_dt = dt;
  m_rateLimit = limits.jointRateCmd;
  m_x.q.qm = model::VectorJ::Zero(gnc::kArmJoints);
  m_x.u = model::VectorU::Zero(kDof);
  m_out.tau = model::VectorU::Zero(kDof);
  m_out.accelCmd = model::VectorU::Zero(kDof);
  return m_controller.configure(model, gains, limits);
}

void ControlTask::step(exec::TaskContext& ctx) noexcept {
  fromNav(navIn.get(), m_x);
  if (ctx.releaseIndex() == 0) {
    m_trajectory.configure(m_x.q.r0, m_x.q.q0, m_x.u.head<3>());
    m_integrator.reset(m_x.q.qm.head<gnc::kArmJoints>());
  }
  gnc::ArmVector cmd = gnc::ArmVector::Zero();
  if (ctx.mode() == exec::Mode::kSync && ratesIn.get().valid != 0.0) {
    cmd = Eigen::Map<const gnc::ArmVector>(ratesIn.get().qmdot);
  }
  m_integrator.setCommand(cmd, m_rateLimit);
  const gnc::BaseReference ref = m_trajectory.at(static_cast<double>(ctx.tick()) * m_dt);
  const gnc::Status st =
      m_controller.step(m_x, ref, m_integrator.qmStar(), m_integrator.qmdotStar(), m_out);
  TorqueCommand& t = m_torque.out();
  for (int i = 0; i < kDof; ++i) t.tau[i] = st == gnc::Status::kOk ? m_out.tau(i) : 0.0;
  if (st != gnc::Status::kOk) {
    m_events.report(events::kControlRejected, exec::Severity::kWarningHi,
                    static_cast<std::int32_t>(st), static_cast<std::int32_t>(ctx.tick()));
  }
  m_integrator.advance(m_dt);
}

}  // namespace syncarm::app
