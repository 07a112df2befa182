#include "fsw/app/gnc_ports.hpp"

namespace syncarm::app {
namespace {

constexpr std::size_t idx(int i) { return static_cast<std::size_t>(i); }

}  // namespace

void readState(const NavFrame& n, gnc::RobotState& x) noexcept {
  x.q.r0 = Eigen::Vector3d(n.r0[0], n.r0[1], n.r0[2]);
  x.q.q0 = Eigen::Quaterniond(n.q0[0], n.q0[1], n.q0[2], n.q0[3]);
  x.q.qm.resize(gnc::kArmJoints);  // inline storage: never allocates
  x.u.resize(gnc::kDof);
  for (int i = 0; i < 3; ++i) {
    x.u(i) = n.w0[idx(i)];
    x.u(3 + i) = n.r0dot[idx(i)];
  }
  for (int i = 0; i < gnc::kArmJoints; ++i) {
    x.q.qm(i) = n.qm[idx(i)];
    x.u(6 + i) = n.qmdot[idx(i)];
  }
}

gnc::EeState readDesired(const NavFrame& n) noexcept {
  gnc::EeState d;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) d.R(r, c) = n.eeR[idx(3 * r + c)];
    d.p(r) = n.eeP[idx(r)];
    d.w(r) = n.eeW[idx(r)];
    d.v(r) = n.eeV[idx(r)];
  }
  return d;
}

model::TargetState readTarget(const NavFrame& n) noexcept {
  model::TargetState t;
  t.q = Eigen::Quaterniond(n.targetQ[0], n.targetQ[1], n.targetQ[2], n.targetQ[3]);
  t.w = Eigen::Vector3d(n.targetW[0], n.targetW[1], n.targetW[2]);
  return t;
}

void writeState(const gnc::RobotState& x, const gnc::EeState& desired,
                const model::TargetState& target, NavFrame& n) noexcept {
  n.q0 = {x.q.q0.w(), x.q.q0.x(), x.q.q0.y(), x.q.q0.z()};
  n.targetQ = {target.q.w(), target.q.x(), target.q.y(), target.q.z()};
  n.targetW = {target.w.x(), target.w.y(), target.w.z()};
  for (int i = 0; i < 3; ++i) {
    n.r0[idx(i)] = x.q.r0(i);
    n.w0[idx(i)] = x.u(i);
    n.r0dot[idx(i)] = x.u(3 + i);
    n.eeP[idx(i)] = desired.p(i);
    n.eeW[idx(i)] = desired.w(i);
    n.eeV[idx(i)] = desired.v(i);
    for (int c = 0; c < 3; ++c) n.eeR[idx(3 * i + c)] = desired.R(i, c);
  }
  for (int i = 0; i < gnc::kArmJoints; ++i) {
    n.qm[idx(i)] = x.q.qm(i);
    n.qmdot[idx(i)] = x.u(6 + i);
  }
}

}  // namespace syncarm::app
