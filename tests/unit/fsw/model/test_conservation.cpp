// Free motion of the servicer (tau = 0): linear and angular momentum and
// kinetic energy are conserved over 100 s of RK4 at 1 ms.

#include "tests/unit/fsw/model/model_fixtures.hpp"

namespace syncarm::model::test {
namespace {

TEST(Conservation, FreeMotionConservesMomentumAndEnergyOver100s) {
  const RobotModel m = loadServicer();
  RobotData d(m);
  State s{Configuration::zero(m), VectorU::Zero(m.dof())};
  const double nominal[7] = {0.1, 4.97, -0.2, 3.66, 0.3, 1.31, 0.0};
  for (int i = 0; i < 7; ++i) s.q.qm[i] = nominal[i];
  s.q.q0 = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  s.q.r0 << 0.0, 0.0, -5.0;
  s.u << 0.02, -0.01, 0.03, 0.01, 0.0, -0.02, 0.05, -0.04, 0.03, 0.06, -0.05, 0.04, 0.08;
  const Momentum start = momentum(m, d, s.q, s.u);
  // Kinetic energy by a second route: u' H u / 2.
  EXPECT_NEAR(start.kineticEnergy, 0.5 * s.u.dot(crba(m, d, s.q) * s.u), 1e-12 * start.kineticEnergy);
  const VectorU tau = VectorU::Zero(m.dof());
  double worstP = 0, worstL = 0, worstE = 0;
  for (int step = 1; step <= 100000; ++step) {
    s = stepRk4(m, d, s, tau, 1e-3);
    if (step % 1000 != 0) continue;
    const Momentum now = momentum(m, d, s.q, s.u);
    worstP = std::max(worstP, (now.linear - start.linear).norm() / start.linear.norm());
    worstL = std::max(worstL, (now.angular - start.angular).norm() / start.angular.norm());
    worstE = std::max(worstE, std::abs(now.kineticEnergy - start.kineticEnergy) / start.kineticEnergy);
  }
  EXPECT_LT(worstP, 1e-9);
  EXPECT_LT(worstL, 1e-9);
  EXPECT_LT(worstE, 1e-9);
  // The arm really moved: this is not a trivially static case.
  EXPECT_GT((s.q.qm - VectorJ::Map(nominal, 7)).norm(), 1.0);
  RecordProperty("worst_relative_momentum_error", std::to_string(worstP));
  RecordProperty("worst_relative_energy_error", std::to_string(worstE));
}

}  // namespace
}  // namespace syncarm::model::test
