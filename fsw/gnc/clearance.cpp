#include "fsw/gnc/clearance.hpp"

#include <cmath>
#include <limits>

#include "fsw/gnc/distance.hpp"

namespace syncarm::gnc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// An arm part (link or tool): a solid cylinder of axis segment [p0, p1].
struct Part {
  Eigen::Vector3d p0, p1;  ///< axis ends, m
  Eigen::Vector3d c;       ///< centre
  Eigen::Vector3d a;       ///< unit axis (x_EE for a zero-length segment)
  double h = 0.0;          ///< half length
  double r = 0.0;          ///< radius
  double rho = 0.0;        ///< bounding-sphere radius sqrt(h^2 + r^2)
};

Part makePart(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r,
              const Eigen::Vector3d& fallbackAxis) {
  Part s;
  s.p0 = p0, s.p1 = p1, s.r = r;
  s.c = 0.5 * (p0 + p1);
  const double len = (p1 - p0).norm();
  s.a = len > 0.0 ? Eigen::Vector3d((p1 - p0) / len) : fallbackAxis;
  s.h = 0.5 * len;
  s.rho = std::sqrt(s.h * s.h + r * r);
  return s;
}

/// A part in an obstacle's frame F: x_F = R^T (x_I - p).
Part toFrame(const Part& s, const model::Transform& oMf) {
  Part o = s;
  const Eigen::Matrix3d Rt = oMf.R.transpose();
  o.p0 = Rt * (s.p0 - oMf.p);
  o.p1 = Rt * (s.p1 - oMf.p);
  o.c = Rt * (s.c - oMf.p);
  o.a = Rt * s.a;
  return o;
}

/// A convex obstacle in its own frame: a box (centre, half sides) or the
/// z-axis cylinder (R, H) centred on the origin.
struct Solid {
  bool cylinder = false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d e = Eigen::Vector3d::Zero();  ///< box half sides
  double R = 0.0, H = 0.0;                       ///< cylinder radius, half height
  double rho = 0.0;                              ///< bounding-sphere radius
};

double solidHalfWidth(const Solid& o, const Eigen::Vector3d& n) {
  return o.cylinder ? cylinderHalfWidth(Eigen::Vector3d::UnitZ(), o.H, o.R, n)
                    : boxHalfWidth(o.e, n);
}

/// The one value of a pair: a lower bound of the part-solid distance. The
/// cheap bounds first (bounding spheres, separating axes along the solid's
/// axes and the part's axis); refined (the capsule's exact-to-1e-7 distance
/// minus r, and the separating axis through the nearest points) only if the
/// cheap bound is below `best`.
double partSolid(const Part& s, const Solid& o, double best, bool& refined) {
  refined = false;
  const Eigen::Vector3d d = s.c - o.centre;
  double lb = d.norm() - s.rho - o.rho;
  if (lb >= best) return lb;
  auto axis = [&](const Eigen::Vector3d& n) {
    const double g = slabGap(d, n, cylinderHalfWidth(s.a, s.h, s.r, n), solidHalfWidth(o, n));
    if (g > lb) lb = g;
  };
  axis(Eigen::Vector3d::UnitZ());
  if (!o.cylinder) {
    axis(Eigen::Vector3d::UnitX());
    axis(Eigen::Vector3d::UnitY());
  }
  axis(s.a);
  if (lb >= best) return lb;
  const Eigen::Vector3d q0 = s.p0 - o.centre, q1 = s.p1 - o.centre;
  const double cut = best + s.r;  // capsule value lower - r reaches best
  const SegmentDistance sd = o.cylinder ? segmentCylinderDistance(q0, q1, o.R, o.H, cut)
                                        : segmentBoxDistance(q0, q1, o.e, cut);
  refined = sd.upper - sd.lower <= kDistanceTolerance;
  if (sd.lower - s.r > lb) lb = sd.lower - s.r;
  if (sd.upper > 0.0) axis(sd.dir);
  return lb;
}

/// Two arm parts (both in I): capsule distance, separating axes along both
/// axes and through the nearest points.
double partPart(const Part& s, const Part& t, double best, bool& refined) {
  refined = false;
  const Eigen::Vector3d d = s.c - t.c;
  double lb = d.norm() - s.rho - t.rho;
  if (lb >= best) return lb;
  auto axis = [&](const Eigen::Vector3d& n) {
    const double g = slabGap(d, n, cylinderHalfWidth(s.a, s.h, s.r, n),
                             cylinderHalfWidth(t.a, t.h, t.r, n));
    if (g > lb) lb = g;
  };
  axis(s.a);
  axis(t.a);
  if (lb >= best) return lb;
  refined = true;
  const Eigen::Vector3d delta = segmentSegmentDelta(s.p0, s.p1, t.p0, t.p1);
  const double dist = delta.norm();
  if (dist - s.r - t.r > lb) lb = dist - s.r - t.r;
  if (dist > 0.0) axis(delta / dist);
  return lb;
}

bool finite(const model::Transform& X) { return X.R.allFinite() && X.p.allFinite(); }

}  // namespace

PairGroup ClearanceMonitor::groupOf(const ClearancePair& p) {
  switch (p.obstacle) {
    case Obstacle::kLink:
      return kGroupSelf;
    case Obstacle::kBase:
      return kGroupBase;
    default:
      return kGroupTarget;
  }
}

Status ClearanceMonitor::configure(int nLinks, const ClearanceGeometry& g) {
  m_links = 0;
  m_pairCount = 0;
  if (nLinks < 1 || nLinks > kMaxClearanceLinks) return Status::kBadArgument;
  const double sizes[] = {g.linkRadius,   g.toolRadius,   g.toolLength, g.baseX,
                          g.baseY,        g.baseZ,        g.targetRadius, g.targetHeight,
                          g.panelWidth,   g.panelInner,   g.panelOuter, g.panelThickness};
  for (double x : sizes) {
    if (!std::isfinite(x) || !(x > 0.0)) return Status::kBadArgument;
  }
  if (!std::isfinite(g.keepOut) || g.keepOut < 0.0 || !(g.panelOuter > g.panelInner))
    return Status::kBadArgument;
  if (g.allowedSelfCount > kMaxAllowedSelfPairs) return Status::kBadArgument;
  for (std::size_t a = 0; a < g.allowedSelfCount; ++a) {
    const LinkPair& lp = g.allowedSelf[a];
    if (lp.a < 1 || lp.b < lp.a + 2) return Status::kBadArgument;  // beyond n: no such pair
  }
  const auto allowed = [&g](int i, int j) {  // parts i < j, 0-based links
    for (std::size_t a = 0; a < g.allowedSelfCount; ++a) {
      if (g.allowedSelf[a].a == i + 1 && g.allowedSelf[a].b == j + 1) return true;
    }
    return false;
  };
  m_geometry = g;
  std::size_t k = 0;
  const auto part = [](int i) { return static_cast<std::uint8_t>(i); };
  // The target first (the tool, then the links from the EE back): near the
  // capture point these are the smallest, and an early small best culls more.
  for (int i = nLinks; i >= 0; --i) {
    m_pairs[k++] = {part(i), Obstacle::kTargetBody, 0};
    m_pairs[k++] = {part(i), Obstacle::kPanelPlus, 0};
    m_pairs[k++] = {part(i), Obstacle::kPanelMinus, 0};
  }
  // The base: every part but link 1 (it is mounted on the base).
  for (int i = nLinks; i >= 1; --i) m_pairs[k++] = {part(i), Obstacle::kBase, 0};
  // Self: links i < j with j >= i + 2 (adjacent links share a joint) but the
  // allowed pairs; the tool (on link n) against links 1..n-2.
  for (int i = 0; i < nLinks; ++i) {
    for (int j = i + 2; j < nLinks; ++j) {
      if (!allowed(i, j)) m_pairs[k++] = {part(i), Obstacle::kLink, part(j)};
    }
  }
  for (int j = 0; j + 2 < nLinks; ++j) m_pairs[k++] = {part(nLinks), Obstacle::kLink, part(j)};
  m_pairCount = k;
  m_links = nLinks;
  return Status::kOk;
}

Status ClearanceMonitor::check(const model::RobotModel& model, const model::RobotData& data,
                               const model::Transform& oMt, ClearanceResult& out,
                               unsigned groups) const {
  out.clearance = 0.0;
  out.pairIndex = 0;
  out.violated = true;
  if (m_links == 0) return Status::kNotConfigured;
  if (model.n != m_links || !finite(oMt) || !finite(data.oMee)) return Status::kBadArgument;
  for (int i = 0; i <= m_links; ++i) {
    if (!finite(data.oMi[i])) return Status::kBadArgument;
  }
  const ClearanceGeometry& g = m_geometry;
  const Eigen::Vector3d xEe = data.oMee.R.col(0);
  std::array<Part, kMaxClearanceLinks + 1> inI, inT, inB;
  for (int i = 0; i < m_links; ++i) {
    const Eigen::Vector3d& end = i + 1 < m_links ? data.oMi[i + 2].p : data.oMee.p;
    inI[i] = makePart(data.oMi[i + 1].p, end, g.linkRadius, xEe);
  }
  inI[m_links] = makePart(data.oMee.p - g.toolLength * xEe, data.oMee.p, g.toolRadius, xEe);
  for (int i = 0; i <= m_links; ++i) {
    if (groups & kGroupTarget) inT[i] = toFrame(inI[i], oMt);
    if (groups & kGroupBase) inB[i] = toFrame(inI[i], data.oMi[0]);
  }
  Solid body, plus, minus, base;
  body.cylinder = true, body.R = g.targetRadius, body.H = 0.5 * g.targetHeight;
  body.rho = std::sqrt(body.R * body.R + body.H * body.H);
  plus.e = Eigen::Vector3d(0.5 * g.panelWidth, 0.5 * (g.panelOuter - g.panelInner),
                           0.5 * g.panelThickness);
  plus.centre = Eigen::Vector3d(0.0, 0.5 * (g.panelOuter + g.panelInner), 0.0);
  plus.rho = plus.e.norm();
  minus = plus;
  minus.centre.y() = -plus.centre.y();
  base.e = Eigen::Vector3d(0.5 * g.baseX, 0.5 * g.baseY, 0.5 * g.baseZ);
  base.rho = base.e.norm();

  double best = kInf;
  std::size_t bestIndex = 0;
  for (std::size_t k = 0; k < m_pairCount; ++k) {
    const ClearancePair& p = m_pairs[k];
    bool refined = false;
    double v = kInf;
    if ((groups & groupOf(p)) != 0u) {
      switch (p.obstacle) {
        case Obstacle::kTargetBody: v = partSolid(inT[p.part], body, best, refined); break;
        case Obstacle::kPanelPlus: v = partSolid(inT[p.part], plus, best, refined); break;
        case Obstacle::kPanelMinus: v = partSolid(inT[p.part], minus, best, refined); break;
        case Obstacle::kBase: v = partSolid(inB[p.part], base, best, refined); break;
        case Obstacle::kLink: v = partPart(inI[p.part], inI[p.other], best, refined); break;
      }
    }
    out.distance[k] = v;
    out.refined[k] = refined;
    if (v < best) {
      best = v;
      bestIndex = k;
    }
  }
  out.clearance = best;
  out.pairIndex = bestIndex;
  out.violated = !(best >= g.keepOut);
  return Status::kOk;
}

}  // namespace syncarm::gnc
