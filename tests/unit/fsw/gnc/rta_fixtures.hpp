#pragma once
// Helpers for the run-time assurance tests: scripted laws, and a kinematic
// rig (the arm follows its command exactly, qm += dt cmd; the base and the
// target turn at their rates, by Eigen's AngleAxis: an integration of its
// own, not the guard's det::sincos prediction).

#include <functional>

#include "fsw/gnc/closed_loop.hpp"
#include "fsw/gnc/guidance.hpp"
#include "fsw/gnc/rta_guidance.hpp"
#include <gtest/gtest.h>

#include "fsw/model/algorithms.hpp"
#include "tests/unit/fsw/gnc/gnc_fixtures.hpp"

namespace syncarm::gnc::test {

/// A law whose command is a function of the step index and the input; it
/// counts its steps and resets and keeps its last command.
class ScriptLaw final : public GuidanceLaw {
 public:
  using Fn = std::function<Status(int step, const GuidanceInput&, ArmVector&)>;
  explicit ScriptLaw(Fn f) : m_f(std::move(f)) {}
  void reset() override {
    ++resets;
    steps = 0;
  }
  Status step(const GuidanceInput& in, ArmVector& cmd) override {
    cmd.setZero();
    const Status s = m_f(steps++, in, cmd);
    last = cmd;
    return s;
  }
  int steps = 0;
  int resets = 0;
  ArmVector last = ArmVector::Zero();

 private:
  Fn m_f;
};

/// A law that always commands `c`.
inline ScriptLaw constantLaw(const ArmVector& c) {
  return ScriptLaw([c](int, const GuidanceInput&, ArmVector& out) {
    out = c;
    return Status::kOk;
  });
}

/// The agent step, s (SPEC §4).
inline constexpr double kDt = 0.3;

/// The kinematic rig: a state, a fixed desired EE state and a target.
struct Rig {
  explicit Rig(const model::RobotModel& m) : model(m), data(m) {}

  /// Senses and runs `law` once; the command into cmd, the status returned.
  Status guideOnce(GuidanceLaw& law, ArmVector& cmd) {
    const Sensing s = sense(model, data, x, desired);
    return guide(law, s, x, desired, target, t, cmd);
  }
  /// One agent step: the arm at cmd (exactly), the base and target turned.
  void apply(const ArmVector& cmd) {
    x.q.qm += kDt * cmd;
    x.u.tail<kArmJoints>() = cmd;
    x.q.r0 += kDt * x.u.segment<3>(3);
    const Eigen::Vector3d w0 = x.u.head<3>();
    if (w0.norm() > 0.0) x.q.q0 = x.q.q0 * Eigen::AngleAxisd(kDt * w0.norm(), w0.normalized());
    if (target.w.norm() > 0.0) {
      target.q = target.q * Eigen::AngleAxisd(kDt * target.w.norm(), target.w.normalized());
    }
    t += kDt;
  }
  /// The EE pose now (FK), in I.
  model::Transform ee() { return model::forwardKinematics(model, data, x.q); }

  const model::RobotModel& model;
  model::RobotData data;
  RobotState x = nominalState();
  EeState desired;
  model::TargetState target;
  double t = 0.0;
};

/// The Eq. 15 state with the base moved along z_I so that the EE tip is
/// `gap` m in front of the target's -z_T face (z_I = -0.4 m; target at rest,
/// q_IT = 1), x_EE along +z_I; the desired EE state is the pose there.
inline void facingTheFace(Rig& r, double gap) {
  r.x = nominalState();
  const model::Transform e = r.ee();
  r.x.q.r0.z() += (-0.4 - gap) - e.p.z();
  const model::Transform e2 = r.ee();
  r.desired.R = e2.R;
  r.desired.p = e2.p;
}

/// The guard's default setup, switched on.
inline RtaSetup enabled() {
  RtaSetup s;
  s.params.enabled = true;
  return s;
}

class RtaTest : public ::testing::Test {
 protected:
  void SetUp() override { model = test::loadServicer(); }
  model::RobotModel model;
};

/// Joint rates that move the EE along +x_EE at `speed` (m/s; least squares),
/// scaled to the rate limit: a law that aims the tool into whatever it faces.
inline ScriptLaw intoTheFace(const model::RobotModel& m, double speed) {
  return ScriptLaw([&m, speed](int, const GuidanceInput& in, ArmVector& cmd) {
    model::RobotData d(m);
    const ArmJacobian J = armJacobian(model::eeJacobian(m, d, in.state.q));
    Eigen::Matrix<double, 6, 1> xi = Eigen::Matrix<double, 6, 1>::Zero();
    xi.tail<3>() = speed * d.oMee.R.col(0);
    cmd = J.transpose() * (J * J.transpose()).ldlt().solve(xi);
    const double peak = cmd.cwiseAbs().maxCoeff();
    const double limit = RtaSetup{}.rateLimit;
    if (peak > limit) cmd *= limit / peak;
    return Status::kOk;
  });
}

}  // namespace syncarm::gnc::test
