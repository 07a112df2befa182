// Joints specialized to their axis (fsw/model/joint_axis.hpp) against the
// reference path of the same algorithms (specializeJoints(model, false)):
// the same doubles to the bit on random states, for the servicer (joints
// about +x, -z, +z) and a chain about +-y with an unaligned and a rotated
// joint among them; and which joints get which kind.

#include <cstring>

#include "tests/unit/fsw/model/model_fixtures.hpp"

namespace syncarm::model::test {
namespace {

/// Same bytes: even the sign of a zero must agree.
template <class A, class B>
bool sameBits(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  using Plain = typename A::PlainObject;
  const Plain pa = a;
  const Plain pb = b;
  return pa.rows() == pb.rows() && pa.cols() == pb.cols() &&
         std::memcmp(pa.data(), pb.data(), sizeof(double) * pa.size()) == 0;
}

RobotModel referenceOf(const RobotModel& m) {
  RobotModel g = m;
  specializeJoints(g, false);
  return g;
}

/// A chain about +y, -y, (0 1 1)/sqrt 2 (unaligned), +z on a rotated placement, and -x.
RobotModel mixedChain() {
  std::string links = rodLink("base", "l1", 0.5, "0 1 0", 3.0, 1.0, 0.2) +
                      rodLink("l1", "l2", 1.0, "0 -1 0", 2.0, 0.8, 0.1) +
                      rodLink("l2", "l3", 0.8, "0 1 1", 1.5, 0.6, 0.05);
  // +z, but its placement is rotated: stays generic.
  links +=
      "<joint name=\"j_l4\" type=\"revolute\"><parent link=\"l3\"/><child link=\"l4\"/>"
      "<origin xyz=\"0.6 0 0\" rpy=\"0.3 0 0\"/><axis xyz=\"0 0 1\"/></joint>"
      "<link name=\"l4\"><inertial><origin xyz=\"0.2 0.01 0\"/><mass value=\"1\"/>"
      "<inertia ixx=\"0.01\" ixy=\"0.001\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"/>"
      "</inertial></link>";
  links += rodLink("l4", "l5", 0.4, "-1 0 0", 1.0, 0.5, 0.03);
  return loadText(robotXml(links));
}

TEST(JointAxis, KindsFollowTheAxisAndThePlacement) {
  const RobotModel s = loadServicer();
  const JointKind kx = JointKind::kAxisX;
  const JointKind kz = JointKind::kAxisZ;
  const JointKind expect[] = {kx, kz, kx, kz, kx, kz, kx};
  const double sign[] = {1, -1, 1, 1, 1, 1, 1};
  ASSERT_EQ(s.n, 7);
  for (int i = 1; i <= 7; ++i) {
    EXPECT_EQ(s.jointKind[i], expect[i - 1]) << "joint " << i;
    EXPECT_EQ(s.axisSign[i], sign[i - 1]) << "joint " << i;
  }
  const RobotModel m = mixedChain();
  EXPECT_EQ(m.jointKind[1], JointKind::kAxisY);
  EXPECT_EQ(m.jointKind[2], JointKind::kAxisY);
  EXPECT_EQ(m.axisSign[2], -1.0);
  EXPECT_EQ(m.jointKind[3], JointKind::kGeneric);  // unaligned axis
  EXPECT_EQ(m.jointKind[4], JointKind::kGeneric);  // rotated placement
  EXPECT_EQ(m.jointKind[5], JointKind::kAxisX);
  EXPECT_EQ(m.axisSign[5], -1.0);
  const RobotModel g = referenceOf(s);
  for (int i = 1; i <= 7; ++i) EXPECT_EQ(g.jointKind[i], JointKind::kGeneric);
}

void expectSameAsReference(const RobotModel& m, std::uint64_t seed) {
  const RobotModel g = referenceOf(m);
  RobotData d(m);
  RobotData dg(g);
  Rng rng(seed);
  for (int trial = 0; trial < 200; ++trial) {
    const Configuration q = randomConfiguration(m, rng);
    const VectorU u = randomVector(m, rng, trial % 4 == 0 ? 0.0 : 1.0);  // also from rest
    const VectorU a = randomVector(m, rng, 1.0);
    const VectorU tau = randomVector(m, rng, 20.0);
    // The plant's and the controller's results: every byte.
    ASSERT_TRUE(sameBits(aba(m, d, q, u, tau), aba(g, dg, q, u, tau))) << "aba, trial " << trial;
    ASSERT_TRUE(sameBits(rnea(m, d, q, u, a), rnea(g, dg, q, u, a))) << "rnea, trial " << trial;
    // Matrices and poses: every value (an exact zero may differ in sign only).
    forwardKinematics(m, d, q);
    forwardKinematics(g, dg, q);
    for (int i = 0; i <= m.n; ++i) {
      ASSERT_TRUE((d.oMi[i].R.array() == dg.oMi[i].R.array()).all()) << "oMi " << i;
      ASSERT_TRUE((d.oMi[i].p.array() == dg.oMi[i].p.array()).all()) << "oMi " << i;
    }
    ASSERT_TRUE((crba(m, d, q).array() == crba(g, dg, q).array()).all()) << "crba";
    ASSERT_TRUE((coriolisMatrix(m, d, q, u).array() == coriolisMatrix(g, dg, q, u).array()).all())
        << "coriolis";
    ASSERT_TRUE((eeJacobian(m, d, q).array() == eeJacobian(g, dg, q).array()).all()) << "jacobian";
  }
}

TEST(JointAxis, ServicerEqualsTheReferencePathToTheBit) { expectSameAsReference(loadServicer(), 21); }

TEST(JointAxis, MixedChainEqualsTheReferencePathToTheBit) { expectSameAsReference(mixedChain(), 22); }

}  // namespace
}  // namespace syncarm::model::test
