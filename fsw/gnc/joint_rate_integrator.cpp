#include "fsw/gnc/joint_rate_integrator.hpp"

namespace syncarm::gnc {

void JointRateIntegrator::reset(const ArmVector& qm) {
  m_qm = qm;
  m_qmdot.setZero();
}

}  // namespace syncarm::gnc
