#include "fsw/app/mission_ports.hpp"

namespace syncarm::app {

NavSample toNav(const gnc::RobotState& x, const gnc::EeState& desired) noexcept {
  NavSample n{};
  for (int i = 0; i < 3; ++i) n.r0[i] = x.q.r0(i);
  n.q0[0] = x.q.q0.w();
  n.q0[1] = x.q.q0.x();
  n.q0[2] = x.q.q0.y();
  n.q0[3] = x.q.q0.z();
  for (int i = 0; i < gnc::kArmJoints; ++i) n.qm[i] = x.q.qm(i);
  for (int i = 0; i < kDof; ++i) n.u[i] = x.u(i);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) n.desR[3 * r + c] = desired.R(r, c);
    n.desP[r] = desired.p(r);
    n.desW[r] = desired.w(r);
    n.desV[r] = desired.v(r);
  }
  return n;
}

void fromNav(const NavSample& n, gnc::RobotState& x) noexcept {
  x.q.r0 = Eigen::Vector3d(n.r0[0], n.r0[1], n.r0[2]);
  x.q.q0 = Eigen::Quaterniond(n.q0[0], n.q0[1], n.q0[2], n.q0[3]);
  x.q.qm.resize(gnc::kArmJoints);  // inline storage: never allocates
  for (int i = 0; i < gnc::kArmJoints; ++i) x.q.qm(i) = n.qm[i];
  x.u.resize(kDof);
  for (int i = 0; i < kDof; ++i) x.u(i) = n.u[i];
}

gnc::EeState desiredFromNav(const NavSample& n) noexcept {
  gnc::EeState d;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) d.R(r, c) = n.desR[3 * r + c];
    d.p(r) = n.desP[r];
    d.w(r) = n.desW[r];
    d.v(r) = n.desV[r];
  }
  return d;
}

}  // namespace syncarm::app
