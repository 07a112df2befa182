#include "fsw/gnc/controller.hpp"

#include <cmath>

namespace syncarm::gnc {

Eigen::Vector3d attitudeError(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q0Star) {
  const Eigen::Quaterniond qe = q0.conjugate() * q0Star;
  // The shorter of the two equivalent rotations (q and -q).
  const double s = qe.w() < 0.0 ? -2.0 : 2.0;
  return s * qe.vec();
}

Status FeedbackLinearizationController::configure(const model::RobotModel& model,
                                                  const ControllerGains& gains,
                                                  const ActuatorLimits& limits) {
  if (model.n != kArmJoints) return Status::kBadArgument;
  m_model = &model;
  m_data.emplace(model);
  m_gains = gains;
  m_limits = limits;
  m_counters = {};
  return Status::kOk;
}

void FeedbackLinearizationController::pdAccelerations(const RobotState& x,
                                                      const BaseReference& base,
                                                      const ArmVector& qmStar,
                                                      const ArmVector& qmdotStar,
                                                      ControlOutput& out) const {
  out.attitudeError = attitudeError(x.q.q0, base.q0);
  // w0* is given in B*; expressed in B it is R(q_e) w0*.
  const Eigen::Quaterniond qe = x.q.q0.conjugate() * base.q0;
  const Eigen::Vector3d w0Star = qe * base.w0;
  out.accelCmd.resize(kDof);
  out.accelCmd.segment<3>(0) =
      m_gains.baseKp * out.attitudeError + m_gains.baseKd * (w0Star - x.u.segment<3>(0));
  out.accelCmd.segment<3>(3) =
      m_gains.baseKp * (base.r0 - x.q.r0) + m_gains.baseKd * (base.r0dot - x.u.segment<3>(3));
  out.accelCmd.segment<kArmJoints>(6) =
      m_gains.armKp * (qmStar - x.q.qm) + m_gains.armKd * (qmdotStar - x.u.segment<kArmJoints>(6));
}

Status FeedbackLinearizationController::step(const RobotState& x, const BaseReference& base,
                                             const ArmVector& qmStar, const ArmVector& qmdotStar,
                                             ControlOutput& out) {
  out.tau = model::VectorU::Zero(kDof);
  out.saturated = false;
  if (m_model == nullptr) return Status::kNotConfigured;
  if (x.q.qm.size() != kArmJoints || x.u.size() != kDof || !x.u.allFinite() ||
      !x.q.qm.allFinite() || !x.q.r0.allFinite() || !x.q.q0.coeffs().allFinite()) {
    return Status::kBadArgument;
  }
  pdAccelerations(x, base, qmStar, qmdotStar, out);
  // H a + C u is exactly inverse dynamics at udot = a: one RNEA pass
  // (RBDA §5.3) instead of CRBA + the convective term (a unit test checks both).
  out.tau = model::rnea(*m_model, *m_data, x.q, x.u, out.accelCmd);
  out.saturated = saturate(m_limits, out.tau, m_counters);
  return Status::kOk;
}

}  // namespace syncarm::gnc
