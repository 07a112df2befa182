// The clearance monitor against FCL, the independent truth (issue 28 item 3):
// seeded random configurations (joint angles in +-pi, random base attitude,
// the target placed near the arm so that many pairs are 0-0.5 m apart and
// some touch), FCL's distance between the true solids (fcl::Cylinderd,
// fcl::Boxd, GST_LIBCCD) against the monitor, per group of pairs (target,
// base, self) and over all pairs:
//  - never more clearance than FCL: monitor <= FCL + 1e-9, every case;
//  - within the stated bound (fsw/gnc/README.md): FCL - monitor <= the
//    largest radius (sum, for self pairs) of the group's pairs, plus FCL's
//    own tolerance (1e-5);
//  - capture-like cases (the tool's end over the target's face, stand-off
//    -2..50 cm, tilt <= 10 deg): the tool-body pair within 1e-9 of the
//    analytic face gap (and FCL within its tolerance of both).
// Prints the agreement table with the worst case and its configuration.
// FCL is linked into this test only, never into fsw/.
#include <gtest/gtest.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "fsw/gnc/clearance.hpp"
#include "fsw/model/algorithms.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "tests/unit/fsw/gnc/gnc_fixtures.hpp"

namespace {

using namespace syncarm;
using Eigen::Matrix3d;
using Eigen::Vector3d;

/// A solid for FCL: its geometry and pose in I, plus a bounding sphere.
struct TruthShape {
  std::shared_ptr<fcl::CollisionGeometryd> geom;
  // libfcl is built with Eigen's vectorization, this tree without
  // (EIGEN_DONT_VECTORIZE): FCL reads a Transform3d with aligned loads.
  alignas(32) fcl::Transform3d pose = fcl::Transform3d::Identity();
  Vector3d centre = Vector3d::Zero();
  double rho = 0.0;
};

/// A frame whose z axis is `z` (unit), centred at c.
fcl::Transform3d frameAlong(const Vector3d& z, const Vector3d& c) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = gnc::test::frameAlong(z);
  t.translation() = c;
  return t;
}

TruthShape cylinder(const Vector3d& p0, const Vector3d& p1, double r) {
  TruthShape s;
  const double len = (p1 - p0).norm();
  s.geom = std::make_shared<fcl::Cylinderd>(r, len);
  s.centre = 0.5 * (p0 + p1);
  s.pose = frameAlong((p1 - p0) / len, s.centre);
  s.rho = std::sqrt(0.25 * len * len + r * r);
  return s;
}

TruthShape box(const Vector3d& size, const model::Transform& oMf, const Vector3d& centreInF) {
  TruthShape s;
  s.geom = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
  s.centre = oMf.R * centreInF + oMf.p;
  s.pose.linear() = oMf.R;
  s.pose.translation() = s.centre;
  s.rho = 0.5 * size.norm();
  return s;
}

/// FCL's distance; a collision (FCL answers <= 0, signed distance off) is 0.
double fclDistance(const TruthShape& a, const TruthShape& b) {
  fcl::DistanceRequestd req;
  req.gjk_solver_type = fcl::GST_LIBCCD;
  req.enable_nearest_points = false;
  req.distance_tolerance = 1e-9;
  fcl::DistanceResultd res;
  const double d = fcl::distance(a.geom.get(), a.pose, b.geom.get(), b.pose, req, res);
  return d > 0.0 ? d : 0.0;
}

/// One random configuration: the robot's pose and the target's.
struct Sample {
  model::Configuration q;
  model::Transform oMt;
  bool capture = false;  ///< the tool's end over the face (exactness case)
};

class Cases {
 public:
  explicit Cases(const model::RobotModel& m) : m_model(m), m_data(m) {}

  Sample next(std::uint64_t k) {
    Sample s;
    s.q = model::Configuration::zero(m_model);
    for (int i = 0; i < m_model.n; ++i) s.q.qm[i] = u(-M_PI, M_PI);
    s.q.r0 = Vector3d(u(-1, 1), u(-1, 1), u(-1, 1));
    s.q.q0 = randomRotation();
    model::forwardKinematics(m_model, m_data, s.q);
    s.capture = k % 3 == 0;
    if (s.capture) {
      // The face point within 0.4 m of the axis (uniform by area), so the
      // tool's end (r 0.08, tilt <= 10 deg) lies over the face; z_T is x_EE
      // tilted up to 10 deg; the tip stands off -2..50 cm from the face.
      const Vector3d x = m_data.oMee.R.col(0);
      const double rr = 0.4 * std::sqrt(u(0, 1)), ph = u(-M_PI, M_PI);
      const Vector3d fp(rr * std::cos(ph), rr * std::sin(ph), -0.4);
      const Vector3d z = tilt(x, u(0, 10.0 * M_PI / 180.0));
      const fcl::Transform3d f = frameAlong(z, Vector3d::Zero());
      Matrix3d R = f.linear();
      const double roll = u(-M_PI, M_PI);
      R = R * Eigen::AngleAxisd(roll, Vector3d::UnitZ()).toRotationMatrix();
      s.oMt.R = R;
      const double standOff = u(-0.02, 0.5);
      s.oMt.p = m_data.oMee.p - R * (fp - standOff * Vector3d::UnitZ());
    } else {
      // A random point of the target's surface (a face, the side or a
      // panel) placed -5..50 cm from a random point of a random arm part's
      // axis, along its outward normal tilted at random; attitude random.
      const int part = static_cast<int>(u(0, m_model.n + 1 - 1e-9));
      Vector3d a0, a1;
      if (part < m_model.n) {
        a0 = m_data.oMi[part + 1].p;
        a1 = part + 1 < m_model.n ? m_data.oMi[part + 2].p : m_data.oMee.p;
      } else {
        a1 = m_data.oMee.p;
        a0 = a1 - 0.1 * m_data.oMee.R.col(0);
      }
      const Vector3d armPoint = a0 + u(0, 1) * (a1 - a0);
      Vector3d tp, nOut;
      const double pick = u(0, 1), side = u(0, 1) < 0.5 ? -1.0 : 1.0;
      if (pick < 0.25) {
        const double rr = 0.5 * std::sqrt(u(0, 1)), ph = u(-M_PI, M_PI);
        tp = Vector3d(rr * std::cos(ph), rr * std::sin(ph), 0.4 * side);
        nOut = side * Vector3d::UnitZ();
      } else if (pick < 0.5) {
        const double ph = u(-M_PI, M_PI);
        nOut = Vector3d(std::cos(ph), std::sin(ph), 0.0);
        tp = 0.5 * nOut + Vector3d(0, 0, u(-0.4, 0.4));
      } else {
        tp = Vector3d(u(-0.5, 0.5), (u(0, 1) < 0.5 ? -1 : 1) * u(0.5, 2.0), 0.01 * side);
        nOut = side * Vector3d::UnitZ();
      }
      const Vector3d dir = (nOut + 0.8 * (randomRotation() * Vector3d::UnitX())).normalized();
      const Vector3d off = u(-0.05, 0.5) * dir;
      s.oMt.R = randomRotation().toRotationMatrix();
      s.oMt.p = armPoint - s.oMt.R * (tp + off);
    }
    return s;
  }
  const model::RobotData& data() const { return m_data; }

 private:
  double u(double a, double b) { return a + (b - a) * m_unit(m_rng); }
  Eigen::Quaterniond randomRotation() {
    Eigen::Vector4d v(m_normal(m_rng), m_normal(m_rng), m_normal(m_rng), m_normal(m_rng));
    v.normalize();
    return Eigen::Quaterniond(v[0], v[1], v[2], v[3]);
  }
  /// x tilted by angle t about a random axis perpendicular to it.
  Vector3d tilt(const Vector3d& x, double t) {
    const Vector3d h = std::abs(x.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
    const Vector3d p = h.cross(x).normalized();
    const Vector3d axis = Eigen::AngleAxisd(u(-M_PI, M_PI), x) * p;
    return Eigen::AngleAxisd(t, axis) * x;
  }
  const model::RobotModel& m_model;
  model::RobotData m_data;
  std::mt19937_64 m_rng{20261224};
  std::uniform_real_distribution<double> m_unit{0.0, 1.0};
  std::normal_distribution<double> m_normal{0.0, 1.0};
};

/// Agreement of one group over the run.
struct Agreement {
  Agreement(const char* n, double b) : name(n), bound(b) {}
  const char* name;
  double bound;           ///< the stated bound, m
  std::uint64_t count = 0;
  double maxOver = -1e300;    ///< max (monitor - FCL): must be <= 1e-9
  double worstUnder = 0.0;    ///< max (FCL - monitor)
  std::uint64_t worstCase = 0;
  double worstMonitor = 0.0, worstTruth = 0.0;
  std::size_t worstPair = 0;
  std::vector<double> gaps;
  std::uint64_t contactsAgreed = 0, falseAlarms = 0, missed = 0;
  /// A distance is >= 0: the monitor's negative values (overlap possible)
  /// compare as 0, FCL's collisions are 0 already.
  void add(std::uint64_t k, double monitor, double truth, std::size_t pair) {
    const double mon = monitor > 0.0 ? monitor : 0.0;
    ++count;
    const double gap = truth - mon;
    maxOver = std::max(maxOver, -gap);
    if (gap > worstUnder) {
      worstUnder = gap, worstCase = k, worstMonitor = mon, worstTruth = truth, worstPair = pair;
    }
    gaps.push_back(gap);
    if (truth <= 0.0) (mon <= 0.0 ? contactsAgreed : missed) += 1;
    else if (mon <= 0.0) ++falseAlarms;
  }
  double median() {
    if (gaps.empty()) return 0.0;
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    return gaps[gaps.size() / 2];
  }
};

/// FCL's own accuracy here (GJK, libccd: it converges from above, within a
/// few 1e-6 m; the analytic capture cases measure it).
constexpr double kFclTolerance = 1e-5;

std::uint64_t caseCount() {
  const char* n = std::getenv("SYNCARM_CLEARANCE_CASES");
  return n != nullptr ? std::strtoull(n, nullptr, 10) : 100000;
}

/// The true solids of one case, for FCL.
struct Truth {
  std::vector<TruthShape> parts;  ///< links 1..n, then the tool
  TruthShape body, plus, minus, base;
  const TruthShape& other(const gnc::ClearancePair& p) const {
    switch (p.obstacle) {
      case gnc::Obstacle::kTargetBody: return body;
      case gnc::Obstacle::kPanelPlus: return plus;
      case gnc::Obstacle::kPanelMinus: return minus;
      case gnc::Obstacle::kBase: return base;
      default: return parts[p.other];
    }
  }
};

Truth makeTruth(int n, const model::RobotData& d, const model::Transform& oMt,
                const gnc::ClearanceGeometry& g) {
  Truth t;
  for (int i = 0; i < n; ++i) {
    t.parts.push_back(
        cylinder(d.oMi[i + 1].p, i + 1 < n ? d.oMi[i + 2].p : d.oMee.p, g.linkRadius));
  }
  const Vector3d x = d.oMee.R.col(0);
  t.parts.push_back(cylinder(d.oMee.p - g.toolLength * x, d.oMee.p, g.toolRadius));
  t.body.geom = std::make_shared<fcl::Cylinderd>(g.targetRadius, g.targetHeight);
  t.body.pose.linear() = oMt.R;
  t.body.pose.translation() = oMt.p;
  t.body.centre = oMt.p;
  t.body.rho = std::hypot(g.targetRadius, 0.5 * g.targetHeight);
  const Vector3d panel(g.panelWidth, g.panelOuter - g.panelInner, g.panelThickness);
  const double yc = 0.5 * (g.panelOuter + g.panelInner);
  t.plus = box(panel, oMt, Vector3d(0, yc, 0));
  t.minus = box(panel, oMt, Vector3d(0, -yc, 0));
  t.base = box(Vector3d(g.baseX, g.baseY, g.baseZ), d.oMi[0], Vector3d::Zero());
  return t;
}

/// The true smallest distance over the pairs of group `bit`: FCL on the
/// pairs in order of their bounding spheres' gap, stopping once that gap
/// reaches the smallest distance found. Sets `pair`; counts FCL calls.
double truthMin(const Truth& t, const gnc::ClearanceMonitor& mon, unsigned bit, std::size_t& pair,
                std::uint64_t& calls) {
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t p = 0; p < mon.pairCount(); ++p) {
    const gnc::ClearancePair& cp = mon.pairs()[p];
    if (gnc::ClearanceMonitor::groupOf(cp) != bit) continue;
    const TruthShape& a = t.parts[cp.part];
    const TruthShape& b = t.other(cp);
    order.emplace_back((a.centre - b.centre).norm() - a.rho - b.rho, p);
  }
  std::sort(order.begin(), order.end());
  double truth = 1e300;
  for (const auto& [lb, p] : order) {
    if (lb >= truth) break;
    const double d = fclDistance(t.parts[mon.pairs()[p].part], t.other(mon.pairs()[p]));
    ++calls;
    if (d < truth) truth = d, pair = p;
  }
  return truth;
}

/// The exact gap of the tool over the target's -z_T face: -H/2 minus the
/// tool's largest z_T (its half width along z_T about its centre).
double faceGap(const model::RobotData& d, const model::Transform& oMt,
               const gnc::ClearanceGeometry& g) {
  const Vector3d x = d.oMee.R.col(0);
  const Matrix3d Rt = oMt.R.transpose();
  const Vector3d a = Rt * x, c = Rt * (d.oMee.p - 0.5 * g.toolLength * x - oMt.p);
  const double top = c.z() + 0.5 * g.toolLength * std::abs(a.z()) +
                     g.toolRadius * std::sqrt(std::max(0.0, 1.0 - a.z() * a.z()));
  return std::max(0.0, -0.5 * g.targetHeight - top);
}

void printTable(Agreement* const* rows, std::size_t n, std::uint64_t cases,
                std::uint64_t calls) {
  std::printf("clearance monitor vs FCL 0.7 (GST_LIBCCD), %" PRIu64
              " random configurations, %" PRIu64 " FCL distance calls\n", cases, calls);
  std::printf("| group | cases | max over-estimate (m) | worst under-estimate (m) | median gap (m) | "
              "contacts agreed | false alarms | missed | stated bound (m) |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (std::size_t i = 0; i < n; ++i) {
    Agreement* a = rows[i];
    std::printf("| %s | %" PRIu64 " | %.3g | %.4g | %.3g | %" PRIu64 " | %" PRIu64 " | %" PRIu64
                " | %.3g |\n", a->name, a->count, a->maxOver, a->worstUnder, a->median(),
                a->contactsAgreed, a->falseAlarms, a->missed, a->bound);
  }
}

/// The worst case of a row, re-generated from the seed, with its configuration.
void printWorst(const Agreement& a, const model::RobotModel& m,
                const gnc::ClearanceMonitor& mon) {
  Cases again(m);
  Sample s;
  for (std::uint64_t k = 0; k <= a.worstCase; ++k) s = again.next(k);
  const gnc::ClearancePair& p = mon.pairs()[a.worstPair];
  std::printf("worst %s: case %" PRIu64 ", pair (part %d, obstacle %d, other %d): monitor %.6f m, "
              "truth %.6f m\n  qm [", a.name, a.worstCase, p.part, static_cast<int>(p.obstacle),
              p.other, a.worstMonitor, a.worstTruth);
  for (int i = 0; i < m.n; ++i) std::printf("%s%.4f", i ? ", " : "", s.q.qm[i]);
  const Eigen::Quaterniond qt(s.oMt.R);
  std::printf("] rad, r0 [%.4f, %.4f, %.4f], q0 [%.4f, %.4f, %.4f, %.4f], target p [%.4f, %.4f, "
              "%.4f] q [%.4f, %.4f, %.4f, %.4f]\n", s.q.r0.x(), s.q.r0.y(), s.q.r0.z(), s.q.q0.w(),
              s.q.q0.x(), s.q.q0.y(), s.q.q0.z(), s.oMt.p.x(), s.oMt.p.y(), s.oMt.p.z(), qt.w(),
              qt.x(), qt.y(), qt.z());
}

TEST(ClearanceVsFcl, NeverMoreThanFclAndWithinTheStatedBound) {
  model::RobotModel m;
  ASSERT_TRUE(model::loadUrdfFile("sim/models/servicer.urdf", m).ok());
  const gnc::ClearanceGeometry g;
  gnc::ClearanceMonitor mon;
  ASSERT_EQ(mon.configure(m.n, g), gnc::Status::kOk);
  const double rMax = std::max(g.linkRadius, g.toolRadius), rSum = g.toolRadius + g.linkRadius;
  Agreement target{"target", rMax + kFclTolerance}, base{"base", rMax + kFclTolerance},
      self{"self", rSum + kFclTolerance}, all{"all pairs", rSum + kFclTolerance},
      capture{"capture tool-face", kFclTolerance},
      captureExact{"capture tool-face vs analytic", 1e-9},
      fclOnFace{"(FCL vs analytic, capture)", kFclTolerance};
  Agreement* groups[] = {&target, &base, &self};
  const unsigned bits[] = {gnc::kGroupTarget, gnc::kGroupBase, gnc::kGroupSelf};
  const std::uint64_t n = caseCount();
  std::uint64_t calls = 0;
  Cases cases(m);
  for (std::uint64_t k = 0; k < n; ++k) {
    const Sample s = cases.next(k);
    const model::RobotData& d = cases.data();
    const Truth t = makeTruth(m.n, d, s.oMt, g);
    double truthAll = 1e300, monAll = 1e300;
    std::size_t truthAllPair = 0;
    for (int gi = 0; gi < 3; ++gi) {
      std::size_t pair = 0;
      const double truth = truthMin(t, mon, bits[gi], pair, calls);
      gnc::ClearanceResult r;
      ASSERT_EQ(mon.check(m, d, s.oMt, r, bits[gi]), gnc::Status::kOk);
      groups[gi]->add(k, r.clearance, truth, pair);
      ASSERT_LE(r.clearance, truth + 1e-9) << groups[gi]->name << " case " << k << " pair " << pair;
      if (truth < truthAll) truthAll = truth, truthAllPair = pair;
      monAll = std::min(monAll, r.clearance);
      if (gi == 0 && s.capture) {
        // Pair 0, the tool against the target body, is always refined; the
        // tool lies over the face, so the exact gap is the face plane's.
        const double f = fclDistance(t.parts[m.n], t.body), exact = faceGap(d, s.oMt, g);
        ++calls;
        capture.add(k, r.distance[0], f, 0);
        captureExact.add(k, r.distance[0], exact, 0);
        fclOnFace.add(k, exact, f, 0);
      }
    }
    gnc::ClearanceResult r;
    ASSERT_EQ(mon.check(m, d, s.oMt, r), gnc::Status::kOk);
    ASSERT_EQ(r.clearance, monAll) << "all pairs at once: the smallest group minimum, case " << k;
    all.add(k, r.clearance, truthAll, truthAllPair);
  }
  Agreement* rows[] = {&target, &base, &self, &all, &capture, &captureExact, &fclOnFace};
  printTable(rows, std::size(rows), n, calls);
  for (Agreement* a : rows) printWorst(*a, m, mon);
  for (Agreement* a : rows) {
    EXPECT_LE(a->maxOver, 1e-9) << a->name << ": more clearance than FCL";
    EXPECT_LE(a->worstUnder, a->bound) << a->name << ": beyond the stated bound";
    EXPECT_EQ(a->missed, 0u) << a->name;
  }
}

}  // namespace
