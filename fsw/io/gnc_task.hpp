#pragma once
// The flight GNC as one executive task of the control group (SPEC §5-§7):
// every tick, from the latched NavFrame: the Eq. 8 controller on the
// measured state with the synchronized base reference and the integrated
// joint reference; at each guidance boundary (episode tick = 0 mod 30) and
// before the controller of that tick: the table-service swap point, the EE
// errors, observation, success monitor and the guidance law (SYNC only).
//
// Guidance runs in-frame (in the control job of the boundary tick) so that
// the command computed from the observation at tick 30n drives ticks
// 30n..30n+29 exactly like the reference runner (sim/mc/episode.hpp); the
// result is then bit-identical to it (docs/icd/dds.md §Equality).
//
// Faults: no fresh nav for `staleLimit` consecutive ticks -> HOLD (reason
// nav-stale, event kNavStale); a failed guidance step -> zero command,
// counter, event; policy guidance with no active image -> HOLD (no-policy);
// the joint bus reporting a fault (NavFrame::jointFault) -> HOLD (joint-bus).
// HOLD and STANDBY command zero joint rates; the base keeps synchronizing.
#include <optional>

#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/port.hpp"
#include "fsw/exec/task.hpp"
#include "fsw/gnc/controller.hpp"
#include "fsw/gnc/ee_state.hpp"
#include "fsw/gnc/guidance.hpp"
#include "fsw/gnc/joint_rate_integrator.hpp"
#include "fsw/gnc/success_monitor.hpp"
#include "fsw/io/frames.hpp"
#include "fsw/tables/table_service.hpp"

namespace syncarm::io {

struct GncTaskConfig {
  const model::RobotModel* model = nullptr;  ///< the controller's model (outlives the task)
  gnc::ControllerGains gains;
  gnc::ActuatorLimits limits;
  gnc::SuccessThresholds thresholds;
  double controlPeriod = 0.01;  ///< s
  std::uint32_t ticksPerStep = 30;
  std::uint32_t staleLimit = 3;  ///< ticks without fresh nav before HOLD
  gnc::GuidanceLaw* guidance = nullptr;
  bool policy = false;                     ///< guidance is the network (no image -> HOLD)
  tables::TableService* tables = nullptr;  ///< swap point at guidance boundaries (may be null)
  exec::EventSink* events = nullptr;
};

class GncTask final : public exec::Task {
 public:
  GncTask(const exec::Port<NavFrame>& nav, exec::Port<ActuatorFrame>& out,
          exec::Port<GncStatus>& status) noexcept
      : navIn(nav), m_out(out), m_status(status) {}
  /// Init time. Returns kOk or kBadArgument (no model / guidance, bad sizes).
  [[nodiscard]] gnc::Status configure(const GncTaskConfig& c);
  const char* name() const noexcept override { return "gnc"; }
  void step(exec::TaskContext& ctx) noexcept override;

  exec::Input<NavFrame> navIn;  ///< latched at each control release

 private:
  void resetEpisode(const NavFrame& n);
  void guidanceBoundary(exec::TaskContext& ctx, const NavFrame& n, double t);
  void stale(exec::TaskContext& ctx);
  void hold(exec::TaskContext& ctx, HoldReason why);

  GncTaskConfig m_c;
  exec::Port<ActuatorFrame>& m_out;
  exec::Port<GncStatus>& m_status;
  std::optional<model::RobotData> m_data;
  gnc::FeedbackLinearizationController m_controller;
  gnc::BaseTrajectory m_base;
  gnc::JointRateIntegrator m_integrator;
  gnc::SuccessMonitor m_monitor;
  gnc::RobotState m_x;
  gnc::ControlOutput m_control;
  GncStatus m_s;
  std::uint64_t m_lastSeq = 0;
  bool m_started = false;
  std::uint32_t m_lastFreshTick = 0;
};

}  // namespace syncarm::io
