#pragma once
// The telemetry component. Its task (telemetry group, 1 Hz of mission time,
// SPEC §7-§8) latches the control and guidance status and the executive's
// health and fills one Telemetry frame (fillTelemetry); the core's link to
// the I/O thread (CoreLink::telemetry, core_link.hpp) picks the frame of a
// tick and stamps it (stampTelemetry: mode, hold reason, edge counters);
// TelemetryOutput (I/O thread, lockstep egress) numbers it (run id, seq)
// and publishes it.
#include <cstdint>

#include "fsw/app/gnc_ports.hpp"
#include "fsw/exec/health.hpp"
#include "fsw/exec/port.hpp"
#include "fsw/exec/task.hpp"
#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/io_config.hpp"
#include "fsw/io/pooled_writer.hpp"
#include "fsw/io/topics.hpp"
#include "syncarm.h"

namespace syncarm::app {

/// Fills the GNC and executive parts of a telemetry frame, the mode from the
/// executive's health (all but run_id, seq, the hold reason and the I/O
/// side's counters; TelemetryOutput stamps those, and the mode of the moment).
void fillTelemetry(const ControlStatus& c, const GuidanceStatus& g, const exec::ExecTelemetry& e,
                   syncarm_msg_Telemetry& t) noexcept;

/// Why the FSW holds: a telecommand, else what control or guidance asked
/// for, else the executive's own cause (watchdog, deadline miss, overrun).
HoldReason holdReason(exec::Mode mode, bool commanded, std::uint8_t controlRequest,
                      std::uint8_t guidanceRequest, const exec::GroupHealth& control) noexcept;

/// The I/O side's counters a frame carries.
struct EdgeCounters {
  std::uint32_t navRejected = 0, jointRejected = 0, jointMissing = 0;
  std::uint8_t jointFaults = 0;
  std::uint32_t tcAccepted = 0, tcRejected = 0;
};

/// Stamps a frame with what the I/O side owns: the mode of the moment, the
/// hold reason and the edge counters (all but run_id and seq).
void stampTelemetry(exec::Mode mode, HoldReason why, const EdgeCounters& edge,
                    syncarm_msg_Telemetry& t) noexcept;

class TelemetryTask final : public exec::Task {
 public:
  TelemetryTask(const exec::Port<ControlStatus>& control, const exec::Port<GuidanceStatus>& guidance,
                const exec::Port<exec::ExecTelemetry>& health,
                exec::Port<syncarm_msg_Telemetry>& out) noexcept
      : controlIn(control), guidanceIn(guidance), healthIn(health), m_out(out) {}
  const char* name() const noexcept override { return "telemetry"; }
  void step(exec::TaskContext& ctx) noexcept override;

  exec::Input<ControlStatus> controlIn;    ///< add to the telemetry group
  exec::Input<GuidanceStatus> guidanceIn;  ///< add to the telemetry group
  exec::Input<exec::ExecTelemetry> healthIn;

 private:
  exec::Port<syncarm_msg_Telemetry>& m_out;
};

class TelemetryOutput {
 public:
  /// The telemetry writer. Init time. Returns kOk or kDdsError.
  io::IoStatus prepare(io::DdsDomain& d, const io::Topics& t, std::uint32_t runId) noexcept;
  /// Publishes `frame` (composed: CoreLink::telemetry) with the run id and
  /// the next seq. Best effort: a failure is logged by the writer. I/O thread.
  void publish(const syncarm_msg_Telemetry& frame) noexcept;

 private:
  io::PooledWriter<syncarm_msg_Telemetry, io::kTelemetryPool> m_writer;
  std::uint32_t m_runId = 0;
  std::uint32_t m_seq = 0;
  syncarm_msg_Telemetry m_tm{};
};

}  // namespace syncarm::app
