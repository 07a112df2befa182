#include "toolchain/cli/mc/mc_output.hpp"

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsw/core/units.hpp"
#include "fsw/exec/rate_group_table.hpp"
#include "sim/mc/replay_file.hpp"

namespace syncarm::tools {
namespace {

using core::kDegPerRad;

struct File {
  explicit File(const std::string& path) : f(std::fopen(path.c_str(), "w")) {
    if (f == nullptr) throw std::runtime_error("cannot write " + path);
  }
  ~File() { std::fclose(f); }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  std::FILE* f;
};


}  // namespace

void writeEpisodes(const std::string& path, std::span<const EpisodeRecord> records) {
  File out(path);
  std::fprintf(out.f,
               "episode,seed,grasp_x_m,grasp_y_m,spin_rate_deg_s,spin_error_deg_s,success,"
               "first_entry_s,longest_inside_s,total_inside_s,final_r_ax_m,final_r_tx_m,"
               "final_theta_deg,terminated_singular,steps,reward_sum,min_sigma,"
               "sat_base_torque_ticks,sat_base_force_ticks,sat_joint_torque_ticks,"
               "terminated_collision,min_clearance_m,min_clearance_t_s,min_clearance_part,"
               "min_clearance_body,min_clearance_target_m,min_clearance_base_m,"
               "min_clearance_self_m,self_contact,joint_limit_ticks,min_joint_margin_deg,"
               "rta_guarded,rta_to_recovery,rta_to_primary,rta_hold,rta_recovery_steps,rta_fired,"
               "rta_hold_fired,rta_first_switch_step");
  for (double w : kHoldWindows) std::fprintf(out.f, ",tight_pos_m_hold%g", w);
  for (double w : kHoldWindows) std::fprintf(out.f, ",tight_theta_deg_hold%g", w);
  std::fprintf(out.f, ",hash\n");
  for (const EpisodeRecord& rec : records) {
    const sim::EpisodeResult& e = rec.summary;
    const gnc::SuccessReport& s = e.success;
    std::fprintf(out.f,
                 "%" PRIu64 ",%" PRIu64
                 ",%.9g,%.9g,%.9g,%.9g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d,%.9g,"
                 "%.9g,%" PRIu64 ",%" PRIu64 ",%" PRIu64,
                 rec.index, e.sample.seed, e.sample.graspPointT.x(), e.sample.graspPointT.y(),
                 e.sample.spinRate * kDegPerRad, e.sample.spinError * kDegPerRad, s.success ? 1 : 0,
                 s.firstEntryTime, s.longestInside, s.totalInside, s.final.rAx, s.final.rTx,
                 s.final.theta * kDegPerRad, e.terminatedSingular ? 1 : 0, e.steps, e.rewardSum,
                 e.minSigma, e.saturation.baseTorqueTicks, e.saturation.baseForceTicks,
                 e.saturation.jointTorqueTicks);
    const sim::ClearanceSummary& c = e.clearance;
    std::fprintf(out.f, ",%d,%.9g,%.2f,%s,%s,%.9g,%.9g,%.9g,%d", e.terminatedCollision ? 1 : 0,
                 c.minClearance, c.t, c.part.data(), c.body.data(), c.groupMin[0], c.groupMin[1],
                 c.groupMin[2], c.selfContact ? 1 : 0);
    const sim::RtaSummary& g = e.rta;
    std::fprintf(out.f, ",%u,%.9g,%d,%u,%u,%u,%u,%u,%u,%d", e.jointLimits.ticksOutside,
                 e.jointLimits.minMargin * kDegPerRad, g.guarded ? 1 : 0, g.toRecovery, g.toPrimary,
                 g.toHold, g.recoverySteps, g.fired, g.holdFired, g.firstSwitchStep);
    for (double v : rec.tightPosition) std::fprintf(out.f, ",%.9g", v);
    for (double v : rec.tightAngle) std::fprintf(out.f, ",%.9g", v * kDegPerRad);
    std::fprintf(out.f, ",%016" PRIx64 "\n", e.hash);
  }
}

void writeSeries(const std::string& path, std::span<const EpisodeRecord> records) {
  File out(path);
  std::fprintf(out.f, "episode,t_s,r_ax_m,r_tx_m,r_m,theta_deg");
  for (int j = 1; j <= gnc::kArmJoints; ++j) std::fprintf(out.f, ",qm%d_deg", j);
  for (int j = 1; j <= gnc::kArmJoints; ++j) std::fprintf(out.f, ",cmd%d_deg_s", j);
  std::fprintf(out.f, ",base_att_err_deg,reward,sigma_min,min_clearance_m\n");
  for (const EpisodeRecord& rec : records) {
    for (const sim::SeriesRow& row : rec.series) {
      std::fprintf(out.f, "%" PRIu64 ",%.2f,%.9g,%.9g,%.9g,%.9g", rec.index, row.t, row.errors.rAx,
                   row.errors.rTx, row.errors.rNorm, row.errors.theta * kDegPerRad);
      for (int j = 0; j < gnc::kArmJoints; ++j)
        std::fprintf(out.f, ",%.9g", row.qm(j) * kDegPerRad);
      for (int j = 0; j < gnc::kArmJoints; ++j)
        std::fprintf(out.f, ",%.9g", row.command(j) * kDegPerRad);
      std::fprintf(out.f, ",%.9g,%.9g,%.9g,%.9g\n", row.baseAttitudeError.norm() * kDegPerRad,
                   row.reward, row.sigmaMin, row.minClearance);
    }
  }
}

void writeReplay(const std::string& csvPath, const std::string& jsonPath,
                 std::span<const EpisodeRecord> records, const sim::ScenarioConfig& cfg,
                 const std::string& scenarioPath) {
  std::vector<sim::ReplayEpisode> kept;
  {
    File out(csvPath);
    sim::writeReplayHeader(out.f);
    for (const EpisodeRecord& rec : records) {
      if (rec.replay.empty()) continue;
      for (const sim::ReplayRow& row : rec.replay) sim::writeReplayRow(out.f, rec.index, row);
      const sim::EpisodeResult& e = rec.summary;
      kept.push_back({rec.index, e.sample.seed, e.sample.graspPointT, e.success.firstEntryTime,
                      e.success.success});
    }
  }
  sim::writeReplayJson(jsonPath, cfg, scenarioPath, kept);
}

namespace {

/// Campaign statistics of the §4 summary.
struct Stats {
  double n = 0.0;
  int successes = 0, entered = 0, singular = 0, collisions = 0;
  std::vector<double> clearances;  ///< per episode, m
  std::array<std::vector<double>, 3> groupClearances;  ///< per episode: target, base, self (m)
  int selfContacts = 0;
  int jointLimitEpisodes = 0;         ///< episodes with a true joint angle beyond a limit
  double jointMargin = 1e300;         ///< rad, the campaign's least joint-limit margin
  int guarded = 0, switched = 0, held = 0;  ///< RTA: guarded episodes, with a switch, into HOLD
  std::uint64_t toRecovery = 0, recoverySteps = 0;
  std::array<int, 7> firedEpisodes{};  ///< per gnc::RtaCheck bit: episodes it fired in
  double closest = 0.0;                  ///< m, the campaign's smallest clearance
  std::string closestPart, closestBody;  ///< where it was
  double firstSum = 0.0, firstMax = 0.0, longestSum = 0.0, steps = 0.0;
  std::uint64_t satTicks = 0;
  nlohmann::json tight = nlohmann::json::object();
};

/// The q-quantile (nearest rank, 0: the minimum) of v; +inf when empty.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::infinity();
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)));
  return v[k];
}

nlohmann::json groupQuantiles(const std::vector<double>& v) {
  return {{"min", quantile(v, 0.0)}, {"p1", quantile(v, 0.01)}, {"median", quantile(v, 0.5)}};
}

Stats computeStats(std::span<const EpisodeRecord> records) {
  Stats s;
  s.n = static_cast<double>(records.size());
  for (const EpisodeRecord& rec : records) {
    const sim::EpisodeResult& e = rec.summary;
    s.successes += e.success.success ? 1 : 0;
    s.singular += e.terminatedSingular ? 1 : 0;
    s.collisions += e.terminatedCollision ? 1 : 0;
    if (s.clearances.empty() || e.clearance.minClearance < s.closest) {
      s.closest = e.clearance.minClearance;
      s.closestPart = e.clearance.part.data();
      s.closestBody = e.clearance.body.data();
    }
    s.clearances.push_back(e.clearance.minClearance);
    for (std::size_t g = 0; g < 3; ++g) s.groupClearances[g].push_back(e.clearance.groupMin[g]);
    s.selfContacts += e.clearance.selfContact ? 1 : 0;
    s.jointLimitEpisodes += e.jointLimits.ticksOutside > 0 ? 1 : 0;
    s.jointMargin = std::min(s.jointMargin, e.jointLimits.minMargin);
    s.guarded += e.rta.guarded ? 1 : 0;
    s.switched += e.rta.toRecovery > 0 ? 1 : 0;
    s.held += e.rta.toHold > 0 ? 1 : 0;
    s.toRecovery += e.rta.toRecovery;
    s.recoverySteps += e.rta.recoverySteps;
    for (std::size_t b = 0; b < s.firedEpisodes.size(); ++b) s.firedEpisodes[b] += (e.rta.fired >> b) & 1U;
    s.longestSum += e.success.longestInside;
    s.steps += e.steps;
    s.satTicks +=
        e.saturation.baseTorqueTicks + e.saturation.baseForceTicks + e.saturation.jointTorqueTicks;
    if (e.success.entered) {
      ++s.entered;
      s.firstSum += e.success.firstEntryTime;
      s.firstMax = std::max(s.firstMax, e.success.firstEntryTime);
    }
  }
  for (std::size_t w = 0; w < kHoldWindowCount; ++w) {
    // Every episode succeeds at a threshold above the largest per-episode tightest value.
    double pos = 0.0, ang = 0.0;
    for (const EpisodeRecord& rec : records) {
      pos = std::max(pos, rec.tightPosition[w]);
      ang = std::max(ang, rec.tightAngle[w] * kDegPerRad);
    }
    s.tight[std::to_string(static_cast<int>(kHoldWindows[w])) + "s"] = {{"position_m", pos},
                                                                        {"theta_deg", ang}};
  }
  return s;
}

/// The guard's campaign figures (all zero when no episode was guarded).
nlohmann::json rtaJson(const Stats& s) {
  static constexpr std::array<const char*, 7> kChecks = {"clearance", "sigma",      "joints", "output",
                                                         "growth",    "law_status", "predict"};
  nlohmann::json fired = nlohmann::json::object();
  for (std::size_t b = 0; b < kChecks.size(); ++b) fired[kChecks[b]] = s.firedEpisodes[b];
  return {{"guarded_episodes", s.guarded},
          {"switched_episodes", s.switched},
          {"hold_episodes", s.held},
          {"switches_to_recovery", s.toRecovery},
          {"recovery_step_fraction", s.recoverySteps / std::max(s.steps, 1.0)},
          {"episodes_per_check_fired", fired}};
}

void printSummary(const Stats& s, const sim::EpisodeConfig& ec, const McRun& run,
                  const char* hash) {
  std::printf("syncarm mc: %s guidance, campaign %s, %.0f episodes, seed %" PRIu64
              ", %d rank(s) x %d jobs\n",
              run.guidance.c_str(), run.campaign.c_str(), s.n, run.seed, run.ranks, run.jobs);
  std::printf("  success (r_ax, r_tx < %.3g m, theta < %.3g deg, held %.3g s): %.1f %% (%d/%.0f)\n",
              ec.thresholds.position, ec.thresholds.angle * kDegPerRad, ec.thresholds.hold,
              100.0 * s.successes / s.n, s.successes, s.n);
  std::printf("  first entry: mean %.1f s, max %.1f s (%d entered)\n",
              s.entered > 0 ? s.firstSum / s.entered : -1.0, s.firstMax, s.entered);
  std::printf("  longest consecutive time in threshold: mean %.1f s\n", s.longestSum / s.n);
  std::printf(
      "  tightest thresholds still at 100 %% (hold 30 s): position %.3g m, theta %.3g deg\n",
      s.tight["30s"]["position_m"].get<double>(), s.tight["30s"]["theta_deg"].get<double>());
  std::printf("  collision terminations %d, min clearance: min %.4g m, p1 %.4g m, median %.4g m (closest: %s vs %s)\n",
              s.collisions, quantile(s.clearances, 0.0), quantile(s.clearances, 0.01),
              quantile(s.clearances, 0.5), s.closestPart.c_str(), s.closestBody.c_str());
  std::printf("  min clearance per group (min / p1 / median, m): target %.4g / %.4g / %.4g, base %.4g / %.4g / %.4g, "
              "self %.4g / %.4g / %.4g; self contacts %d\n",
              quantile(s.groupClearances[0], 0.0), quantile(s.groupClearances[0], 0.01), quantile(s.groupClearances[0], 0.5),
              quantile(s.groupClearances[1], 0.0), quantile(s.groupClearances[1], 0.01), quantile(s.groupClearances[1], 0.5),
              quantile(s.groupClearances[2], 0.0), quantile(s.groupClearances[2], 0.01), quantile(s.groupClearances[2], 0.5),
              s.selfContacts);
  std::printf("  joint limits: %d episodes beyond one, least margin %.3g deg\n", s.jointLimitEpisodes,
              s.jointMargin * kDegPerRad);
  if (s.guarded > 0) {
    std::printf("  run-time assurance: %d of %d episodes switched to the recovery (%" PRIu64
                " switches, %.2f %% of steps on the recovery), %d into HOLD\n",
                s.switched, s.guarded, s.toRecovery, 100.0 * s.recoverySteps / std::max(s.steps, 1.0),
                s.held);
  }
  std::printf("  singular terminations %d, saturated ticks %" PRIu64 ", campaign hash %s\n",
              s.singular, s.satTicks, hash);
  std::printf("  this run: %d episodes in %.1f s (%.3g episodes/s, %.0f agent steps/s), %d from the journal\n",
              run.episodesRun, run.wallSeconds, run.episodesRun / std::max(run.wallSeconds, 1e-9),
              run.stepsRun / std::max(run.wallSeconds, 1e-9), run.episodesResumed);
}

}  // namespace

void writeSummary(const std::string& path, std::span<const EpisodeRecord> records,
                  const sim::EpisodeConfig& ec, const McRun& run) {
  const Stats s = computeStats(records);
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016" PRIx64, campaignHash(records));
  const nlohmann::json j = {{"guidance", run.guidance},
                            {"campaign", run.campaign},
                            {"seed", run.seed},
                            {"episodes", records.size()},
                            {"thresholds",
                             {{"position_m", ec.thresholds.position},
                              {"theta_deg", ec.thresholds.angle * kDegPerRad},
                              {"hold_s", ec.thresholds.hold}}},
                            {"agent_step_s", exec::periodS(ec.ticksPerStep, ec.controlPeriod)},
                            {"success_rate", s.successes / s.n},
                            {"entered", s.entered},
                            {"first_entry_mean_s", s.entered > 0 ? s.firstSum / s.entered : -1.0},
                            {"first_entry_max_s", s.entered > 0 ? s.firstMax : -1.0},
                            {"longest_inside_mean_s", s.longestSum / s.n},
                            {"terminated_singular", s.singular},
                            {"terminated_collision", s.collisions},
                            {"min_clearance_m",
                             {{"min", quantile(s.clearances, 0.0)},
                              {"p1", quantile(s.clearances, 0.01)},
                              {"median", quantile(s.clearances, 0.5)},
                              {"closest_part", s.closestPart},
                              {"closest_body", s.closestBody},
                              {"target", groupQuantiles(s.groupClearances[0])},
                              {"base", groupQuantiles(s.groupClearances[1])},
                              {"self", groupQuantiles(s.groupClearances[2])}}},
                            {"self_contacts", s.selfContacts},
                            {"joint_limit_episodes", s.jointLimitEpisodes},
                            {"min_joint_margin_deg", s.jointMargin * kDegPerRad},
                            {"rta", rtaJson(s)},
                            {"saturated_ticks", s.satTicks},
                            {"tightest_thresholds_100pct", s.tight},
                            {"campaign_hash", hash}};
  std::ofstream(path) << j.dump(2) << "\n";
  printSummary(s, ec, run, hash);
}

void writeRunInfo(const std::string& path, const McRun& run) {
  const double wall = std::max(run.wallSeconds, 1e-9);
  const nlohmann::json j = {{"ranks", run.ranks},
                            {"jobs_per_rank", run.jobs},
                            {"episodes_run", run.episodesRun},
                            {"episodes_from_journal", run.episodesResumed},
                            {"wall_s", run.wallSeconds},
                            {"episodes_per_s", run.episodesRun / wall},
                            {"agent_steps_per_s", run.stepsRun / wall},
                            {"remote_records", run.remoteRecords},
                            {"remote_bytes", run.remoteBytes},
                            {"lead_service_s", run.serviceSeconds},
                            {"write_s", run.writeSeconds}};
  std::ofstream(path) << j.dump(2) << "\n";
}

}  // namespace syncarm::tools
