#include "fsw/io/telemetry_task.hpp"

namespace syncarm::io {

void fillTelemetry(const GncStatus& g, const exec::ExecTelemetry& e,
                   syncarm_msg_Telemetry& t) noexcept {
  t.exec_tick = e.tick;
  t.episode = g.episode;
  t.episode_tick = g.episodeTick;
  t.mode = static_cast<std::uint8_t>(e.mode);
  t.guidance = g.guidance;
  t.inside = g.inside;
  t.image_version = g.imageVersion;
  t.image_switch_tick = g.imageSwitchTick;
  t.nav_age = g.navAge;
  t.r_ax = g.rAx;
  t.r_tx = g.rTx;
  t.theta = g.theta;
  t.sigma_min = g.sigmaMin;
  t.first_entry = g.firstEntry;
  t.longest_inside = g.longestInside;
  t.total_inside = g.totalInside;
  t.sat_base_torque = g.satBaseTorque;
  t.sat_base_force = g.satBaseForce;
  t.sat_joint_torque = g.satJointTorque;
  t.sat_components = g.satComponents;
  t.nav_stale = g.navStaleTicks;
  t.guidance_faults = g.guidanceFaults;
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

void TelemetryTask::step(exec::TaskContext& ctx) noexcept {
  (void)ctx;  // the frame carries the executive's own mode from its health port
  fillTelemetry(gncIn.get(), healthIn.get(), m_out.out());
}

}  // namespace syncarm::io
