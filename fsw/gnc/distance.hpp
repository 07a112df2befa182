#pragma once
// Distance primitives of the clearance monitor (issue 28 item 3; fsw/gnc/README.md,
// "Clearance monitor"): pure functions on fixed-size Eigen vectors, no heap, no
// libm beyond sqrt (STYLE §7c). Every function returns the exact distance or a
// certified LOWER bound of it, never more: the monitor's clearance may be
// pessimistic, never optimistic.
//
// Shapes, each in the frame its function names:
//  - a segment [p0, p1] (the axis of a capsule or a cylinder);
//  - a box centred on its frame's origin, axes the frame's, half sides e;
//  - a solid cylinder centred on its frame's origin, axis z, radius R,
//    half height H.
// References: Ericson, "Real-Time Collision Detection" (2005) §5.1.9
// (segment-segment); the separating-axis bound and the convex bracket are ours
// (README).

#include <Eigen/Core>

namespace syncarm::gnc {

/// Exact distance between segments [p0, p1] and [q0, q1] (m; 0 when they
/// cross). Degenerate (point) segments allowed. Ericson §5.1.9.
double segmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// The vector between the segments' closest points, from [q0, q1]'s to
/// [p0, p1]'s (its norm is segmentSegmentDistance).
Eigen::Vector3d segmentSegmentDelta(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                    const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// Distance (m) from point p to the box of half sides e (box frame), 0 inside.
double pointBoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& e);

/// Distance (m) from point p to the solid cylinder (R, H) (its frame), 0 inside.
double pointCylinderDistance(const Eigen::Vector3d& p, double R, double H);

/// A segment-to-convex-solid distance, bracketed: lower <= exact <= upper.
struct SegmentDistance {
  double lower = 0.0;  ///< m, certified lower bound (>= 0)
  double upper = 0.0;  ///< m, a distance attained by a point of the segment
  /// Unit vector from the solid's nearest point to the segment's best point
  /// (the segment-solid separating direction; zero when they touch).
  Eigen::Vector3d dir = Eigen::Vector3d::Zero();
};

/// Tolerance of the bracket (m): lower is within it of upper on return,
/// unless the search stopped early at `cut`.
inline constexpr double kDistanceTolerance = 1e-7;

/// Segment [p0, p1] (box frame) against the box of half sides e. The distance
/// along the segment is convex; the search brackets its minimum and bounds it
/// below by the tangents at the bracket's ends. Stops early, with a lower
/// bound >= cut, once the distance is known to be at least `cut` (m).
SegmentDistance segmentBoxDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                   const Eigen::Vector3d& e, double cut);

/// Segment [p0, p1] (cylinder frame) against the solid cylinder (R, H); as
/// segmentBoxDistance.
SegmentDistance segmentCylinderDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                        double R, double H, double cut);

/// Half width (m) of a cylinder (unit axis a, half length h, radius r) along
/// the unit direction n: its support h |a.n| + r sqrt(1 - (a.n)^2).
double cylinderHalfWidth(const Eigen::Vector3d& a, double h, double r, const Eigen::Vector3d& n);

/// Half width (m) of a box (its frame's axes, half sides e) along unit n.
inline double boxHalfWidth(const Eigen::Vector3d& e, const Eigen::Vector3d& n) {
  return e.x() * (n.x() < 0 ? -n.x() : n.x()) + e.y() * (n.y() < 0 ? -n.y() : n.y()) +
         e.z() * (n.z() < 0 ? -n.z() : n.z());
}

/// Separating-axis lower bound (m) of the distance between two convex solids
/// whose centres are `d` apart (vector from one to the other) and whose half
/// widths along the unit direction n are sA, sB: |n.d| - sA - sB. Valid for
/// every n (each solid lies in its slab); exact when n is the direction of the
/// nearest points. Negative: no separation shown along n.
inline double slabGap(const Eigen::Vector3d& d, const Eigen::Vector3d& n, double sA, double sB) {
  const double m = n.dot(d);
  return (m < 0 ? -m : m) - sA - sB;
}

}  // namespace syncarm::gnc
