// The URDF loader's <collision> solids (issue 28): the servicer's shapes are
// the flight clearance monitor's geometry contract (fsw/gnc/README.md) with
// the flight table's defaults, and a small synthetic URDF exercises every
// kind, origins, lumping on fixed joints, the base's CoM shift, meshes
// skipped and the bad cases' statuses.

#include <cmath>
#include <cstring>

#include "fsw/gnc/clearance_config.hpp"
#include "tests/unit/fsw/model/model_fixtures.hpp"

namespace syncarm::model::test {
namespace {

/// The point of a shape's frame at `local`, in the body frame.
Eigen::Vector3d at(const CollisionShape& s, const Eigen::Vector3d& local) { return s.origin.R * local + s.origin.p; }

TEST(UrdfCollision, ServicerShapesAreTheClearanceMonitorsContract) {
  const RobotModel m = loadServicer();
  const gnc::ClearanceGeometry g;  // the flight table's defaults
  ASSERT_EQ(m.n, 7);
  // Base: one box centred on the CoM (body 0's frame), axes B.
  ASSERT_EQ(m.collision[0].count, 1);
  const CollisionShape& base = m.collision[0].shape[0];
  EXPECT_EQ(base.kind, ShapeKind::kBox);
  EXPECT_EQ(base.size, Eigen::Vector3d(g.baseX, g.baseY, g.baseZ));
  EXPECT_NEAR(base.origin.p.norm(), 0.0, 1e-15);
  EXPECT_NEAR((base.origin.R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
  // The mount on the +X face.
  EXPECT_NEAR(m.jointPlacement[1].p.x(), 0.5 * g.baseX, 1e-12);
  // Link i: a cylinder of the link radius from joint i to joint i+1 (the tip).
  for (int i = 1; i <= m.n; ++i) {
    ASSERT_EQ(m.collision[i].count, i == m.n ? 2 : 1) << i;
    const CollisionShape& c = m.collision[i].shape[0];
    const Eigen::Vector3d end = i < m.n ? m.jointPlacement[i + 1].p : m.eePlacement.p;
    EXPECT_EQ(c.kind, ShapeKind::kCylinder);
    EXPECT_EQ(c.size.x(), g.linkRadius) << i;
    EXPECT_NEAR(c.size.y(), end.norm(), 1e-12) << i;
    EXPECT_NEAR((at(c, Eigen::Vector3d(0, 0, -0.5 * c.size.y()))).norm(), 0.0, 1e-12) << i;
    EXPECT_NEAR((at(c, Eigen::Vector3d(0, 0, 0.5 * c.size.y())) - end).norm(), 0.0, 1e-12) << i;
    EXPECT_STREQ(c.name.data(), ("link" + std::to_string(i)).c_str());
  }
  // The tool on link 7: radius 0.08, length 0.10 along x_EE, ending at the tip.
  const CollisionShape& tool = m.collision[7].shape[1];
  EXPECT_STREQ(tool.name.data(), "tool");
  EXPECT_EQ(tool.kind, ShapeKind::kCylinder);
  EXPECT_EQ(tool.size.x(), g.toolRadius);
  EXPECT_NEAR(tool.size.y(), g.toolLength, 1e-15);
  const Eigen::Vector3d tip = m.eePlacement.p, xEe = m.eePlacement.R.col(0);
  EXPECT_NEAR((at(tool, Eigen::Vector3d(0, 0, 0.5 * g.toolLength)) - tip).norm(), 0.0, 1e-12);
  EXPECT_NEAR((at(tool, Eigen::Vector3d(0, 0, -0.5 * g.toolLength)) - (tip - g.toolLength * xEe)).norm(), 0.0, 1e-12);
}

TEST(UrdfCollision, SyntheticUrdfEveryKindOriginsAndLumping) {
  // Base (CoM 0.2 m off its link frame) with a sphere; link l1 with a box
  // (origin rotated) and a mesh (skipped); a fixed tool link with a cylinder,
  // lumped into l1.
  const std::string xml =
      "<robot name=\"t\"><link name=\"base\"><inertial><origin xyz=\"0.2 0 0\"/><mass value=\"100\"/>"
      "<inertia ixx=\"10\" ixy=\"0\" ixz=\"0\" iyy=\"12\" iyz=\"0\" izz=\"14\"/></inertial>"
      "<collision><origin xyz=\"0.2 0.1 0\"/><geometry><sphere radius=\"0.5\"/></geometry></collision></link>"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/>"
      "<origin xyz=\"1 0 0\"/><axis xyz=\"0 0 1\"/></joint>"
      "<link name=\"l1\"><inertial><mass value=\"5\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
      "iyz=\"0\" izz=\"1\"/></inertial>"
      "<collision name=\"box\"><origin xyz=\"0.5 0 0\" rpy=\"0 0 1.5707963267948966\"/>"
      "<geometry><box size=\"1 0.2 0.3\"/></geometry></collision>"
      "<collision><geometry><mesh filename=\"l1.stl\"/></geometry></collision></link>"
      "<joint name=\"jt\" type=\"fixed\"><parent link=\"l1\"/><child link=\"t\"/><origin xyz=\"1 0 0\"/></joint>"
      "<link name=\"t\"><collision name=\"tip\"><origin xyz=\"0 0 0.1\"/>"
      "<geometry><cylinder radius=\"0.05\" length=\"0.2\"/></geometry></collision></link></robot>";
  const RobotModel m = loadText(xml);
  ASSERT_EQ(m.n, 1);
  ASSERT_EQ(m.collision[0].count, 1);
  const CollisionShape& s = m.collision[0].shape[0];
  EXPECT_EQ(s.kind, ShapeKind::kSphere);
  EXPECT_EQ(s.size, Eigen::Vector3d(0.5, 0, 0));
  EXPECT_NEAR((s.origin.p - Eigen::Vector3d(0.0, 0.1, 0)).norm(), 0.0, 1e-15);  // in B: CoM-relative
  EXPECT_STREQ(s.name.data(), "");
  ASSERT_EQ(m.collision[1].count, 2);  // box + the lumped cylinder; the mesh skipped
  const CollisionShape& b = m.collision[1].shape[0];
  EXPECT_EQ(b.kind, ShapeKind::kBox);
  EXPECT_EQ(b.size, Eigen::Vector3d(1, 0.2, 0.3));
  EXPECT_NEAR((b.origin.p - Eigen::Vector3d(0.5, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b.origin.R.col(0) - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_STREQ(b.name.data(), "box");
  const CollisionShape& c = m.collision[1].shape[1];
  EXPECT_EQ(c.kind, ShapeKind::kCylinder);
  EXPECT_EQ(c.size, Eigen::Vector3d(0.05, 0.2, 0));
  EXPECT_NEAR((c.origin.p - Eigen::Vector3d(1, 0, 0.1)).norm(), 0.0, 1e-15);
  EXPECT_STREQ(c.name.data(), "tip");
}

TEST(UrdfCollision, UrdfWithoutCollisionsLoadsWithEmptyLists) {
  const RobotModel m = loadText(robotXml(rodLink("base", "l1", 0.5, "0 0 1", 5, 1, 0.5)));
  ASSERT_EQ(m.n, 1);
  EXPECT_EQ(m.collision[0].count, 0);
  EXPECT_EQ(m.collision[1].count, 0);
}

TEST(UrdfCollision, BadCollisionsAreRejectedWithTheirStatusAndLink) {
  const auto withCollision = [](const std::string& c) {
    return robotXml("<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/></joint>"
                    "<link name=\"l1\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" "
                    "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>" + c + "</link>");
  };
  const std::string sphere = "<collision><geometry><sphere radius=\"0.1\"/></geometry></collision>";
  const struct {
    const char* what;
    std::string xml;
    LoadStatus status;
  } cases[] = {
      {"no geometry", withCollision("<collision/>"), LoadStatus::kBadGeometry},
      {"unknown geometry", withCollision("<collision><geometry><cone/></geometry></collision>"), LoadStatus::kBadGeometry},
      {"zero radius", withCollision("<collision><geometry><sphere radius=\"0\"/></geometry></collision>"), LoadStatus::kBadGeometry},
      {"negative box side", withCollision("<collision><geometry><box size=\"1 -1 1\"/></geometry></collision>"), LoadStatus::kBadGeometry},
      {"box not 3 numbers", withCollision("<collision><geometry><box size=\"1 1\"/></geometry></collision>"), LoadStatus::kBadNumber},
      {"cylinder without length", withCollision("<collision><geometry><cylinder radius=\"1\"/></geometry></collision>"), LoadStatus::kBadNumber},
      {"bad origin", withCollision("<collision><origin xyz=\"0 x 0\"/><geometry><sphere radius=\"1\"/></geometry></collision>"), LoadStatus::kBadNumber},
      {"too many", withCollision(sphere + sphere + sphere + sphere + sphere), LoadStatus::kTooManyShapes},
  };
  for (const auto& c : cases) {
    RobotModel m;
    const LoadResult r = loadUrdfString(c.xml.c_str(), m);
    EXPECT_EQ(r.status, c.status) << c.what << ": " << r.message.data();
    EXPECT_NE(std::strstr(r.message.data(), "l1"), nullptr) << c.what << ": " << r.message.data();
    EXPECT_EQ(m.n, 0) << c.what;
  }
}

}  // namespace
}  // namespace syncarm::model::test
