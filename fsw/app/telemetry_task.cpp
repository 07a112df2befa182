#include "fsw/app/telemetry_task.hpp"

namespace syncarm::app {

void fillTelemetry(const ControlStatus& c, const GuidanceStatus& g, const exec::ExecTelemetry& e,
                   syncarm_msg_Telemetry& t) noexcept {
  t.exec_tick = e.tick;
  t.episode = c.episode;
  t.episode_tick = c.episodeTick;
  t.mode = static_cast<std::uint8_t>(e.mode);
  t.guidance = g.guidance;
  t.inside = g.inside;
  t.image_version = g.imageVersion;
  t.image_switch_tick = g.imageSwitchTick;
  t.nav_age = c.navAge;
  t.r_ax = g.rAx;
  t.r_tx = g.rTx;
  t.theta = g.theta;
  t.sigma_min = g.sigmaMin;
  t.first_entry = g.firstEntry;
  t.longest_inside = g.longestInside;
  t.total_inside = g.totalInside;
  t.sat_base_torque = c.satBaseTorque;
  t.sat_base_force = c.satBaseForce;
  t.sat_joint_torque = c.satJointTorque;
  t.sat_components = c.satComponents;
  t.nav_stale = c.navStaleTicks;
  t.guidance_faults = g.guidanceFaults;
  t.rta_enabled = g.rta.enabled;
  t.rta_mode = g.rta.mode;
  t.rta_fired = g.rta.fired;
  t.rta_to_recovery = g.rta.toRecovery;
  t.rta_to_primary = g.rta.toPrimary;
  t.rta_to_hold = g.rta.toHold;
  t.rta_pair = g.rta.pair;
  t.rta_clearance_margin_m = g.rta.clearance;
  t.rta_sigma_margin = g.rta.sigma;
  t.rta_joint_margin_rad = g.rta.joint;
  t.rta_rate_margin_rad_s = g.rta.rate;
  t.events_stored = e.eventsStored;
  t.events_suppressed = e.eventsSuppressed;
  for (std::size_t i = 0; i < 4; ++i) {
    const bool have = i < e.groupCount;
    t.exec_mean_us[i] = have ? e.groups[i].execMeanUs : 0;
    t.exec_max_us[i] = have ? e.groups[i].execMaxUs : 0;
    t.overruns[i] = have ? e.groups[i].budgetOverruns : 0;
    t.deadline_misses[i] = have ? e.groups[i].deadlineMisses : 0;
  }
}

HoldReason holdReason(exec::Mode mode, bool commanded, std::uint8_t controlRequest,
                      std::uint8_t guidanceRequest, const exec::GroupHealth& control) noexcept {
  if (mode != exec::Mode::kHold) return HoldReason::kNone;
  if (commanded) return HoldReason::kCommand;
  if (controlRequest != 0) return static_cast<HoldReason>(controlRequest);
  if (guidanceRequest != 0) return static_cast<HoldReason>(guidanceRequest);
  if (control.watchdogTrips > 0) return HoldReason::kWatchdog;
  return control.deadlineMisses > 0 ? HoldReason::kDeadlineMiss : HoldReason::kOverrun;
}

void stampTelemetry(exec::Mode mode, HoldReason why, const EdgeCounters& edge,
                    syncarm_msg_Telemetry& t) noexcept {
  t.mode = static_cast<std::uint8_t>(mode);
  t.hold_reason = static_cast<std::uint8_t>(why);
  t.nav_rejected = edge.navRejected;
  t.joint_rejected = edge.jointRejected;
  t.joint_missing = edge.jointMissing;
  t.joint_faults = edge.jointFaults;
  t.tc_accepted = edge.tcAccepted;
  t.tc_rejected = edge.tcRejected;
}

void TelemetryTask::step(exec::TaskContext& ctx) noexcept {
  (void)ctx;  // the frame carries the executive's own mode from its health port
  fillTelemetry(controlIn.get(), guidanceIn.get(), healthIn.get(), m_out.out());
}

io::IoStatus TelemetryOutput::prepare(io::DdsDomain& d, const io::Topics& t,
                                      std::uint32_t runId) noexcept {
  m_runId = runId;
  m_tm.run_id = runId;
  return m_writer.prepare(d, t.telemetry, io::QosProfile::kTelemetry, m_tm);
}

void TelemetryOutput::publish(const syncarm_msg_Telemetry& frame) noexcept {
  m_tm = frame;
  m_tm.run_id = m_runId;
  m_tm.seq = ++m_seq;
  (void)m_writer.write(m_tm);  // failure logged; telemetry is best effort
}

}  // namespace syncarm::app
