#pragma once
// The guidance component (guidance group: every 30 ticks, LET deadline D;
// SPEC §6, fsw/exec/rate_group_table.hpp). At its release, tick 30n:
//   1. the table service's swap point (a committed policy takes over here);
//   2. from the nav frame latched at 30n: the measured EE (FK + J_EE u on the
//      controller's model), the EE errors, sigma_min, the SPEC §6 observation;
//   3. the score of that state (gnc::EpisodeScorer: the end of step n - 1);
//   4. in SYNC, the guidance law (DLS baseline or the network) -> RateCommand,
//      published to control at 30n + D.
// Faults: the law failing -> zero command, counter, event; the network with
// no active image -> HOLD (no-policy); the run-time assurance guard's
// kHold (gnc::RtaGuidance: neither law's command stays in the envelope) ->
// HOLD (rta). With the guard in the loop (GuidanceConfig::rta), its report
// of each step goes to the status (telemetry rta_*) and each switch is an
// event. Stale or idle nav -> no command.
#include <optional>

#include "fsw/app/gnc_ports.hpp"
#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/port.hpp"
#include "fsw/exec/task.hpp"
#include "fsw/gnc/closed_loop.hpp"
#include "fsw/gnc/episode_scorer.hpp"
#include "fsw/gnc/guidance.hpp"
#include "fsw/gnc/rta_guidance.hpp"
#include "fsw/model/robot_data.hpp"
#include "fsw/tables/table_service.hpp"

namespace syncarm::app {

struct GuidanceConfig {
  const model::RobotModel* model = nullptr;  ///< the controller's model (outlives the task)
  gnc::GuidanceLaw* law = nullptr;           ///< outlives the task; reset at each episode
  bool policy = false;                       ///< the law is the network (no image -> HOLD)
  tables::TableService* tables = nullptr;    ///< swap point at each release (may be null)
  gnc::ScorerConfig scoring;                 ///< the episode's scoring (success telemetry)
  exec::EventSink* events = nullptr;
  /// The run-time assurance guard that `law` is (null: none in the loop).
  /// Its report after each law step goes to GuidanceStatus::rta, and each
  /// switch is an event (kRtaToRecovery, kRtaToPrimary, kRtaToHold).
  const gnc::RtaGuidance* rta = nullptr;
};

class GuidanceTask final : public exec::Task {
 public:
  GuidanceTask(const exec::Port<NavFrame>& nav, exec::Port<RateCommand>& rates,
               exec::Port<GuidanceStatus>& status) noexcept
      : navIn(nav), m_ratesOut(rates), m_statusOut(status) {}
  /// Init time (allocates the model workspace). kOk or kBadArgument.
  [[nodiscard]] gnc::Status configure(const GuidanceConfig& c);
  const char* name() const noexcept override { return "guidance"; }
  /// One agent step. Guidance thread.
  void step(exec::TaskContext& ctx) noexcept override;

  /// The score of the episode so far. Between ticks / after stop.
  const gnc::SuccessReport& success() const noexcept { return m_scorer.report(); }

  exec::Input<NavFrame> navIn;  ///< add to the guidance group

 private:
  void swapPoint(const NavFrame& n);
  void resetEpisode(const NavFrame& n, const gnc::EeErrors& e);
  void score(const NavFrame& n, const gnc::Sensing& s);
  void runLaw(exec::TaskContext& ctx, const NavFrame& n, const gnc::Sensing& s,
              const gnc::EeState& desired);
  void reportRta(const NavFrame& n);

  GuidanceConfig m_config;
  exec::Port<RateCommand>& m_ratesOut;
  exec::Port<GuidanceStatus>& m_statusOut;
  std::optional<model::RobotData> m_modelData;  ///< FK / Jacobian workspace
  gnc::EpisodeScorer m_scorer;
  gnc::RobotState m_state;  ///< the robot state of the latched nav frame
  GuidanceStatus m_status;  ///< what the next status write publishes
  std::uint64_t m_lastSeq = 0;
  bool m_started = false;
};

}  // namespace syncarm::app
