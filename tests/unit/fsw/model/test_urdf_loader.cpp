// The URDF loader: the servicer of SPEC §3, and every class of bad URDF
// rejected with its own status and a message naming the element.

#include <cmath>
#include <cstring>

#include "fsw/core/units.hpp"
#include "tests/support/test_names.hpp"
#include "tests/unit/fsw/model/model_fixtures.hpp"

namespace syncarm::model::test {
namespace {

using core::kRadPerDeg;

TEST(UrdfLoader, ServicerMatchesSpec) {
  const RobotModel m = loadServicer();
  ASSERT_EQ(m.n, 7);
  EXPECT_NEAR(m.totalMass(), 750.0 + 10 + 8 + 25 + 8 + 25 + 6 + 6, 1e-12);
  EXPECT_NEAR(m.inertia[0].Io(0, 0), 250.0, 1e-12);
  EXPECT_NEAR(m.inertia[0].Io(2, 2), 320.0, 1e-12);
  EXPECT_STREQ(m.eeName.data(), "ee");
  EXPECT_NEAR(m.jointPlacement[1].p.x(), 0.75, 1e-12);  // mount on the +X face
  EXPECT_NEAR(m.limits[1].effort, 100.0, 1e-12);
}

TEST(UrdfLoader, ZeroConfigurationIsStraightAlongXWithReach) {
  const RobotModel m = loadServicer();
  RobotData d(m);
  const Transform& ee = forwardKinematics(m, d, Configuration::zero(m));
  EXPECT_NEAR((ee.p - Eigen::Vector3d(0.75 + 5.10, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((ee.R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(UrdfLoader, NominalConfigurationIsATentPointingAlongXb) {
  // Eq. 15: qm = [0, 285, 0, 210, 0, 75, 0] deg.
  const RobotModel m = loadServicer();
  RobotData d(m);
  Configuration q = Configuration::zero(m);
  const double nominal[7] = {0, 285, 0, 210, 0, 75, 0};
  for (int i = 0; i < 7; ++i) q.qm[i] = nominal[i] * kRadPerDeg;
  const Transform& ee = forwardKinematics(m, d, q);
  const Eigen::Vector3d approach = ee.R.col(0);
  EXPECT_LT(std::acos(std::min(1.0, approach.dot(Eigen::Vector3d::UnitX()))), 1.0 * kRadPerDeg);
  const Eigen::Vector3d fromMount = ee.p - Eigen::Vector3d(0.75, 0, 0);
  EXPECT_NEAR(fromMount.norm(), 1.8, 0.05);
  EXPECT_NEAR(fromMount.y(), 0.0, 1e-9);
  // The elbow (joint 4) is the tent's apex, off the X axis.
  EXPECT_GT(std::abs(d.oMi[4].p.y()), 2.0);
}

TEST(UrdfLoader, BaseFrameIsShiftedToTheCentreOfMass) {
  // A base whose inertial origin is off its link frame, plus a fixed add-on.
  const std::string xml =
      "<robot name=\"t\"><link name=\"base\"><inertial><origin xyz=\"0.2 0 0\"/><mass value=\"100\"/>"
      "<inertia ixx=\"10\" ixy=\"0\" ixz=\"0\" iyy=\"12\" iyz=\"0\" izz=\"14\"/></inertial></link>" +
      rodLink("base", "l1", 1.0, "0 0 1", 5.0, 1.0, 0.5) + "</robot>";
  const RobotModel m = loadText(xml);
  EXPECT_NEAR(m.baseInRootLink.p.x(), 0.2, 1e-12);
  EXPECT_NEAR(m.jointPlacement[1].p.x(), 0.8, 1e-12);
  EXPECT_NEAR(m.inertia[0].h.norm(), 0.0, 1e-12);
}

struct BadCase {
  const char* what;
  std::string xml;
  LoadStatus status;
  const char* mentions;  // the element the message must name
};

std::vector<BadCase> badCases() {
  const std::string good = rodLink("base", "l1", 0.5, "0 0 1", 5, 1, 0.5);
  const std::string inertia = "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>";
  return {
      {"not xml", "<robot><link", LoadStatus::kXmlError, "XML"},
      {"no robot", "<model/>", LoadStatus::kNotUrdf, "robot"},
      {"unknown joint type",
       robotXml("<joint name=\"slide\" type=\"prismatic\"><parent link=\"base\"/><child link=\"l1\"/></joint>"
                "<link name=\"l1\"><inertial><mass value=\"1\"/>" + inertia + "</inertial></link>"),
       LoadStatus::kUnknownJointType, "slide"},
      {"zero mass", robotXml(rodLink("base", "l1", 0.5, "0 0 1", 0.0, 1, 0.5)), LoadStatus::kBadMass, "l1"},
      {"negative mass", robotXml(rodLink("base", "l1", 0.5, "0 0 1", -3.0, 1, 0.5)), LoadStatus::kBadMass, "l1"},
      {"inertia not positive definite",
       robotXml("<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/></joint>"
                "<link name=\"l1\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"2\" ixz=\"0\" "
                "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"),
       LoadStatus::kBadInertia, "l1"},
      {"branch", robotXml(good + rodLink("base", "l2", 0.5, "0 0 1", 5, 1, 0.5)), LoadStatus::kBranch, "base"},
      {"missing parent", robotXml(rodLink("ghost", "l1", 0.5, "0 0 1", 5, 1, 0.5)), LoadStatus::kMissingParent, "ghost"},
      {"missing child",
       robotXml("<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"nowhere\"/></joint>"),
       LoadStatus::kMissingChild, "nowhere"},
      {"massless moving link",
       robotXml("<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/></joint><link name=\"l1\"/>"),
       LoadStatus::kBadMass, "l1"},
      {"zero axis", robotXml(rodLink("base", "l1", 0.5, "0 0 0", 5, 1, 0.5)), LoadStatus::kZeroAxis, "j_l1"},
      {"bad number", robotXml(rodLink("base", "l1", 0.5, "0 zero 1", 5, 1, 0.5)), LoadStatus::kBadNumber, "j_l1"},
      {"no joints", robotXml(""), LoadStatus::kNoJoints, "base"},
      {"duplicate link", robotXml(good + "<link name=\"l1\"/>"), LoadStatus::kDuplicateName, "l1"},
      {"disconnected", robotXml(good + "<link name=\"stray\"/>"), LoadStatus::kSeveralRoots, "stray"},
      {"missing mass", robotXml("<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/></joint>"
                                "<link name=\"l1\"><inertial>" + inertia + "</inertial></link>"),
       LoadStatus::kMissingAttribute, "l1"},
  };
}

TEST(UrdfLoader, BadUrdfsAreRejectedWithTheirStatusAndElement) {
  for (const BadCase& c : badCases()) {
    RobotModel m;
    const LoadResult r = loadUrdfString(c.xml.c_str(), m);
    EXPECT_EQ(r.status, c.status) << c.what << ": " << r.message.data();
    EXPECT_NE(std::strstr(r.message.data(), c.mentions), nullptr) << c.what << ": " << r.message.data();
    EXPECT_EQ(m.n, 0) << c.what;
  }
}

TEST(UrdfLoader, MissingFileIsAFileError) {
  RobotModel m;
  const LoadResult r = loadUrdfFile("/nonexistent/robot.urdf", m);
  EXPECT_EQ(r.status, LoadStatus::kFileError);
  EXPECT_NE(std::strstr(r.message.data(), "/nonexistent/robot.urdf"), nullptr);
}

TEST(UrdfLoader, TooManyJointsIsRejected) {
  std::string links;
  std::string parent = "base";
  for (int i = 0; i <= kMaxJoints; ++i) {
    const std::string name = syncarm::test::prefixed("l", std::to_string(i));
    links += rodLink(parent, name, 0.5, "0 0 1", 1, 0.5, 0.1);
    parent = name;
  }
  RobotModel m;
  EXPECT_EQ(loadUrdfString(robotXml(links).c_str(), m).status, LoadStatus::kTooManyJoints);
}

TEST(UrdfLoader, FixedLinksAreLumpedAndTheLastIsTheEe) {
  // Base - fixed mount (2 kg) - revolute link - fixed tool (1 kg): one joint, lumped masses.
  const std::string xml = robotXml(
      "<joint name=\"mount\" type=\"fixed\"><parent link=\"base\"/><child link=\"m\"/><origin xyz=\"1 0 0\"/></joint>"
      "<link name=\"m\"><inertial><mass value=\"2\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>" +
      rodLink("m", "l1", 0.5, "0 0 1", 5, 1, 0.5) +
      "<joint name=\"tool\" type=\"fixed\"><parent link=\"l1\"/><child link=\"t\"/><origin xyz=\"1 0 0\" rpy=\"0 0 1.5707963267948966\"/></joint>"
      "<link name=\"t\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>");
  const RobotModel m = loadText(xml);
  ASSERT_EQ(m.n, 1);
  EXPECT_NEAR(m.inertia[0].m, 102.0, 1e-12);
  EXPECT_NEAR(m.inertia[1].m, 6.0, 1e-12);
  EXPECT_STREQ(m.eeName.data(), "t");
  RobotData d(m);
  const Transform& ee = forwardKinematics(m, d, Configuration::zero(m));
  // Base CoM moved 2/102 m towards the mount: the EE is 2.5 m from the root link frame.
  EXPECT_NEAR(ee.p.x(), 2.5 - 2.0 / 102.0, 1e-12);
  EXPECT_NEAR(ee.R(1, 0), 1.0, 1e-12);  // tool x axis along base y
}

}  // namespace
}  // namespace syncarm::model::test
