#include "fsw/gnc/closed_loop.hpp"

#include "fsw/gnc/observation.hpp"
#include "fsw/gnc/singularity.hpp"

namespace syncarm::gnc {

Sensing sense(const model::RobotModel& model, model::RobotData& data, const RobotState& x,
              const EeState& desired) {
  Sensing s;
  s.measured = measureEe(model, data, x);
  s.errors = eeErrors(x.q.q0, s.measured, desired);
  s.sigmaMin = sigmaMin(armJacobian(data.Jee));
  s.observation = buildObservation(x, s.measured, desired);
  return s;
}

Status guide(GuidanceLaw& law, const Sensing& s, const RobotState& x, const EeState& desired,
             const model::TargetState& target, double t, ArmVector& cmd) {
  const Status st =
      law.step(GuidanceInput{s.observation, x, desired, s.measured, t, &target}, cmd);
  if (st != Status::kOk) cmd.setZero();
  return st;
}

Status ControlLoop::configure(const model::RobotModel& model, const ControllerGains& gains,
                              const ActuatorLimits& limits, double dt) {
  if (!(dt > 0.0)) return Status::kBadArgument;
  m_jointRateLimit = limits.jointRateCmd;
  m_dt = dt;
  return m_controller.configure(model, gains, limits);
}

void ControlLoop::reset(const RobotState& x) {
  m_base.configure(x.q.r0, x.q.q0, x.u.head<3>());
  m_integrator.reset(x.q.qm.head<kArmJoints>());
  m_controller.resetCounters();
}

Status ControlLoop::tick(const RobotState& x, const ArmVector& qmdotCmd, std::int64_t tick,
                         ControlOutput& out) {
  m_integrator.setCommand(qmdotCmd, m_jointRateLimit);
  const Status st = m_controller.step(x, baseReference(tick), m_integrator.qmStar(),
                                      m_integrator.qmdotStar(), out);
  m_integrator.advance(m_dt);
  return st;
}

BaseReference ControlLoop::baseReference(std::int64_t tick) const {
  return m_base.at(static_cast<double>(tick) * m_dt);
}

}  // namespace syncarm::gnc
