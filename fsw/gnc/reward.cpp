#include "fsw/gnc/reward.hpp"

namespace syncarm::gnc {

double potential(const EeErrors& e) {
  return -e.rNorm + 10.0 / (1.0 + e.rAx) + 10.0 / (1.0 + e.rTx) + 10.0 / (1.0 + e.theta);
}

double Reward::step(const EeErrors& e) {
  const double u = potential(e);
  const double dU = u - m_previous;
  m_previous = u;
  double r = dU >= 0.0 ? dU : m_params.negativeScale * dU;
  const SuccessThresholds& t = m_params.bonusThresholds;
  if (e.rAx < t.position && e.rTx < t.position && e.theta < t.angle) r += m_params.bonus;
  return r;
}

}  // namespace syncarm::gnc
