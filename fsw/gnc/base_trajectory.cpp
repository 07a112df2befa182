#include "fsw/gnc/base_trajectory.hpp"

#include "fsw/model/rotation.hpp"

namespace syncarm::gnc {

void BaseTrajectory::configure(const Eigen::Vector3d& r0, const Eigen::Quaterniond& q0,
                               const Eigen::Vector3d& w0) {
  m_r0 = r0;
  m_q0 = q0.normalized();
  m_w0 = w0;
}

BaseReference BaseTrajectory::at(double t) const {
  BaseReference ref;
  ref.r0 = m_r0;
  ref.w0 = m_w0;
  const double rate = m_w0.norm();
  if (rate > 0.0) {
    const Eigen::Quaterniond spin = model::axisAngleQuaternion(m_w0 / rate, rate * t);
    ref.q0 = (m_q0 * spin).normalized();
  } else {
    ref.q0 = m_q0;
  }
  return ref;
}

}  // namespace syncarm::gnc
