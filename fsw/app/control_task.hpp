#pragma once
// The control component (control group, every tick; SPEC §5): the Eq. 8
// feedback-linearization controller on the latched nav frame, following the
// synchronized base trajectory and qm* = the integral of the guidance
// command. The command is the latched RateCommand of the same episode in
// SYNC, zero otherwise (STANDBY, HOLD: the arm holds, the base keeps
// synchronizing); the integrator clips it to the joint-rate limit.
//
// Faults: no fresh nav for `staleLimit` consecutive ticks of an episode ->
// HOLD (nav-stale, event kNavStale), no command sent on stale data; the
// joint bus reporting a fault (NavFrame::jointFault, on fresh and stale
// ticks alike) -> HOLD (joint-bus);
// a state the controller refuses (non-finite) -> no command, event.
// Idle frames (between episodes) run nothing and count nothing.
#include "fsw/app/gnc_ports.hpp"
#include "fsw/config/flight_keys.hpp"
#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/port.hpp"
#include "fsw/exec/task.hpp"
#include "fsw/gnc/closed_loop.hpp"

namespace syncarm::app {

struct ControlConfig {
  const model::RobotModel* model = nullptr;  ///< the controller's model (outlives the task)
  gnc::ControllerGains gains;
  gnc::ActuatorLimits limits;
  double controlPeriod = exec::kMinorFrameS;  ///< s
  /// Ticks without fresh nav before HOLD (the flight table's nav_stale_limit_ticks).
  std::uint32_t staleLimit = config::defaultTicks(config::FlightKey::kNavStaleLimit);
  exec::EventSink* events = nullptr;
};

class ControlTask final : public exec::Task {
 public:
  ControlTask(const exec::Port<NavFrame>& nav, const exec::Port<RateCommand>& rates,
              exec::Port<ActuatorFrame>& out, exec::Port<ControlStatus>& status) noexcept
      : navIn(nav), ratesIn(rates), m_actuatorOut(out), m_statusOut(status) {}
  /// Init time. kOk, or kBadArgument (no model or events, a 7-joint arm
  /// expected, bad gains or limits).
  [[nodiscard]] gnc::Status configure(const ControlConfig& c);
  const char* name() const noexcept override { return "control"; }
  /// One tick. Control thread.
  void step(exec::TaskContext& ctx) noexcept override;

  /// Saturation counters of the current episode. Between ticks / after stop.
  const gnc::SaturationCounters& counters() const noexcept { return m_loop.counters(); }

  exec::Input<NavFrame> navIn;       ///< add to the control group
  exec::Input<RateCommand> ratesIn;  ///< add to the control group

 private:
  void resetEpisode(const NavFrame& n);
  void stale(exec::TaskContext& ctx);
  void hold(exec::TaskContext& ctx, HoldReason why);
  void command(exec::TaskContext& ctx, const NavFrame& n);

  ControlConfig m_config;
  exec::Port<ActuatorFrame>& m_actuatorOut;
  exec::Port<ControlStatus>& m_statusOut;
  gnc::ControlLoop m_loop;
  gnc::RobotState m_state;  ///< the robot state of the latched nav frame
  gnc::ControlOutput m_control;
  ControlStatus m_status;  ///< what the next status write publishes
  std::uint64_t m_lastSeq = 0;
  std::uint32_t m_lastFreshTick = 0;
  bool m_started = false;    ///< an episode's first frame was seen
  bool m_inEpisode = false;  ///< between its first frame and its last-tick frame
};

}  // namespace syncarm::app
