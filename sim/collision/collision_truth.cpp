#include "sim/collision/collision_truth.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "fsw/core/assert.hpp"

namespace syncarm::sim {

struct TruthSolid {
  std::shared_ptr<fcl::CollisionGeometryd> geom;
  model::Transform local;  ///< in its body's frame (arm, base) or in T (target)
  int body = -1;           ///< robot body it rides on; -1: the target
  // libfcl is built with Eigen's vectorization, this tree without
  // (EIGEN_DONT_VECTORIZE): FCL reads a Transform3d with aligned loads.
  alignas(32) fcl::Transform3d pose = fcl::Transform3d::Identity();
};

namespace {

std::shared_ptr<fcl::CollisionGeometryd> geometryOf(const model::CollisionShape& s) {
  switch (s.kind) {
    case model::ShapeKind::kBox: return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case model::ShapeKind::kCylinder: return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    case model::ShapeKind::kSphere: return std::make_shared<fcl::Sphered>(s.size.x());
  }
  return nullptr;
}

TruthSolid solid(std::shared_ptr<fcl::CollisionGeometryd> g, const model::Transform& local, int body) {
  TruthSolid s;
  s.geom = std::move(g);
  s.local = local;
  s.body = body;
  return s;
}


/// A panel's box: full sides and centre in T.
TruthSolid panelSolid(const PanelGeometry& p) {
  model::Transform local;
  local.p = Eigen::Vector3d(0.0, 0.5 * (p.yFrom + p.yTo), 0.0);
  return solid(std::make_shared<fcl::Boxd>(p.xExtent, p.yTo - p.yFrom, p.thickness), local, -1);
}

}  // namespace

CollisionTruth::CollisionTruth() = default;
CollisionTruth::~CollisionTruth() = default;
CollisionTruth::CollisionTruth(CollisionTruth&&) noexcept = default;
CollisionTruth& CollisionTruth::operator=(CollisionTruth&&) noexcept = default;

void CollisionTruth::configure(const model::RobotModel& m, const TargetGeometry& target,
                               const gnc::ClearanceGeometry& belief, TruthSearch search) {
  if (m_monitor.configure(m.n, belief) != gnc::Status::kOk) {
    throw std::invalid_argument("collision truth: the clearance monitor refuses the geometry");
  }
  m_n = m.n;
  m_search = matchesContract(m, target, belief) ? search : TruthSearch::kEveryPair;
  m_parts.assign(static_cast<std::size_t>(m.n + 1), {});
  m_partNames.clear();
  for (int i = 1; i <= m.n; ++i) m_partNames.emplace_back(m.bodyName[i].data());
  m_partNames.emplace_back("tool");
  bool any = false;
  for (int i = 1; i <= m.n; ++i) {
    for (int k = 0; k < m.collision[i].count; ++k) {
      const model::CollisionShape& s = m.collision[i].shape[static_cast<std::size_t>(k)];
      m_parts[static_cast<std::size_t>(isToolShape(m, i, s) ? m.n : i - 1)].push_back(solid(geometryOf(s), s.origin, i));
      any = true;
    }
  }
  if (!any) throw std::invalid_argument("collision truth: the URDF's arm has no <collision> solids");
  m_base.clear();
  for (int k = 0; k < m.collision[0].count; ++k) {
    const model::CollisionShape& s = m.collision[0].shape[static_cast<std::size_t>(k)];
    m_base.push_back(solid(geometryOf(s), s.origin, 0));
  }
  m_body.assign(1, solid(std::make_shared<fcl::Cylinderd>(target.radius, target.height), {}, -1));
  m_plus.clear();
  m_minus.clear();
  for (const PanelGeometry& p : target.panels) (p.yFrom + p.yTo > 0.0 ? m_plus : m_minus).push_back(panelSolid(p));
}

void CollisionTruth::place(const model::RobotData& d, const model::Transform& oMt) {
  const auto put = [&](TruthSolid& s) {
    const model::Transform f = (s.body < 0 ? oMt : d.oMi[static_cast<std::size_t>(s.body)]) * s.local;
    s.pose.linear() = f.R;
    s.pose.translation() = f.p;
  };
  for (auto& part : m_parts) std::for_each(part.begin(), part.end(), put);
  for (auto* list : {&m_base, &m_body, &m_plus, &m_minus}) std::for_each(list->begin(), list->end(), put);
}

double CollisionTruth::fclPair(const gnc::ClearancePair& p, int& calls) const {
  const std::vector<TruthSolid>* other = nullptr;
  switch (p.obstacle) {
    case gnc::Obstacle::kLink: other = &m_parts[p.other]; break;
    case gnc::Obstacle::kBase: other = &m_base; break;
    case gnc::Obstacle::kTargetBody: other = &m_body; break;
    case gnc::Obstacle::kPanelPlus: other = &m_plus; break;
    case gnc::Obstacle::kPanelMinus: other = &m_minus; break;
  }
  fcl::DistanceRequestd req;
  req.gjk_solver_type = fcl::GST_INDEP;
  req.enable_nearest_points = false;
  req.distance_tolerance = 1e-9;
  double best = 1e300;
  for (const TruthSolid& a : m_parts[p.part]) {
    for (const TruthSolid& b : *other) {
      fcl::DistanceResultd res;
      const double dist = fcl::distance(a.geom.get(), a.pose, b.geom.get(), b.pose, req, res);
      ++calls;
      best = std::min(best, dist > 0.0 ? dist : 0.0);  // signed distance off: <= 0 is contact
    }
  }
  return best;
}

TruthClearance CollisionTruth::check(const model::RobotModel& model, const model::RobotData& data,
                                     const model::Transform& oMt) {
  TruthClearance out;
  place(data, oMt);
  const std::size_t n = m_monitor.pairCount();
  if (m_search == TruthSearch::kEveryPair) {
    for (std::size_t k = 0; k < n; ++k) {
      m_pairFcl[k] = true;
      m_pairDistance[k] = fclPair(m_monitor.pairs()[k], out.fclCalls);
      keepSmaller(out, k, m_pairDistance[k]);
    }
  } else {
    for (const gnc::PairGroup g : {gnc::kGroupTarget, gnc::kGroupBase, gnc::kGroupSelf}) searchGroup(model, data, oMt, g, out);
  }
  out.contact = out.distance <= 0.0;
  return out;
}

void CollisionTruth::keepSmaller(TruthClearance& out, std::size_t k, double v) const {
  // Ties go to the lower pair index: the order FCL on every pair would give.
  if (v < out.distance || (v == out.distance && k < out.pairIndex)) {
    out.distance = v;
    out.pair = m_monitor.pairs()[k];
    out.pairIndex = k;
  }
}

void CollisionTruth::searchGroup(const model::RobotModel& model, const model::RobotData& data,
                                 const model::Transform& oMt, gnc::PairGroup group, TruthClearance& out) {
  // The monitor's value of each pair is a certified lower bound of its
  // distance. In increasing bound order, FCL each pair until the next bound
  // is above the best FCL value: no pair left can be nearer. The group's
  // minimum, its pair and any contact are then FCL's on every pair's.
  gnc::ClearanceResult bounds;
  const gnc::Status st = m_monitor.check(model, data, oMt, bounds, group);
  SYNCARM_ASSERT(st == gnc::Status::kOk);  // the plant's own state: a failure is a bug
  std::size_t count = 0;
  for (std::size_t k = 0; k < m_monitor.pairCount(); ++k) {
    if (gnc::ClearanceMonitor::groupOf(m_monitor.pairs()[k]) != group) continue;
    m_order[count++] = k;
    m_pairFcl[k] = false;
    m_pairDistance[k] = bounds.distance[k];
  }
  if (m_search == TruthSearch::kMonitor) {
    for (std::size_t i = 0; i < count; ++i) keepSmaller(out, m_order[i], bounds.distance[m_order[i]]);
    return;
  }
  std::sort(m_order.begin(), m_order.begin() + static_cast<std::ptrdiff_t>(count),
            [&bounds](std::size_t a, std::size_t b) {
              return bounds.distance[a] < bounds.distance[b] || (bounds.distance[a] == bounds.distance[b] && a < b);
            });
  double best = 1e300;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t k = m_order[i];
    if (bounds.distance[k] > best) break;  // equal bounds still run: a tie keeps the lower index
    const double v = fclPair(m_monitor.pairs()[k], out.fclCalls);
    m_pairFcl[k] = true;
    m_pairDistance[k] = v;
    best = std::min(best, v);
    keepSmaller(out, k, v);
  }
}

std::string CollisionTruth::partName(int part) const {
  return part >= 0 && part <= m_n ? m_partNames[static_cast<std::size_t>(part)] : std::string("?");
}

std::string CollisionTruth::obstacleName(const gnc::ClearancePair& p) const {
  switch (p.obstacle) {
    case gnc::Obstacle::kLink: return partName(p.other);
    case gnc::Obstacle::kBase: return "base";
    case gnc::Obstacle::kTargetBody: return "target_body";
    case gnc::Obstacle::kPanelPlus: return "panel+";
    case gnc::Obstacle::kPanelMinus: return "panel-";
  }
  return "?";
}

}  // namespace syncarm::sim
