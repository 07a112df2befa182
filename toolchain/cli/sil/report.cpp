#include "toolchain/cli/sil/report.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "fsw/exec/rate_group_table.hpp"
#include "toolchain/cli/sil/telemetry_hash.hpp"
#include "toolchain/cli/sil/verdict.hpp"

namespace syncarm::tools {

void progressBar(const syncarm_msg_EpisodeStatus& s, double wallS) {
  static double lastDraw = -1.0;
  if (s.state == 1 && wallS - lastDraw < 0.2) return;  // redraw 5 times a second at most
  lastDraw = wallS;
  const double total =  // ticks
      s.total_steps > 0 ? s.total_steps * static_cast<double>(exec::kGuidancePeriodTicks) : 1.0;
  const double frac = std::min(1.0, s.tick / total);
  const int width = 40, fill = static_cast<int>(frac * width);
  std::fprintf(stderr, "\r[%.*s%*s] %6.1f / %.0f s simulated, %.1f s wall", fill,
               "========================================", width - fill, "",
               s.tick * exec::kMinorFrameS, total * exec::kMinorFrameS, wallS);
  std::fflush(stderr);
}

std::uint64_t writeTelemetryCsv(const std::string& path,
                                const std::vector<syncarm_msg_Telemetry>& tm) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "seq,exec_tick,episode,episode_tick,t_s,mode,hold_reason,guidance,image_version,image_"
       "switch_tick,"
       "nav_age,r_ax_m,r_tx_m,theta_deg,sigma_min,inside,first_entry_s,longest_inside_s,total_"
       "inside_s,"
       "sat_base_torque,sat_base_force,sat_joint_torque,sat_components,nav_stale,nav_rejected,"
       "tc_accepted,tc_rejected,guidance_faults,control_mean_us,control_max_us,guidance_mean_us,"
       "telemetry_mean_us,overruns_control,deadline_misses_control,joint_rejected,joint_missing,"
       "joint_faults,rta_enabled,rta_mode,rta_fired,rta_to_recovery,rta_to_primary,rta_to_hold,"
       "rta_clearance_margin_m,rta_sigma_margin,rta_joint_margin_rad,rta_rate_margin_rad_s,"
       "guidance_max_us,overruns_guidance,deadline_misses_guidance\n";
  std::uint64_t h = ground::kHashSeed;
  f.precision(17);
  for (const syncarm_msg_Telemetry& t : tm) {
    h = ground::hashTelemetry(h, t);
    f << t.seq << ',' << t.exec_tick << ',' << t.episode << ',' << t.episode_tick << ','
      << t.episode_tick * exec::kMinorFrameS << ',' << int(t.mode) << ',' << int(t.hold_reason)
      << ',' << int(t.guidance) << ',' << t.image_version << ',' << t.image_switch_tick << ','
      << t.nav_age << ',' << t.r_ax << ',' << t.r_tx << ',' << t.theta * 180.0 / M_PI << ','
      << t.sigma_min << ',' << int(t.inside) << ',' << t.first_entry << ',' << t.longest_inside
      << ',' << t.total_inside << ',' << t.sat_base_torque << ',' << t.sat_base_force << ','
      << t.sat_joint_torque << ',' << t.sat_components << ',' << t.nav_stale << ','
      << t.nav_rejected << ',' << t.tc_accepted << ',' << t.tc_rejected << ',' << t.guidance_faults
      << ',' << t.exec_mean_us[0] << ',' << t.exec_max_us[0] << ',' << t.exec_mean_us[1] << ','
      << t.exec_mean_us[3] << ',' << t.overruns[0] << ',' << t.deadline_misses[0] << ','
      << t.joint_rejected << ',' << t.joint_missing << ',' << int(t.joint_faults) << ','
      << int(t.rta_enabled) << ',' << int(t.rta_mode) << ',' << t.rta_fired << ','
      << t.rta_to_recovery << ',' << t.rta_to_primary << ',' << t.rta_to_hold << ','
      << t.rta_clearance_margin_m << ',' << t.rta_sigma_margin << ',' << t.rta_joint_margin_rad
      << ',' << t.rta_rate_margin_rad_s << ',' << t.exec_max_us[1] << ',' << t.overruns[1] << ','
      << t.deadline_misses[1] << '\n';
  }
  return h;
}

namespace {

/// v printed with the printf format fmt (one double).
std::string num(double v, const char* fmt) {
  char b[64];
  std::snprintf(b, sizeof(b), fmt, v);
  return std::string(b);
}

/// v as 16 hex digits (the state and telemetry hashes).
std::string hex(std::uint64_t v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%016llx", static_cast<unsigned long long>(v));
  return std::string(b);
}

/// The verdict (toolchain/cli/sil/verdict.hpp): bit-identical or differs,
/// with each differing field. Nothing without a reference.
void printAgreement(std::FILE* f, const syncarm_msg_EpisodeStatus& r, const sim::EpisodeResult* ref,
                    bool quantized) {
  if (ref != nullptr) std::fputs(verdictText(compareWithReference(r, *ref), quantized).c_str(), f);
}

/// The SIL-only rows: telemetry hash and count, wall time and the lockstep exchange figures.
void printRunFigures(std::FILE* f, const syncarm_msg_EpisodeStatus& r, std::uint64_t tmHash,
                     std::size_t frames) {
  const double sim_s = r.steps * exec::kAgentStepS;
  std::fprintf(f, "%-28s %22s\n", "telemetry hash", hex(tmHash).c_str());
  std::fprintf(f, "%-28s %22zu\n", "telemetry frames", frames);
  std::fprintf(f, "%-28s %22s\n", "wall time (s)", num(r.wall_s, "%.2f").c_str());
  std::fprintf(f, "%-28s %22s\n", "x real time",
               num(r.wall_s > 0 ? sim_s / r.wall_s : 0, "%.1f").c_str());
  std::fprintf(f, "%-28s %22s\n", "exchange/tick p50 (us)",
               num(r.exchange_median_us, "%.1f").c_str());
  std::fprintf(f, "%-28s %22s\n", "exchange/tick p99 (us)",
               num(r.exchange_p99_us, "%.1f").c_str());
  std::fprintf(f, "%-28s %22u\n", "ticks resent (no answer)", r.resends);
}

}  // namespace

void printTable(std::FILE* f, const syncarm_msg_EpisodeStatus& r,
                const std::vector<syncarm_msg_Telemetry>& tm, std::uint64_t tmHash,
                const sim::EpisodeResult* ref, const std::string& label, bool quantized) {
  std::fprintf(f, "\n%-28s %22s %22s\n", "", label.c_str(), "in-process reference");
  auto row = [&](const char* name, const std::string& a, const std::string& b) {
    std::fprintf(f, "%-28s %22s %22s\n", name, a.c_str(), ref ? b.c_str() : "-");
  };
  row("episode state", r.state == 2 ? "done" : "ABORTED", "done");
  row("success (30 s hold)", r.success ? "YES" : "no", ref && ref->success.success ? "YES" : "no");
  row("agent steps", std::to_string(r.steps), ref ? std::to_string(ref->steps) : "");
  row("first entry (s)", num(r.first_entry, "%.1f"),
      ref ? num(ref->success.firstEntryTime, "%.1f") : "");
  row("longest inside (s)", num(r.longest_inside, "%.1f"),
      ref ? num(ref->success.longestInside, "%.1f") : "");
  row("total inside (s)", num(r.total_inside, "%.1f"),
      ref ? num(ref->success.totalInside, "%.1f") : "");
  row("final r~_ax (cm)", num(r.final_r_ax * 100, "%.3f"),
      ref ? num(ref->success.final.rAx * 100, "%.3f") : "");
  row("final r~_tx (cm)", num(r.final_r_tx * 100, "%.3f"),
      ref ? num(ref->success.final.rTx * 100, "%.3f") : "");
  row("final theta~ (deg)", num(r.final_theta * 180 / M_PI, "%.3f"),
      ref ? num(ref->success.final.theta * 180 / M_PI, "%.3f") : "");
  row("reward sum", num(r.reward_sum, "%.6f"), ref ? num(ref->rewardSum, "%.6f") : "");
  row("min sigma", num(r.min_sigma, "%.6f"), ref ? num(ref->minSigma, "%.6f") : "");
  row("singular stop", r.singular ? "yes" : "no", ref && ref->terminatedSingular ? "yes" : "no");
  row("collision stop", r.collision ? "yes" : "no", ref && ref->terminatedCollision ? "yes" : "no");
  row("min clearance (cm)", num(r.min_clearance * 100, "%.3f"),
      ref ? num(ref->clearance.minClearance * 100, "%.3f") : "");
  if (!tm.empty()) {
    const syncarm_msg_Telemetry& t = tm.back();
    row("joint-torque sat. ticks", std::to_string(t.sat_joint_torque),
        ref ? std::to_string(ref->saturation.jointTorqueTicks) : "");
    row("base-force sat. ticks", std::to_string(t.sat_base_force),
        ref ? std::to_string(ref->saturation.baseForceTicks) : "");
  }
  row("state hash", hex(r.hash), ref ? hex(ref->hash) : "");
  printAgreement(f, r, ref, quantized);
  printRunFigures(f, r, tmHash, tm.size());
}

void plot(const std::string& out) {
  const std::string script = SYNCARM_SOURCE_DIR "/toolchain/cli/sil/plot_telemetry.py";
  const std::string cmd = "/usr/bin/python3 " + script + " " + out + "/telemetry.csv " + out +
                          "/telemetry.png > " + out + "/plot.log 2>&1";
  if (std::system(cmd.c_str()) == 0)
    std::fprintf(stderr, "syncarm sil: plot %s/telemetry.png\n", out.c_str());
}

}  // namespace syncarm::tools
