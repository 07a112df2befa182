#pragma once
// The telemetry group's task (1 Hz of mission time, SPEC §7-§8): latches the
// GNC status and the executive's health, fills one Telemetry frame. The I/O
// thread publishes the frame (lockstep egress) and adds the counters it owns
// (telecommands, samples rejected at the edge, the hold reason).
#include "fsw/exec/health.hpp"
#include "fsw/exec/port.hpp"
#include "fsw/exec/task.hpp"
#include "fsw/io/frames.hpp"
#include "syncarm.h"

namespace syncarm::io {

/// Fills the GNC and executive parts of a telemetry frame (all but run_id,
/// seq and the I/O thread's counters).
void fillTelemetry(const GncStatus& g, const exec::ExecTelemetry& e,
                   syncarm_msg_Telemetry& t) noexcept;

class TelemetryTask final : public exec::Task {
 public:
  TelemetryTask(const exec::Port<GncStatus>& gnc, const exec::Port<exec::ExecTelemetry>& health,
                exec::Port<syncarm_msg_Telemetry>& out) noexcept
      : gncIn(gnc), healthIn(health), m_out(out) {}
  const char* name() const noexcept override { return "telemetry"; }
  void step(exec::TaskContext& ctx) noexcept override;

  exec::Input<GncStatus> gncIn;
  exec::Input<exec::ExecTelemetry> healthIn;

 private:
  exec::Port<syncarm_msg_Telemetry>& m_out;
};

}  // namespace syncarm::io
