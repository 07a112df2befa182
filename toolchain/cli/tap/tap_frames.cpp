#include "toolchain/cli/tap/tap_frames.hpp"

#include <cmath>
#include <numbers>

#include "fsw/exec/exec_config.hpp"
#include "fsw/exec/status.hpp"
#include "fsw/exec/rate_group_table.hpp"
#include "fsw/io/topics.hpp"
#include "toolchain/cli/tap/json_line.hpp"

namespace syncarm::tap {
namespace {

/// |q| within 2 % of 1 (the FSW's own nav check, docs/icd/dds.md).
bool unitQuaternion(const double* q) noexcept {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return std::fabs(n - 1.0) <= 0.02;
}

}  // namespace

const char* holdReasonName(std::uint8_t r) noexcept {
  static constexpr const char* kNames[] = {"none",     "command",  "nav-stale",
                                           "overrun",  "deadline-miss", "watchdog",
                                           "no-policy", "guidance-fault", "joint-bus", "rta"};
  return r < sizeof kNames / sizeof kNames[0] ? kNames[r] : "?";
}

const char* rtaModeName(std::uint8_t m) noexcept {
  static constexpr const char* kNames[] = {"primary", "recovery", "hold"};
  return m < 3 ? kNames[m] : "?";
}

const char* modeName(std::uint8_t m) noexcept {
  return m <= 2 ? exec::toString(static_cast<exec::Mode>(m)) : "?";
}

const char* episodeStateName(std::uint8_t s) noexcept {
  static constexpr const char* kNames[] = {"idle", "running", "done", "aborted"};
  return s < 4 ? kNames[s] : "?";
}

Reject check(const syncarm_msg_Telemetry& t, std::uint32_t runId) noexcept {
  if (t.run_id != runId) return Reject::kOtherRun;
  const double d[] = {t.r_ax, t.r_tx, t.theta, t.sigma_min, t.first_entry, t.longest_inside,
                      t.total_inside};
  // The RTA margins are not checked: a non-finite command's rate margin is
  // -inf by definition (fsw/gnc/rta_config.hpp); JSON writes it as null.
  if (t.mode > 2 || t.hold_reason > 9 || t.guidance > 1 || t.rta_enabled > 1 || t.rta_mode > 2 ||
      !io::allFinite(d, 7))
    return Reject::kBadValue;
  return Reject::kNone;
}

Reject check(const syncarm_msg_EpisodeStatus& s, std::uint32_t runId) noexcept {
  if (s.run_id != runId) return Reject::kOtherRun;
  const double d[] = {s.first_entry, s.longest_inside, s.total_inside, s.final_r_ax,
                      s.final_r_tx,  s.final_theta,    s.wall_s};
  if (s.state > 3 || !io::allFinite(d, 7)) return Reject::kBadValue;
  return Reject::kNone;
}

Reject check(const syncarm_msg_NavState& n, std::uint32_t runId) noexcept {
  if (n.run_id != runId) return Reject::kOtherRun;
  if (!io::allFinite(n.r0, 3) || !io::allFinite(n.q0, 4) || !io::allFinite(n.target_q, 4) ||
      !io::allFinite(n.ee_R, 9) || !io::allFinite(n.ee_p, 3) || !unitQuaternion(n.q0) ||
      !unitQuaternion(n.target_q))
    return Reject::kBadValue;
  return Reject::kNone;
}

Reject check(const syncarm_msg_JointState& j, std::uint32_t runId) noexcept {
  if (j.run_id != runId) return Reject::kOtherRun;
  return io::allFinite(j.qm, 7) ? Reject::kNone : Reject::kBadValue;
}

std::string telemetryLine(const syncarm_msg_Telemetry& t) {
  JsonLine j;
  j.str("type", "telemetry").num("run_id", t.run_id).num("seq", t.seq);
  j.num("exec_tick", std::uint64_t{t.exec_tick}).num("episode", t.episode);
  j.num("episode_tick", t.episode_tick).num("t_s", t.episode_tick * exec::kMinorFrameS);
  j.num("mode", t.mode).str("mode_name", modeName(t.mode));
  j.num("hold_reason", t.hold_reason).str("hold_reason_name", holdReasonName(t.hold_reason));
  j.num("guidance", t.guidance).str("guidance_name", t.guidance == 1 ? "policy" : "dls");
  j.num("inside", t.inside).num("image_version", t.image_version);
  j.num("image_switch_tick", t.image_switch_tick).num("nav_age", t.nav_age);
  j.num("r_ax", t.r_ax).num("r_tx", t.r_tx).num("theta", t.theta);
  j.num("theta_deg", t.theta * 180.0 / std::numbers::pi).num("sigma_min", t.sigma_min);
  j.num("first_entry", t.first_entry).num("longest_inside", t.longest_inside);
  j.num("total_inside", t.total_inside).num("sat_base_torque", t.sat_base_torque);
  j.num("sat_base_force", t.sat_base_force).num("sat_joint_torque", t.sat_joint_torque);
  j.num("sat_components", t.sat_components).num("nav_stale", t.nav_stale);
  j.num("nav_rejected", t.nav_rejected).num("joint_rejected", t.joint_rejected);
  j.num("joint_missing", t.joint_missing).num("joint_faults", t.joint_faults);
  j.num("tc_accepted", t.tc_accepted).num("tc_rejected", t.tc_rejected);
  j.num("guidance_faults", t.guidance_faults).num("events_stored", t.events_stored);
  j.num("events_suppressed", t.events_suppressed);
  j.num("rta_enabled", t.rta_enabled).num("rta_mode", t.rta_mode);
  j.str("rta_mode_name", rtaModeName(t.rta_mode)).num("rta_fired", t.rta_fired);
  j.num("rta_to_recovery", t.rta_to_recovery).num("rta_to_primary", t.rta_to_primary);
  j.num("rta_to_hold", t.rta_to_hold).num("rta_pair", t.rta_pair);
  j.num("rta_clearance_margin_m", t.rta_clearance_margin_m);
  j.num("rta_sigma_margin", t.rta_sigma_margin);
  j.num("rta_joint_margin_rad", t.rta_joint_margin_rad);
  j.num("rta_rate_margin_rad_s", t.rta_rate_margin_rad_s);
  static_assert(exec::kFlightRateGroups.size() == 4, "Telemetry carries 4 rate groups");
  const char* groups[4];
  for (std::size_t g = 0; g < 4; ++g) groups[g] = exec::kFlightRateGroups[g].name;
  j.strings("groups", groups, 4);
  j.array("exec_mean_us", t.exec_mean_us, 4).array("exec_max_us", t.exec_max_us, 4);
  j.array("overruns", t.overruns, 4).array("deadline_misses", t.deadline_misses, 4);
  return j.line();
}

std::string statusLine(const syncarm_msg_EpisodeStatus& s) {
  JsonLine j;
  j.str("type", "status").num("run_id", s.run_id).num("seq", s.seq).num("episode", s.episode);
  j.num("state", s.state).str("state_name", episodeStateName(s.state));
  j.flag("success", s.success != 0).flag("entered", s.entered != 0);
  j.flag("singular", s.singular != 0).flag("collision", s.collision != 0).num("tick", s.tick);
  j.num("t_s", s.tick * exec::kMinorFrameS);
  j.num("steps", s.steps).num("total_steps", s.total_steps);
  j.num("first_entry", s.first_entry).num("longest_inside", s.longest_inside);
  j.num("total_inside", s.total_inside).num("final_r_ax", s.final_r_ax);
  j.num("final_r_tx", s.final_r_tx).num("final_theta", s.final_theta).num("min_clearance", s.min_clearance);
  j.num("exchange_median_us", s.exchange_median_us).num("exchange_p99_us", s.exchange_p99_us);
  j.num("wall_s", s.wall_s).num("resends", s.resends);
  return j.line();
}

std::string stateLine(const syncarm_msg_NavState& n, const syncarm_msg_JointState& js) {
  JsonLine j;
  j.str("type", "state").num("run_id", n.run_id).num("episode", n.episode).num("tick", n.tick);
  j.num("t_s", n.tick * exec::kMinorFrameS).array("r0", n.r0, 3).array("q_IB", n.q0, 4);
  j.array("q_IT", n.target_q, 4).array("goal_p", n.ee_p, 3).array("goal_R", n.ee_R, 9);
  j.num("joint_tick", js.tick).array("qm", js.qm, 7);
  return j.line();
}

}  // namespace syncarm::tap
