// matchesContract (collision_truth.hpp): whether the URDF's and the
// scenario's solids are the flight clearance monitor's geometry contract
// (fsw/gnc/README.md), so that the monitor's values bound them. Pure
// geometry, no FCL: every build has it.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "sim/collision/collision_truth.hpp"

namespace syncarm::sim {

namespace {

bool near(double a, double b) { return std::abs(a - b) <= 1e-9; }
bool nearV(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() <= 1e-9; }

/// A cylinder shape from a to b (its frame's z axis), radius r.
bool cylinderFromTo(const model::CollisionShape& s, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    double r) {
  if (s.kind != model::ShapeKind::kCylinder || !near(s.size.x(), r)) return false;
  const Eigen::Vector3d z = s.origin.R.col(2) * (0.5 * s.size.y());
  return nearV(s.origin.p - z, a) && nearV(s.origin.p + z, b);
}

}  // namespace

bool isToolShape(const model::RobotModel& m, int body, const model::CollisionShape& s) {
  return body == m.n && std::strcmp(s.name.data(), "tool") == 0;
}

bool matchesContract(const model::RobotModel& m, const TargetGeometry& t, const gnc::ClearanceGeometry& g) {
  const model::CollisionList& base = m.collision[0];
  if (base.count != 1 || base.shape[0].kind != model::ShapeKind::kBox ||
      !nearV(base.shape[0].size, Eigen::Vector3d(g.baseX, g.baseY, g.baseZ)) ||
      !nearV(base.shape[0].origin.p, Eigen::Vector3d::Zero()) ||
      (base.shape[0].origin.R - Eigen::Matrix3d::Identity()).norm() > 1e-9) {
    return false;
  }
  for (int i = 1; i <= m.n; ++i) {
    const model::CollisionList& l = m.collision[i];
    if (l.count != (i == m.n ? 2 : 1)) return false;
    const Eigen::Vector3d end = i < m.n ? m.jointPlacement[i + 1].p : m.eePlacement.p;
    if (!cylinderFromTo(l.shape[0], Eigen::Vector3d::Zero(), end, g.linkRadius)) return false;
  }
  const model::CollisionShape& tool = m.collision[m.n].shape[1];
  const Eigen::Vector3d tip = m.eePlacement.p, x = m.eePlacement.R.col(0);
  if (!isToolShape(m, m.n, tool) || !near(tool.size.y(), g.toolLength) ||
      !cylinderFromTo(tool, tip - g.toolLength * x, tip, g.toolRadius)) {
    return false;
  }
  if (!near(t.radius, g.targetRadius) || !near(t.height, g.targetHeight) || t.panels.size() != 2) return false;
  for (const PanelGeometry& p : t.panels) {
    const double inner = std::min(std::abs(p.yFrom), std::abs(p.yTo));
    const double outer = std::max(std::abs(p.yFrom), std::abs(p.yTo));
    if (!near(p.xExtent, g.panelWidth) || !near(p.thickness, g.panelThickness) || !near(inner, g.panelInner) ||
        !near(outer, g.panelOuter) || p.yFrom * p.yTo <= 0.0) {
      return false;
    }
  }
  return (t.panels[0].yFrom > 0.0) != (t.panels[1].yFrom > 0.0);
}

}  // namespace syncarm::sim
