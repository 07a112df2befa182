#include "fsw/gnc/ee_state.hpp"

#include <algorithm>
#include <cmath>

#include "fsw/core/det_math.hpp"

namespace syncarm::gnc {

EeState measureEe(const model::RobotModel& model, model::RobotData& data, const RobotState& x) {
  const model::Jacobian6U& J = model::eeJacobian(model, data, x.q);
  EeState ee;
  ee.R = data.oMee.R;
  ee.p = data.oMee.p;
  model::Vector6 twist;
  twist.noalias() = J * x.u;
  ee.w = twist.head<3>();
  ee.v = twist.tail<3>();
  return ee;
}

double rotationAngle(const Eigen::Matrix3d& R) {
  // atan2 of |vee(R - R^T)| / 2 = sin(theta) and (tr R - 1) / 2 = cos(theta).
  const Eigen::Vector3d s(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  return det::atan2(0.5 * s.norm(), c);
}

EeErrors eeErrors(const Eigen::Quaterniond& qIB, const EeState& ee, const EeState& desired) {
  EeErrors e;
  e.r = qIB.conjugate() * (desired.p - ee.p);
  e.rNorm = e.r.norm();
  e.rAx = std::abs(e.r.x());
  e.rTx = e.r.tail<2>().norm();
  e.theta = rotationAngle(ee.R.transpose() * desired.R);
  return e;
}

}  // namespace syncarm::gnc
