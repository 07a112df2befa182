// The plant against conservation laws (torque-free), the target's major-axis
// spin, and the mismatch perturbation.

#include <gtest/gtest.h>

#include <numbers>

#include "fsw/model/urdf_loader.hpp"
#include "sim/plant/plant.hpp"

namespace syncarm::sim {
namespace {

model::RobotModel servicer() {
  model::RobotModel m;
  EXPECT_TRUE(model::loadUrdfFile("sim/models/servicer.urdf", m).ok());
  return m;
}

PlantState movingState(const model::RobotModel& m) {
  PlantState s;
  s.q = model::Configuration::zero(m);
  s.q.r0 = Eigen::Vector3d(0.1, -0.2, -5.0);
  s.q.q0 = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, -1).normalized()));
  s.q.qm << 0.1, 4.9, 0.2, 3.6, -0.1, 1.3, 0.3;
  s.u = model::VectorU::Zero(m.dof());
  s.u << 0.02, -0.01, 0.03, 0.01, 0.0, -0.02, 0.05, -0.04, 0.03, 0.06, -0.05, 0.04, 0.08;
  s.target.w = Eigen::Vector3d(0.0, 0.0, 0.05);
  return s;
}

TEST(Plant, TorqueFreeMotionConservesMomentumAndEnergy) {
  const model::RobotModel m = servicer();
  Plant p;
  p.configure(m, Eigen::Vector3d(98.8, 48.8, 105.0));
  p.reset(movingState(m));
  model::RobotData data(m);
  const model::Momentum m0 = model::momentum(m, data, p.state().q, p.state().u);
  const model::VectorU zero = model::VectorU::Zero(m.dof());
  for (int k = 0; k < 2000; ++k) p.step(zero, 0.01);  // 20 s
  const model::Momentum m1 = model::momentum(m, data, p.state().q, p.state().u);
  EXPECT_LT((m1.linear - m0.linear).norm(), 1e-9 * (1.0 + m0.linear.norm()));
  EXPECT_LT((m1.angular - m0.angular).norm(), 1e-8 * (1.0 + m0.angular.norm()));
  EXPECT_NEAR(m1.kineticEnergy, m0.kineticEnergy, 1e-8 * m0.kineticEnergy);
  EXPECT_NEAR(p.state().q.q0.norm(), 1.0, 1e-15);
}

TEST(Plant, TargetSpinsAboutItsMajorAxisAtConstantRate) {
  const model::RobotModel m = servicer();
  Plant p;
  p.configure(m, Eigen::Vector3d(98.8, 48.8, 105.0));
  PlantState s = movingState(m);
  s.u.setZero();
  p.reset(s);
  for (int k = 0; k < 1000; ++k) p.step(model::VectorU::Zero(m.dof()), 0.01);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(0.05 * 10.0, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(p.state().target.q.angularDistance(expected), 0.0, 1e-10);
  EXPECT_TRUE(p.state().target.w.isApprox(Eigen::Vector3d(0, 0, 0.05), 1e-14));
}

TEST(Plant, ConstantJointTorqueFromRestMatchesTheInitialAcceleration) {
  // Over a short interval q(t) ~ q0 + udot0 t^2 / 2: a check of the RK4 wiring.
  const model::RobotModel m = servicer();
  Plant p;
  p.configure(m, Eigen::Vector3d(98.8, 48.8, 105.0));
  PlantState s = movingState(m);
  s.u.setZero();
  p.reset(s);
  model::VectorU tau = model::VectorU::Zero(m.dof());
  tau(9) = 5.0;
  model::RobotData data(m);
  const model::VectorU udot0 = model::aba(m, data, s.q, s.u, tau);
  p.step(tau, 1e-3);
  const double dq = p.state().q.qm(3) - s.q.qm(3);
  EXPECT_NEAR(dq, 0.5 * udot0(9) * 1e-6, 1e-3 * std::abs(0.5 * udot0(9) * 1e-6));
}

TEST(Perturbation, ScalesMassAndInertiaAboutTheComKeepingTheCom) {
  model::RobotModel m = servicer();
  const model::RobotModel ref = m;
  std::array<double, model::kMaxBodies> ones{}, mf{}, inf{};
  ones.fill(1.0);
  mf.fill(1.1);
  inf.fill(0.9);
  perturbInertias(m, ones, ones);
  for (int i = 0; i <= m.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_NEAR(m.inertia[k].m, ref.inertia[k].m, 1e-12);
    EXPECT_TRUE(m.inertia[k].Io.isApprox(ref.inertia[k].Io, 1e-12));
  }
  perturbInertias(m, mf, inf);
  for (int i = 0; i <= m.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_NEAR(m.inertia[k].m, 1.1 * ref.inertia[k].m, 1e-12);
    EXPECT_TRUE(
        (m.inertia[k].h / m.inertia[k].m).isApprox(ref.inertia[k].h / ref.inertia[k].m, 1e-12));
  }
  // The base's inertia is about its CoM: it scales directly.
  EXPECT_TRUE(m.inertia[0].Io.isApprox(0.9 * ref.inertia[0].Io, 1e-12));
  EXPECT_NEAR(m.totalMass(), 1.1 * ref.totalMass(), 1e-9);
}

}  // namespace
}  // namespace syncarm::sim
