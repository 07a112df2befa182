#include "sim/plant/plant.hpp"

#include "fsw/core/assert.hpp"

namespace syncarm::sim {

void perturbInertias(model::RobotModel& model,
                     const std::array<double, model::kMaxBodies>& massFactor,
                     const std::array<double, model::kMaxBodies>& inertiaFactor) {
  for (int i = 0; i <= model.n; ++i) {
    const model::Inertia& I = model.inertia[static_cast<std::size_t>(i)];
    const Eigen::Vector3d c = I.h / I.m;
    const Eigen::Matrix3d cx = model::skew(c);
    const Eigen::Matrix3d Ic = I.Io + I.m * cx * cx;  // about the CoM
    const auto k = static_cast<std::size_t>(i);
    model.inertia[k] = model::Inertia::fromCom(I.m * massFactor[k], c, Ic * inertiaFactor[k]);
  }
}

void Plant::configure(const model::RobotModel& model, const Eigen::Vector3d& targetInertia,
                      int substeps) {
  SYNCARM_ASSERT(substeps >= 1);
  m_model = model;
  m_data.emplace(m_model);
  m_targetInertia = targetInertia;
  m_substeps = substeps;
  m_state.q = model::Configuration::zero(m_model);
  m_state.u = model::VectorU::Zero(m_model.dof());
}

Plant::Derivative Plant::derivative(const model::Configuration& q, const model::VectorU& u,
                                    const model::VectorU& tau) {
  Derivative d;
  d.r0dot = u.segment<3>(3);
  d.q0dot = model::quaternionRate(q.q0, u.head<3>());
  d.qmdot = u.tail(m_model.n);
  d.udot = model::aba(m_model, *m_data, q, u, tau);
  return d;
}

void Plant::rk4(const model::VectorU& tau, double h) {
  const model::Configuration& q = m_state.q;
  const model::VectorU& u = m_state.u;
  auto stage = [&](const Derivative& d, double a, model::Configuration& qs, model::VectorU& us) {
    qs.r0 = q.r0 + a * d.r0dot;
    qs.q0.coeffs() = q.q0.coeffs() + a * d.q0dot;
    qs.q0.normalize();  // the dynamics are evaluated on the unit sphere
    qs.qm = q.qm + a * d.qmdot;
    us = u + a * d.udot;
  };
  model::Configuration qs = q;
  model::VectorU us = u;
  const Derivative k1 = derivative(q, u, tau);
  stage(k1, 0.5 * h, qs, us);
  const Derivative k2 = derivative(qs, us, tau);
  stage(k2, 0.5 * h, qs, us);
  const Derivative k3 = derivative(qs, us, tau);
  stage(k3, h, qs, us);
  const Derivative k4 = derivative(qs, us, tau);
  const double w = h / 6.0;
  m_state.q.r0 += w * (k1.r0dot + 2.0 * k2.r0dot + 2.0 * k3.r0dot + k4.r0dot);
  m_state.q.q0.coeffs() += w * (k1.q0dot + 2.0 * k2.q0dot + 2.0 * k3.q0dot + k4.q0dot);
  m_state.q.q0.normalize();
  m_state.q.qm += w * (k1.qmdot + 2.0 * k2.qmdot + 2.0 * k3.qmdot + k4.qmdot);
  m_state.u += w * (k1.udot + 2.0 * k2.udot + 2.0 * k3.udot + k4.udot);
}

void Plant::step(const model::VectorU& tau, double dt) {
  SYNCARM_ASSERT(tau.size() == m_model.dof());
  const double h = dt / m_substeps;
  for (int i = 0; i < m_substeps; ++i) {
    rk4(tau, h);
    m_state.target = model::stepTargetRk4(m_targetInertia, m_state.target, h);
  }
}

}  // namespace syncarm::sim
