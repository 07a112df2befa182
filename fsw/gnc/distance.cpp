#include "fsw/gnc/distance.hpp"

#include <algorithm>
#include <cmath>

namespace syncarm::gnc {

namespace {

/// A point's distance to a solid and its gradient (the unit vector from the
/// solid's nearest point; zero inside).
struct PointDistance {
  double d = 0.0;
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
};

PointDistance boxPoint(const Eigen::Vector3d& p, const Eigen::Vector3d& e) {
  const Eigen::Vector3d q = p.cwiseMax(-e).cwiseMin(e);
  PointDistance r;
  const Eigen::Vector3d v = p - q;
  r.d = v.norm();
  if (r.d > 0.0) r.g = v / r.d;
  return r;
}

PointDistance cylinderPoint(const Eigen::Vector3d& p, double R, double H) {
  const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
  const double dr = rho > R ? rho - R : 0.0;
  const double az = std::abs(p.z());
  const double da = az > H ? az - H : 0.0;
  PointDistance r;
  r.d = std::sqrt(dr * dr + da * da);
  if (r.d > 0.0) {
    // dr > 0 implies rho > R > 0, so the radial unit vector exists.
    const double radial = dr > 0.0 ? dr / (rho * r.d) : 0.0;
    r.g = Eigen::Vector3d(radial * p.x(), radial * p.y(), (p.z() < 0 ? -da : da) / r.d);
  }
  return r;
}

/// The convex function phi(t) = dist(p0 + t (p1 - p0)) on [0, 1], bracketed
/// (see segmentBoxDistance). Tangent lines of a convex function lie below it,
/// so with phi'(lo) < 0 < phi'(hi) the minimum is at least the value where the
/// two tangents cross. Steps alternate between that crossing (fast near a
/// smooth minimum) and the midpoint (the bracket at least halves every two
/// steps).
template <class F>
SegmentDistance bracketMinimum(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, F f,
                               double cut) {
  const Eigen::Vector3d u = p1 - p0;
  SegmentDistance out;
  const PointDistance a = f(p0);
  const double sa = a.g.dot(u);
  if (a.d == 0.0) return out;
  if (sa >= 0.0) return {a.d, a.d, a.g};
  const PointDistance b = f(p1);
  const double sb = b.g.dot(u);
  if (b.d == 0.0) return out;
  if (sb <= 0.0) return {b.d, b.d, b.g};
  double lo = 0.0, hi = 1.0, fl = a.d, fh = b.d, sl = sa, sh = sb;
  out.upper = a.d < b.d ? a.d : b.d;
  out.dir = a.d < b.d ? a.g : b.g;
  constexpr int kMaxSteps = 96;
  for (int k = 0; k < kMaxSteps; ++k) {
    const double tx = std::clamp((fh - fl + sl * lo - sh * hi) / (sl - sh), lo, hi);
    out.lower = std::max(0.0, fl + sl * (tx - lo));
    if (out.upper - out.lower <= kDistanceTolerance || out.lower >= cut) return out;
    const double t = (k % 2 == 0) ? tx : 0.5 * (lo + hi);
    const PointDistance m = f(p0 + t * u);
    if (m.d == 0.0) return {0.0, 0.0, Eigen::Vector3d::Zero()};
    if (m.d < out.upper) {
      out.upper = m.d;
      out.dir = m.g;
    }
    const double sm = m.g.dot(u);
    if (sm == 0.0) return {m.d, m.d, m.g};
    if (sm < 0.0) {
      lo = t, fl = m.d, sl = sm;
    } else {
      hi = t, fh = m.d, sh = sm;
    }
  }
  return out;
}

}  // namespace

Eigen::Vector3d segmentSegmentDelta(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                    const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  // Ericson §5.1.9, ClosestPtSegmentSegment, with exact-zero tests for
  // degenerate segments (a length below ~1e-150 m is not a link).
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) return r;
  if (a <= 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1) - (q0 + t * d2);
}

double segmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  return segmentSegmentDelta(p0, p1, q0, q1).norm();
}

double pointBoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& e) {
  return boxPoint(p, e).d;
}

double pointCylinderDistance(const Eigen::Vector3d& p, double R, double H) {
  return cylinderPoint(p, R, H).d;
}

SegmentDistance segmentBoxDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                   const Eigen::Vector3d& e, double cut) {
  return bracketMinimum(p0, p1, [&e](const Eigen::Vector3d& p) { return boxPoint(p, e); }, cut);
}

SegmentDistance segmentCylinderDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                        double R, double H, double cut) {
  return bracketMinimum(
      p0, p1, [R, H](const Eigen::Vector3d& p) { return cylinderPoint(p, R, H); }, cut);
}

double cylinderHalfWidth(const Eigen::Vector3d& a, double h, double r, const Eigen::Vector3d& n) {
  const double c = a.dot(n);
  const double s2 = 1.0 - c * c;
  return h * std::abs(c) + r * std::sqrt(s2 > 0.0 ? s2 : 0.0);
}

}  // namespace syncarm::gnc
