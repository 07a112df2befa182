#pragma once
// SPEC §5 written out for the control tests, with SPEC's numbers, not the
// flight configuration's: tau = Eq. 8 (gnc::FeedbackLinearizationController,
// tested against RNEA/CRBA in tests/unit/fsw/gnc) with Table 1's gains
// (base Kp 0.4, Kd 0.3; arm Kp 2.5, Kd 1.25) and SPEC §3's limits, on the
// measured state; q0* = the synchronized base trajectory started from the
// episode's first state at t = episode tick x 10 ms; qm* = the integral at
// 100 Hz of the joint-rate command, clipped to 3 deg/s, held between
// guidance steps; qmdot* = the clipped command.
// The test decides which command is in force at each tick (the schedule
// under test); this class only turns it into the torques control must send.

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "fsw/app/gnc_ports.hpp"
#include "fsw/gnc/base_trajectory.hpp"
#include "fsw/gnc/controller.hpp"

namespace syncarm::app::test {

class ReferenceControl {
 public:
  static constexpr double kDt = 0.01;  ///< s, the control period (SPEC §5: 100 Hz)
  /// rad/s (SPEC §3): 3 deg/s converted as the flight table converts degrees, 3 (pi / 180).
  static constexpr double kRateLimit = 3.0 * (std::numbers::pi / 180.0);

  explicit ReferenceControl(const model::RobotModel& m) {
    const gnc::ControllerGains table1{0.4, 0.3, 2.5, 1.25};
    const gnc::ActuatorLimits spec3{20.0, 50.0, 100.0, kRateLimit};
    EXPECT_EQ(m_ctrl.configure(m, table1, spec3), gnc::Status::kOk);
  }
  /// Start of an episode at state `x`: base reference from it, qm* = qm.
  void startEpisode(const gnc::RobotState& x) {
    m_base.configure(x.q.r0, x.q.q0, x.u.head<3>());
    m_qmStar = x.q.qm.head<gnc::kArmJoints>();
  }
  /// Torques of episode tick `tick` with joint-rate command `cmd` in force
  /// (clipped here); then advances qm* by one control period.
  model::VectorU tau(const gnc::RobotState& x, std::uint32_t tick, const gnc::ArmVector& cmd) {
    gnc::ArmVector qmdotStar;
    for (int i = 0; i < gnc::kArmJoints; ++i)
      qmdotStar(i) = std::clamp(cmd(i), -kRateLimit, kRateLimit);
    EXPECT_EQ(
        m_ctrl.step(x, m_base.at(static_cast<double>(tick) * kDt), m_qmStar, qmdotStar, m_out),
        gnc::Status::kOk);
    m_qmStar += kDt * qmdotStar;
    return m_out.tau;
  }

 private:
  gnc::FeedbackLinearizationController m_ctrl;
  gnc::BaseTrajectory m_base;
  gnc::ArmVector m_qmStar = gnc::ArmVector::Zero();
  gnc::ControlOutput m_out;
};

/// True when the frame carries a valid command of exactly `tau` (bit for bit).
inline ::testing::AssertionResult sameTau(const ActuatorFrame& a, const model::VectorU& tau) {
  if (a.valid == 0) return ::testing::AssertionFailure() << "no command (tick " << a.tick << ")";
  for (int i = 0; i < gnc::kDof; ++i) {
    if (a.tau[static_cast<std::size_t>(i)] != tau(i)) {
      return ::testing::AssertionFailure()
             << "tau[" << i << "] = " << a.tau[static_cast<std::size_t>(i)] << ", reference "
             << tau(i) << " (tick " << a.tick << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace syncarm::app::test
