#pragma once
// SPEC §5 written out for the GncTask tests: tau = Eq. 8 controller on the
// measured state, the synchronized base trajectory started from the
// episode's first state, qm* = the integral at the control rate of the
// joint-rate command held between guidance steps, qmdot* = the command.
// The test decides which command is in force at each tick (the schedule
// under test); this class only turns it into the torques GncTask must send.

#include <gtest/gtest.h>

#include "fsw/gnc/base_trajectory.hpp"
#include "fsw/gnc/controller.hpp"
#include "fsw/io/frames.hpp"

namespace syncarm::io::test {

class ReferenceControl {
 public:
  explicit ReferenceControl(const model::RobotModel& m) {
    EXPECT_EQ(m_ctrl.configure(m, gnc::ControllerGains{}, gnc::ActuatorLimits{}), gnc::Status::kOk);
  }
  /// Start of an episode at state `x`: base reference from it, qm* = qm.
  void startEpisode(const gnc::RobotState& x) {
    m_base.configure(x.q.r0, x.q.q0, x.u.head<3>());
    m_qmStar = x.q.qm.head<gnc::kArmJoints>();
  }
  /// Torques of episode tick `tick` with joint-rate command `qmdotStar` in
  /// force; then advances qm* by one control period.
  model::VectorU tau(const gnc::RobotState& x, std::uint32_t tick,
                     const gnc::ArmVector& qmdotStar) {
    EXPECT_EQ(
        m_ctrl.step(x, m_base.at(static_cast<double>(tick) * kDt), m_qmStar, qmdotStar, m_out),
        gnc::Status::kOk);
    m_qmStar += kDt * qmdotStar;
    return m_out.tau;
  }

  static constexpr double kDt = 0.01;  ///< s, the control period (SPEC §5: 100 Hz)

 private:
  gnc::FeedbackLinearizationController m_ctrl;
  gnc::BaseTrajectory m_base;
  gnc::ArmVector m_qmStar = gnc::ArmVector::Zero();
  gnc::ControlOutput m_out;
};

/// True when the frame carries exactly `tau` (bit for bit).
inline ::testing::AssertionResult sameTau(const ActuatorFrame& a, const model::VectorU& tau) {
  for (int i = 0; i < gnc::kDof; ++i) {
    if (a.tau[static_cast<std::size_t>(i)] != tau(i)) {
      return ::testing::AssertionFailure()
             << "tau[" << i << "] = " << a.tau[static_cast<std::size_t>(i)] << ", reference "
             << tau(i) << " (tick " << a.tick << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace syncarm::io::test
