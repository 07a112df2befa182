#include "fsw/gnc/success_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace syncarm::gnc {

Status SuccessMonitor::configure(const SuccessThresholds& thresholds, double dt) {
  if (!(dt > 0.0) || !(thresholds.position > 0.0) || !(thresholds.angle > 0.0) ||
      !(thresholds.hold >= 0.0)) {
    return Status::kBadArgument;
  }
  m_thresholds = thresholds;
  m_dt = dt;
  // Counted in samples so that 30 s / 0.3 s is exactly 100, not 99.999...
  m_holdSamples = static_cast<std::int64_t>(std::ceil(thresholds.hold / dt - 1e-9));
  reset();
  return Status::kOk;
}

void SuccessMonitor::reset() {
  m_run = 0;
  m_longest = 0;
  m_total = 0;
  m_report = {};
}

bool SuccessMonitor::inside(const EeErrors& e) const {
  return e.rAx < m_thresholds.position && e.rTx < m_thresholds.position &&
         e.theta < m_thresholds.angle;
}

bool SuccessMonitor::update(double t, const EeErrors& e) {
  const bool in = inside(e);
  if (in) {
    ++m_run;
    ++m_total;
    if (!m_report.entered) {
      m_report.entered = true;
      m_report.firstEntryTime = t;
    }
  } else {
    m_run = 0;
  }
  m_longest = std::max(m_longest, m_run);
  m_report.longestInside = static_cast<double>(m_longest) * m_dt;
  m_report.totalInside = static_cast<double>(m_total) * m_dt;
  m_report.success = m_longest >= m_holdSamples && m_longest > 0;
  m_report.final = e;
  return in;
}

}  // namespace syncarm::gnc
