#pragma once
// The control task (control group, every tick): Eq. 8 feedback-linearization
// controller on the latched nav sample, following the synchronized base
// trajectory and qm* = the integral of the latched guidance command.
// SYNC: qmdot* = the guidance command (clipped to the joint-rate limit);
// STANDBY and HOLD: qmdot* = 0 (the arm holds, the base keeps synchronizing).

#include "fsw/app/mission_ports.hpp"
#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/port.hpp"
#include "fsw/exec/task.hpp"
#include "fsw/gnc/base_trajectory.hpp"
#include "fsw/gnc/controller.hpp"
#include "fsw/gnc/joint_rate_integrator.hpp"

namespace syncarm::app {

/// Control-group task. Configure before Executive::start().
class ControlTask final : public exec::Task {
 public:
  /// Reads `nav` and `rates`, writes `torque`; reports to `events`. Init time.
  ControlTask(const exec::Port<NavSample>& nav, const exec::Port<RateCommand>& rates,
              exec::Port<TorqueCommand>& torque, exec::EventSink& events) noexcept
      : navIn(nav), ratesIn(rates), m_torque(torque), m_events(events) {}

  /// Model (kept by reference), gains, limits, tick period (s). Init time.
  /// Returns the controller's status (kOk, kBadArgument).
  [[nodiscard]] gnc::Status configure(const model::RobotModel& model,
                                      const gnc::ControllerGains& gains,
                                      const gnc::ActuatorLimits& limits, double dt);

  const char* name() const noexcept override { return "controller"; }
  /// One tick. The first release sets the base trajectory and qm* from the
  /// state it latched. Control thread.
  void step(exec::TaskContext& ctx) noexcept override;

  /// Saturation counters. Between ticks / after stop.
  const gnc::SaturationCounters& counters() const noexcept { return m_controller.counters(); }

  exec::Input<NavSample> navIn;      ///< add to the control group
  exec::Input<RateCommand> ratesIn;  ///< add to the control group

 private:
  exec::Port<TorqueCommand>& m_torque;
  exec::EventSink& m_events;
  gnc::FeedbackLinearizationController m_controller;
  gnc::BaseTrajectory m_trajectory;
  gnc::JointRateIntegrator m_integrator;
  gnc::RobotState m_x;
  gnc::ControlOutput m_out;
  double m_dt = 0.01;
  double m_rateLimit = 0.0;
};

}  // namespace syncarm::app
