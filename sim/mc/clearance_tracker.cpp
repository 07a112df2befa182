#include "sim/mc/clearance_tracker.hpp"

#include <cstdio>

#include "fsw/model/algorithms.hpp"

namespace syncarm::sim {

namespace {
void setName(PlaceName& dst, const std::string& src) { std::snprintf(dst.data(), dst.size(), "%s", src.c_str()); }
}  // namespace

void ClearanceTracker::configure(const model::RobotModel& model, const TargetGeometry& target,
                                 const gnc::ClearanceGeometry& belief, TruthSearch search, unsigned terminate) {
  m_truth.configure(model, target, belief, search);
  m_terminate = terminate;
  m_model = &model;
  m_data.emplace(model);
  reset();
}

void ClearanceTracker::reset() {
  m_summary = ClearanceSummary{};
  m_last = TruthClearance{};
  beginStep();
}

void ClearanceTracker::tick(const PlantState& s, double t) {
  model::forwardKinematics(*m_model, *m_data, s.q);
  model::Transform oMt;
  oMt.R = s.target.q.toRotationMatrix();
  oMt.p.setZero();  // I's origin is the target's CoM (SPEC §2)
  const TruthClearance c = m_truth.check(*m_model, *m_data, oMt);
  m_last = c;
  m_summary.fclCalls += static_cast<std::uint64_t>(c.fclCalls);
  ++m_stepTicks;
  if (c.distance < m_stepMin) m_stepMin = c.distance;
  bool contact = false;
  for (std::size_t k = 0; k < m_truth.monitor().pairCount(); ++k) {
    const gnc::PairGroup g = gnc::ClearanceMonitor::groupOf(m_truth.monitor().pairs()[k]);
    const std::size_t gi = g == gnc::kGroupTarget ? 0 : g == gnc::kGroupBase ? 1 : 2;
    const double v = m_truth.pairDistance(k);
    if (v < m_summary.groupMin[gi]) m_summary.groupMin[gi] = v;
    if (v <= 0.0) {
      contact = contact || (m_terminate & g) != 0u;
      m_summary.selfContact = m_summary.selfContact || g == gnc::kGroupSelf;
    }
  }
  if (contact && !m_summary.contact) m_summary.contact = true, m_summary.contactT = t;
  if (c.distance < m_summary.minClearance) {
    m_summary.minClearance = c.distance;
    m_summary.t = t;
    setName(m_summary.part, m_truth.partName(c.pair.part));
    setName(m_summary.body, m_truth.obstacleName(c.pair));
  }
}

void ClearanceTracker::lastPlace(PlaceName& part, PlaceName& body) const {
  part = PlaceName{};
  body = PlaceName{};
  if (m_last.distance >= 1e300) return;  // no check yet
  setName(part, m_truth.partName(m_last.pair.part));
  setName(body, m_truth.obstacleName(m_last.pair));
}

}  // namespace syncarm::sim
