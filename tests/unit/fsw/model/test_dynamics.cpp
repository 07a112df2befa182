// H, C u, C and udot of the servicer against second algorithms and
// analytic cases.

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "tests/unit/fsw/model/model_fixtures.hpp"

namespace syncarm::model::test {
namespace {

double relative(const VectorU& a, const VectorU& b) { return (a - b).norm() / b.norm(); }

TEST(Dynamics, InertiaMatrixIsSymmetricPositiveDefinite) {
  const RobotModel m = loadServicer();
  RobotData d(m);
  Rng rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const MatrixU H = crba(m, d, randomConfiguration(m, rng));
    EXPECT_LT((H - H.transpose()).norm(), 1e-12 * H.norm());
    Eigen::SelfAdjointEigenSolver<MatrixU> eig(H);
    EXPECT_GT(eig.eigenvalues()(0), 0.0);
  }
}

TEST(Dynamics, CrbaColumnsEqualRneaOfUnitAccelerations) {
  // Second algorithm: with u = 0, rnea(q, 0, e_k) is the k-th column of H.
  const RobotModel m = loadServicer();
  RobotData d(m);
  Rng rng(2);
  for (int trial = 0; trial < 10; ++trial) {
    const Configuration q = randomConfiguration(m, rng);
    const MatrixU H = crba(m, d, q);
    const VectorU zero = VectorU::Zero(m.dof());
    for (int k = 0; k < m.dof(); ++k) {
      VectorU e = VectorU::Zero(m.dof());
      e[k] = 1.0;
      const VectorU col = rnea(m, d, q, zero, e);
      EXPECT_LT((col - H.col(k)).norm(), 1e-12 * H.norm()) << "column " << k;
    }
  }
}

TEST(Dynamics, AbaEqualsInverseOfHTimesTauMinusCu) {
  const RobotModel m = loadServicer();
  RobotData d(m);
  Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Configuration q = randomConfiguration(m, rng);
    const VectorU u = randomVector(m, rng, 0.5);
    const VectorU tau = randomVector(m, rng, 20.0);
    const VectorU Cu = nonlinearEffects(m, d, q, u);
    const MatrixU H = crba(m, d, q);
    const VectorU expected = H.partialPivLu().solve(tau - Cu);
    const VectorU udot = aba(m, d, q, u, tau);
    EXPECT_LT(relative(udot, expected), 1e-10) << "trial " << trial;
    // And back: rnea of the ABA result returns tau.
    EXPECT_LT(relative(rnea(m, d, q, u, udot), tau), 1e-10);
  }
}

TEST(Dynamics, CoriolisMatrixReproducesCuAndHdotMinus2CIsSkew) {
  const RobotModel m = loadServicer();
  RobotData d(m);
  Rng rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const Configuration q = randomConfiguration(m, rng);
    const VectorU u = randomVector(m, rng, 0.5);
    const VectorU Cu = nonlinearEffects(m, d, q, u);
    const MatrixU C = coriolisMatrix(m, d, q, u);
    const MatrixU Hc = d.H;
    EXPECT_LT(relative(C * u, Cu), 1e-10);
    EXPECT_LT((Hc - crba(m, d, q)).norm(), 1e-10 * Hc.norm());
    // dH/dt along u by central differences of H(q(t)).
    const double h = 1e-5;
    const MatrixU Hplus = crba(m, d, advance(q, u, h));
    const MatrixU Hminus = crba(m, d, advance(q, u, -h));
    const MatrixU Hdot = (Hplus - Hminus) / (2 * h);
    const MatrixU N = Hdot - 2 * C;
    EXPECT_LT((N + N.transpose()).norm(), 1e-6 * Hdot.norm()) << "trial " << trial;
  }
}

TEST(Dynamics, CuMatchesFiniteDifferencesOfTheLagrangian) {
  // Lagrange: C u = dH/dt u - dT/dq (T = u'Hu/2), in the base's own coordinates
  // where q moves along u. Checked on joint rows, whose coordinates are plain angles.
  const RobotModel m = loadServicer();
  RobotData d(m);
  Rng rng(5);
  const Configuration q = randomConfiguration(m, rng);
  VectorU u = randomVector(m, rng, 0.5);
  const VectorU Cu = nonlinearEffects(m, d, q, u);
  const double h = 1e-5;
  // crba returns a reference into d: take each product before the next call.
  const VectorU Hu_plus = crba(m, d, advance(q, u, h)) * u;
  const VectorU Hu_minus = crba(m, d, advance(q, u, -h)) * u;
  const VectorU Hdu = (Hu_plus - Hu_minus) / (2 * h);
  for (int j = 0; j < m.n; ++j) {
    Configuration qp = q, qn = q;
    qp.qm[j] += h;
    qn.qm[j] -= h;
    const double dT = (0.5 * u.dot(crba(m, d, qp) * u) - 0.5 * u.dot(crba(m, d, qn) * u)) / (2 * h);
    EXPECT_NEAR(Cu[6 + j], Hdu[6 + j] - dT, 1e-6 * Cu.norm()) << "joint " << j;
  }
}

TEST(Dynamics, SingleLinkOnAFixedBaseIsAnalytic) {
  // One rod about z: H_mm = Izz + m lc^2; spinning at qd, the base must pull
  // the link's CoM inwards with m lc qd^2 to stay put.
  const double mass = 3.0, length = 0.8, izz = 0.2, lc = length / 2;
  const RobotModel m = loadText(robotXml(rodLink("base", "l1", 0.0, "0 0 1", mass, length, izz)));
  RobotData d(m);
  Configuration q = Configuration::zero(m);
  q.qm[0] = 0.6;
  const MatrixU H = crba(m, d, q);
  EXPECT_NEAR(H(6, 6), izz + mass * lc * lc, 1e-12);
  VectorU u = VectorU::Zero(m.dof());
  u[6] = 1.5;
  const VectorU Cu = nonlinearEffects(m, d, q, u);
  EXPECT_NEAR(Cu[6], 0.0, 1e-12);
  const Eigen::Vector3d inwards(-std::cos(0.6), -std::sin(0.6), 0.0);
  EXPECT_LT((Cu.segment<3>(3) - mass * lc * 1.5 * 1.5 * inwards).norm(), 1e-12);
}

TEST(Dynamics, PlanarTwoLinkArmMatchesClosedFormH) {
  const double m1 = 2.0, l1 = 1.0, I1 = 0.2, m2 = 1.0, l2 = 0.7, I2 = 0.1;
  const double lc1 = l1 / 2, lc2 = l2 / 2;
  const RobotModel m = loadText(robotXml(rodLink("base", "l1", 0.0, "0 0 1", m1, l1, I1) +
                                         rodLink("l1", "l2", l1, "0 0 1", m2, l2, I2)));
  RobotData d(m);
  Configuration q = Configuration::zero(m);
  q.qm << 0.3, 1.2;
  const MatrixU H = crba(m, d, q);
  const double c2 = std::cos(1.2), s2 = std::sin(1.2);
  EXPECT_NEAR(H(6, 6), m1 * lc1 * lc1 + I1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I2, 1e-12);
  EXPECT_NEAR(H(6, 7), m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2, 1e-12);
  EXPECT_NEAR(H(7, 7), m2 * lc2 * lc2 + I2, 1e-12);
  // Convective terms with the base at rest: the textbook Coriolis/centrifugal torques.
  VectorU u = VectorU::Zero(m.dof());
  u[6] = 0.7;
  u[7] = -0.4;
  const VectorU Cu = nonlinearEffects(m, d, q, u);
  const double k = m2 * l1 * lc2 * s2;
  EXPECT_NEAR(Cu[6], -k * (2 * u[6] * u[7] + u[7] * u[7]), 1e-12);
  EXPECT_NEAR(Cu[7], k * u[6] * u[6], 1e-12);
}

}  // namespace
}  // namespace syncarm::model::test
