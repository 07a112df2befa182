#include "fsw/gnc/observation.hpp"

namespace syncarm::gnc {

Observation buildObservation(const RobotState& x, const EeState& ee, const EeState& desired) {
  Observation o;
  const Eigen::Matrix3d RBI = x.q.q0.toRotationMatrix().transpose();
  o.segment<kArmJoints>(kObsQm) = x.q.qm.head<kArmJoints>();
  o.segment<kArmJoints>(kObsQmdot) = x.u.segment<kArmJoints>(6);
  o.segment<3>(kObsR) = RBI * (desired.p - ee.p);
  const Eigen::Matrix3d dcm = ee.R.transpose() * desired.R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) o(kObsDcm + 3 * i + j) = dcm(i, j);
  }
  o.segment<3>(kObsV) = RBI * (desired.v - ee.v);
  o.segment<3>(kObsW) = RBI * (desired.w - ee.w);
  return o;
}

}  // namespace syncarm::gnc
