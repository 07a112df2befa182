// The EE Jacobian against central finite differences of forward kinematics.

#include "tests/unit/fsw/model/model_fixtures.hpp"

namespace syncarm::model::test {
namespace {

/// Rotation vector of R (log map), for small rotations.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// d(EE twist)/du_k by moving the configuration along the k-th unit velocity.
Vector6 finiteDifferenceColumn(const RobotModel& m, RobotData& d, const Configuration& q, int k) {
  const double h = 1e-6;
  VectorU e = VectorU::Zero(m.dof());
  e[k] = 1.0;
  const Transform plus = forwardKinematics(m, d, advance(q, e, h));
  const Transform minus = forwardKinematics(m, d, advance(q, e, -h));
  Vector6 col;
  col.head<3>() = rotationVector(plus.R * minus.R.transpose()) / (2 * h);
  col.tail<3>() = (plus.p - minus.p) / (2 * h);
  return col;
}

TEST(Kinematics, JacobianMatchesFiniteDifferencesOfFk) {
  const RobotModel m = loadServicer();
  RobotData d(m);
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Configuration q = randomConfiguration(m, rng);
    const Jacobian6U J = eeJacobian(m, d, q);
    for (int k = 0; k < m.dof(); ++k) {
      const Vector6 fd = finiteDifferenceColumn(m, d, q, k);
      EXPECT_LT((J.col(k) - fd).norm(), 1e-7) << "trial " << trial << " column " << k;
    }
  }
}

TEST(Kinematics, PlanarTwoLinkFkIsClosedForm) {
  const RobotModel m = loadText(robotXml(rodLink("base", "l1", 0.0, "0 0 1", 2, 1.0, 0.2) +
                                         rodLink("l1", "l2", 1.0, "0 0 1", 1, 0.7, 0.1) +
                                         "<joint name=\"tip\" type=\"fixed\"><parent link=\"l2\"/>"
                                         "<child link=\"tool\"/><origin xyz=\"0.7 0 0\"/></joint>"
                                         "<link name=\"tool\"/>"));
  RobotData d(m);
  Configuration q = Configuration::zero(m);
  q.qm << 0.4, -1.1;
  const Transform& ee = forwardKinematics(m, d, q);
  EXPECT_NEAR(ee.p.x(), std::cos(0.4) + 0.7 * std::cos(0.4 - 1.1), 1e-14);
  EXPECT_NEAR(ee.p.y(), std::sin(0.4) + 0.7 * std::sin(0.4 - 1.1), 1e-14);
  EXPECT_NEAR(std::atan2(ee.R(1, 0), ee.R(0, 0)), 0.4 - 1.1, 1e-14);
}

}  // namespace
}  // namespace syncarm::model::test
