#include "fsw/app/guidance_task.hpp"

#include "fsw/app/app_events.hpp"
#include "fsw/core/assert.hpp"
#include "fsw/gnc/ee_state.hpp"
#include "fsw/gnc/observation.hpp"

namespace syncarm::app {

void GuidanceTask::configure(const model::RobotModel& model, gnc::GuidanceLaw& law, double dt) {
  m_model = &model;
  m_data.emplace(model);
  m_law = &law;
  m_law->reset();
  m_dt = dt;
  m_x.q.qm = model::VectorJ::Zero(gnc::kArmJoints);
  m_x.u = model::VectorU::Zero(kDof);
}

void GuidanceTask::step(exec::TaskContext& ctx) noexcept {
  SYNCARM_ASSERT(m_law != nullptr);  // configure() before start(): a programming error otherwise
  const NavSample& nav = navIn.get();
  fromNav(nav, m_x);
  const gnc::EeState desired = desiredFromNav(nav);
  const gnc::EeState measured = gnc::measureEe(*m_model, *m_data, m_x);
  const gnc::Observation obs = gnc::buildObservation(m_x, measured, desired);
  const gnc::GuidanceInput in{obs, m_x, desired, measured, static_cast<double>(ctx.tick()) * m_dt};
  gnc::ArmVector cmd;
  const gnc::Status st = m_law->step(in, cmd);
  if (st != gnc::Status::kOk) {
    cmd.setZero();
    m_events.report(events::kGuidanceFailed, exec::Severity::kWarningHi,
                    static_cast<std::int32_t>(st), static_cast<std::int32_t>(ctx.tick()));
  }
  RateCommand& out = m_rates.out();
  for (int i = 0; i < gnc::kArmJoints; ++i) out.qmdot[i] = cmd(i);
  out.valid = 1.0;
}

}  // namespace syncarm::app
