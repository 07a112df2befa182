#include "sim/mc/initial_state.hpp"

namespace syncarm::sim {

PlantState initialState(const ScenarioSample& s, int n) {
  PlantState x;
  x.q.r0 = Eigen::Vector3d(0.0, 0.0, -s.distance);
  x.q.q0 = ScenarioSample::baseAttitude0();
  x.q.qm = s.qm0.head(n);
  x.u = model::VectorU::Zero(6 + n);
  x.u(0) = s.spinRate + s.spinError;  // Eq. 14 / 16: w0 = [wT + w_err, 0, 0] in B
  x.target.q = Eigen::Quaterniond::Identity();
  x.target.w = Eigen::Vector3d(0.0, 0.0, s.spinRate);
  return x;
}

gnc::EeState desiredEeState(const ScenarioSample& sample, const model::TargetState& s) {
  gnc::EeState d;
  const Eigen::Matrix3d RIT = s.q.toRotationMatrix();
  d.p = RIT * sample.eePositionT;
  d.R = RIT * sample.eeRotationT;
  d.w = RIT * s.w;
  d.v = d.w.cross(d.p);  // the target's CoM is fixed at I's origin
  return d;
}

}  // namespace syncarm::sim
