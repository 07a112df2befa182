// The clearance monitor's primitives against analytic cases, and the
// monitor's pair table, statuses and its flat-end case (a tool face-on and
// tilted 10 deg to the target's face: exact, where a capsule would be 8 cm
// pessimistic). The comparison with FCL is test_clearance_fcl.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fsw/gnc/clearance.hpp"
#include "fsw/gnc/distance.hpp"
#include "fsw/model/algorithms.hpp"
#include "fsw/model/urdf_loader.hpp"

namespace {

using namespace syncarm;
using Eigen::Vector3d;
using gnc::Status;

TEST(ClearanceDistance, SegmentSegmentAnalytic) {
  // Parallel, overlapping in x, 1 m apart.
  EXPECT_DOUBLE_EQ(gnc::segmentSegmentDistance({0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {3, 1, 0}), 1.0);
  // Parallel, disjoint along the line: endpoint to endpoint.
  EXPECT_DOUBLE_EQ(gnc::segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {1.5, 0, 0}, {3, 0, 0}), 0.5);
  // Crossing.
  EXPECT_DOUBLE_EQ(gnc::segmentSegmentDistance({-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}), 0.0);
  // Skew, perpendicular, 2 m apart along z.
  EXPECT_DOUBLE_EQ(gnc::segmentSegmentDistance({-1, 0, 0}, {1, 0, 0}, {0, -1, 2}, {0, 1, 2}), 2.0);
  // Skew, the closest point beyond an end: clamped.
  EXPECT_NEAR(gnc::segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {2, -1, 1}, {2, 1, 1}),
              std::sqrt(2.0), 1e-15);
  // Points.
  EXPECT_DOUBLE_EQ(gnc::segmentSegmentDistance({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}), 5.0);
  EXPECT_DOUBLE_EQ(gnc::segmentSegmentDistance({0, 0, 0}, {0, 0, 0}, {-1, 1, 0}, {1, 1, 0}), 1.0);
}

TEST(ClearanceDistance, PointBoxAndPointCylinder) {
  const Vector3d e(0.5, 0.25, 0.1);
  EXPECT_EQ(gnc::pointBoxDistance({0.1, 0.1, 0.0}, e), 0.0);
  EXPECT_DOUBLE_EQ(gnc::pointBoxDistance({1.0, 0.0, 0.0}, e), 0.5);
  EXPECT_DOUBLE_EQ(gnc::pointBoxDistance({0.8, 0.65, 0.1}, e), 0.5);  // edge: (0.3, 0.4)
  EXPECT_EQ(gnc::pointCylinderDistance({0.3, 0.3, 0.3}, 0.5, 0.4), 0.0);
  EXPECT_DOUBLE_EQ(gnc::pointCylinderDistance({0.0, 0.8, 0.0}, 0.5, 0.4), 0.3);    // side
  EXPECT_DOUBLE_EQ(gnc::pointCylinderDistance({0.1, 0.1, -0.6}, 0.5, 0.4), 0.2);  // face
  EXPECT_NEAR(gnc::pointCylinderDistance({0.8, 0.0, 0.8}, 0.5, 0.4), 0.5, 1e-15);  // rim
}

/// Brute force: the smallest point distance at 200 001 points of the segment
/// (an upper bound of the exact distance, within 1e-5 m of it here).
template <class F>
double sampled(const Vector3d& p0, const Vector3d& p1, F f) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 200000; ++i) m = std::min(m, f(p0 + (i / 200000.0) * (p1 - p0)));
  return m;
}

TEST(ClearanceDistance, SegmentBoxIsABracketOfTheExactDistance) {
  const Vector3d e(0.75, 0.6, 0.6);
  // Parallel above the +z face: the height, exactly.
  gnc::SegmentDistance d = gnc::segmentBoxDistance({-2, 0.1, 0.9}, {2, 0.1, 0.9}, e, 1e9);
  EXPECT_NEAR(d.lower, 0.3, 1e-12);
  EXPECT_NEAR(d.upper, 0.3, 1e-12);
  // Through the box: 0.
  d = gnc::segmentBoxDistance({-2, 0, 0}, {2, 0.1, 0.2}, e, 1e9);
  EXPECT_EQ(d.lower, 0.0);
  // Skew past an edge and a corner: against brute force.
  const Vector3d cases[][2] = {{{1.0, -1.0, 0.9}, {1.2, 1.0, 1.1}},
                               {{2.0, 0.0, 0.0}, {0.0, 2.0, 1.5}},
                               {{0.9, 0.8, -2.0}, {1.0, 0.7, 2.0}}};
  for (const auto& c : cases) {
    d = gnc::segmentBoxDistance(c[0], c[1], e, 1e9);
    const double ref = sampled(c[0], c[1], [&](const Vector3d& p) { return gnc::pointBoxDistance(p, e); });
    EXPECT_LE(d.lower, ref + 1e-12);
    EXPECT_GE(d.lower, ref - 2e-5);
    EXPECT_LE(d.upper - d.lower, gnc::kDistanceTolerance);
  }
  // Early stop: once the distance is shown >= cut, the lower bound is >= cut.
  d = gnc::segmentBoxDistance({2.0, -3.0, 0.0}, {2.0, 3.0, 0.3}, e, 0.5);
  EXPECT_GE(d.lower, 0.5);
  EXPECT_LE(d.lower, 1.25 + 1e-12);
}

TEST(ClearanceDistance, SegmentCylinderIsABracketOfTheExactDistance) {
  const double R = 0.5, H = 0.4;
  // Beside the side, parallel to the axis: rho - R.
  gnc::SegmentDistance d = gnc::segmentCylinderDistance({0.9, 0, -1}, {0.9, 0, 1}, R, H, 1e9);
  EXPECT_NEAR(d.lower, 0.4, 1e-12);
  // In front of the face, parallel to it: the height.
  d = gnc::segmentCylinderDistance({-0.3, 0.1, -0.55}, {0.3, 0.1, -0.55}, R, H, 1e9);
  EXPECT_NEAR(d.lower, 0.15, 1e-12);
  // Past the rim, skew: against brute force.
  const Vector3d cases[][2] = {{{0.6, -1.0, -0.6}, {0.7, 1.0, -0.45}},
                               {{1.0, 1.0, 0.0}, {-1.0, 1.0, 1.0}},
                               {{0.0, 0.0, -2.0}, {1.0, 0.0, -0.4}}};
  for (const auto& c : cases) {
    d = gnc::segmentCylinderDistance(c[0], c[1], R, H, 1e9);
    const double ref = sampled(c[0], c[1], [&](const Vector3d& p) {
      return gnc::pointCylinderDistance(p, R, H);
    });
    EXPECT_LE(d.lower, ref + 1e-12);
    EXPECT_GE(d.lower, ref - 2e-5);
    EXPECT_LE(d.upper - d.lower, gnc::kDistanceTolerance);
  }
}

TEST(ClearanceDistance, HalfWidthsAndSlabGap) {
  // A cylinder along x (h 1, r 0.1): along x its half length, along y its radius.
  EXPECT_DOUBLE_EQ(gnc::cylinderHalfWidth({1, 0, 0}, 1.0, 0.1, {1, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(gnc::cylinderHalfWidth({1, 0, 0}, 1.0, 0.1, {0, 1, 0}), 0.1);
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(gnc::cylinderHalfWidth({1, 0, 0}, 1.0, 0.1, {s, s, 0}), 1.1 * s, 1e-15);
  EXPECT_DOUBLE_EQ(gnc::boxHalfWidth({1, 2, 3}, {0, -1, 0}), 2.0);
  // A cylinder touching a plane face-on: the slab gap is exactly the gap.
  EXPECT_DOUBLE_EQ(gnc::slabGap({0, 0, 1.5}, {0, 0, 1}, 1.0, 0.25), 0.25);
}

class ClearanceMonitorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(model::loadUrdfFile("sim/models/servicer.urdf", m_model).ok());
    m_q = model::Configuration::zero(m_model);
    model::forwardKinematics(m_model, m_data, m_q);
    ASSERT_EQ(m_monitor.configure(m_model.n, gnc::ClearanceGeometry{}), Status::kOk);
  }
  /// The target with its -z_T face normal to -X_B... tilted by `tilt` (rad)
  /// about y_I, the face's centre `gap` m beyond the straight arm's EE tip
  /// (5.85 m along X_I) along the face normal.
  model::Transform facing(double gap, double tilt) const {
    // z_T = the face's inward normal; x_T = y x z.
    const Vector3d z(std::cos(tilt), 0.0, -std::sin(tilt));
    const Vector3d y(0, 1, 0);
    model::Transform t;
    t.R.col(0) = y.cross(z);
    t.R.col(1) = y;
    t.R.col(2) = z;
    const Vector3d tip = m_data.oMee.p;
    t.p = tip + (gap + 0.4) * z;
    return t;
  }
  model::RobotModel m_model;
  model::RobotData m_data{m_model};
  model::Configuration m_q;
  gnc::ClearanceMonitor m_monitor;
};

TEST_F(ClearanceMonitorTest, PairTableSkipsAdjacentLinksAndLinkOneOnTheBase) {
  ASSERT_EQ(m_monitor.pairCount(), 50u);  // 8 x 3 target, 7 base, 14 + 5 self
  int target = 0, base = 0, self = 0;
  for (std::size_t k = 0; k < m_monitor.pairCount(); ++k) {
    const gnc::ClearancePair& p = m_monitor.pairs()[k];
    switch (gnc::ClearanceMonitor::groupOf(p)) {
      case gnc::kGroupTarget: ++target; break;
      case gnc::kGroupBase:
        ++base;
        EXPECT_NE(p.part, 0) << "link 1 is mounted on the base";
        break;
      default:
        ++self;
        if (p.part == 7) {
          EXPECT_LE(p.other, 4) << "the tool is on link 7, next to link 6";
        } else {
          EXPECT_GE(p.other, p.part + 2) << "adjacent links share a joint";
          EXPECT_FALSE(p.part == 2 && p.other == 4) << "links 3 and 5: the allowed elbow pair";
        }
    }
  }
  EXPECT_EQ(target, 24);
  EXPECT_EQ(base, 7);
  EXPECT_EQ(self, 19);
}

TEST_F(ClearanceMonitorTest, TheElbowPairOverlapsInTheTentAndIsLeftOutOfTheTable) {
  // Eq. 15's tent folds link 4 back 30 deg from link 3: link 5 starts
  // 0.2 sin 30 = 0.10 m from link 3's axis, less than the two radii (0.12 m),
  // so the pair (3, 5) is in contact by construction. With it in the table
  // (no allowed pairs) the self group reads contact; without it, it is clear.
  model::Configuration tent = model::Configuration::zero(m_model);
  const double qm[] = {0, 285, 0, 210, 0, 75, 0};
  for (int i = 0; i < 7; ++i) tent.qm[i] = qm[i] * core::kRadPerDeg;
  model::forwardKinematics(m_model, m_data, tent);
  gnc::ClearanceGeometry all;
  all.allowedSelfCount = 0;
  gnc::ClearanceMonitor every;
  ASSERT_EQ(every.configure(m_model.n, all), Status::kOk);
  EXPECT_EQ(every.pairCount(), 51u);
  gnc::ClearanceResult r;
  ASSERT_EQ(every.check(m_model, m_data, facing(1.0, 0.0), r, gnc::kGroupSelf), Status::kOk);
  EXPECT_LE(r.clearance, 0.0);
  EXPECT_EQ(every.pairs()[r.pairIndex].part, 2);
  EXPECT_EQ(every.pairs()[r.pairIndex].other, 4);
  ASSERT_EQ(m_monitor.check(m_model, m_data, facing(1.0, 0.0), r, gnc::kGroupSelf), Status::kOk);
  EXPECT_GT(r.clearance, 0.0);
  // An allowed pair of adjacent links is a configuration error.
  gnc::ClearanceGeometry bad;
  bad.allowedSelf[0] = {3, 4};
  EXPECT_EQ(every.configure(m_model.n, bad), Status::kBadArgument);
}

TEST_F(ClearanceMonitorTest, ToolFaceOnAndTiltedAgainstTheTargetFaceIsExact) {
  // The straight arm (zero configuration) is along +X_I; the tool's flat end
  // faces the target's -z_T face. Exact gap: g - r_tool sin(tilt); a capsule
  // alone would say g - r_tool.
  for (double tilt : {0.0, 0.05, 10.0 * M_PI / 180.0}) {
    for (double g : {0.3, 0.1, 0.04, 0.005}) {
      gnc::ClearanceResult r;
      ASSERT_EQ(m_monitor.check(m_model, m_data, facing(g, tilt), r, gnc::kGroupTarget),
                Status::kOk);
      const double exact = g - 0.08 * std::sin(tilt);
      EXPECT_NEAR(r.clearance, exact, 1e-9) << "gap " << g << " tilt " << tilt;
      EXPECT_LE(r.clearance, exact + 1e-12);
      const gnc::ClearancePair& p = m_monitor.pairs()[r.pairIndex];
      EXPECT_EQ(p.part, 7) << "the tool";
      EXPECT_EQ(p.obstacle, gnc::Obstacle::kTargetBody);
      EXPECT_EQ(r.violated, exact < 0.03);
    }
  }
}

TEST_F(ClearanceMonitorTest, StraightArmClearsItsBaseAndItself) {
  gnc::ClearanceResult r;
  ASSERT_EQ(m_monitor.check(m_model, m_data, facing(1.0, 0.0), r, gnc::kGroupBase | gnc::kGroupSelf),
            Status::kOk);
  // Links 5 and 7 are link 6's 0.15 m apart end to end along one line (the
  // axis slab makes it exact; capsules would say 0.03); link 2 (from
  // x_B = 1.05) is the nearest part to the base's +X face at 0.75: 0.30 m.
  EXPECT_NEAR(r.clearance, 0.15, 1e-12);
  ASSERT_EQ(m_monitor.check(m_model, m_data, facing(1.0, 0.0), r, gnc::kGroupBase), Status::kOk);
  EXPECT_NEAR(r.clearance, 0.3, 1e-12);
  EXPECT_FALSE(r.violated);
}

TEST_F(ClearanceMonitorTest, StatusesForBadInput) {
  gnc::ClearanceMonitor fresh;
  gnc::ClearanceResult r;
  r.clearance = 5.0;
  EXPECT_EQ(fresh.check(m_model, m_data, facing(1.0, 0.0), r), Status::kNotConfigured);
  EXPECT_EQ(r.clearance, 0.0);
  EXPECT_TRUE(r.violated);
  EXPECT_EQ(fresh.configure(0, {}), Status::kBadArgument);
  EXPECT_EQ(fresh.configure(gnc::kMaxClearanceLinks + 1, {}), Status::kBadArgument);
  gnc::ClearanceGeometry g;
  g.panelInner = g.panelOuter;
  EXPECT_EQ(fresh.configure(7, g), Status::kBadArgument);
  g = {};
  g.linkRadius = std::nan("");
  EXPECT_EQ(fresh.configure(7, g), Status::kBadArgument);
  g = {};
  g.targetRadius = 0.0;
  EXPECT_EQ(fresh.configure(7, g), Status::kBadArgument);
  EXPECT_EQ(fresh.check(m_model, m_data, facing(1.0, 0.0), r), Status::kNotConfigured);
  ASSERT_EQ(fresh.configure(6, {}), Status::kOk);
  EXPECT_EQ(fresh.check(m_model, m_data, facing(1.0, 0.0), r), Status::kBadArgument)
      << "a 7-link model on a monitor configured for 6";
  model::Transform t = facing(1.0, 0.0);
  t.p.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(m_monitor.check(m_model, m_data, t, r), Status::kBadArgument);
  model::RobotData d = m_data;
  d.oMi[3].p.y() = std::nan("");
  EXPECT_EQ(m_monitor.check(m_model, d, facing(1.0, 0.0), r), Status::kBadArgument);
  EXPECT_TRUE(r.violated);
}

}  // namespace
