#pragma once
// The guidance task (guidance group, every 0.3 s): builds the SPEC §6
// observation from the latched nav sample (measured EE by FK + J_EE u on the
// controller's model) and runs the selected guidance law (DLS baseline or the
// network). A failing law yields a zero command (the arm holds) and an event.

#include <optional>

#include "fsw/app/mission_ports.hpp"
#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/port.hpp"
#include "fsw/exec/task.hpp"
#include "fsw/gnc/guidance.hpp"
#include "fsw/model/robot_data.hpp"
#include "fsw/model/robot_model.hpp"

namespace syncarm::app {

/// Guidance-group task. Configure before Executive::start().
class GuidanceTask final : public exec::Task {
 public:
  /// Reads `nav`, writes `rates`; reports to `events`. Init time.
  GuidanceTask(const exec::Port<NavSample>& nav, exec::Port<RateCommand>& rates,
               exec::EventSink& events) noexcept
      : navIn(nav), m_rates(rates), m_events(events) {}

  /// The controller's model (kept by reference), the law (kept by reference,
  /// reset here) and the tick period, s. Init time: allocates the workspace.
  void configure(const model::RobotModel& model, gnc::GuidanceLaw& law, double dt);

  const char* name() const noexcept override { return "guidance"; }
  /// One agent step. Guidance thread.
  void step(exec::TaskContext& ctx) noexcept override;

  exec::Input<NavSample> navIn;  ///< add to the guidance group

 private:
  exec::Port<RateCommand>& m_rates;
  exec::EventSink& m_events;
  const model::RobotModel* m_model = nullptr;
  std::optional<model::RobotData> m_data;
  gnc::GuidanceLaw* m_law = nullptr;
  gnc::RobotState m_x;
  double m_dt = 0.01;
};

}  // namespace syncarm::app
