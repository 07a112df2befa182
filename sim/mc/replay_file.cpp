#include "sim/mc/replay_file.hpp"

#include <cinttypes>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fsw/core/units.hpp"

namespace syncarm::sim {
namespace {

void putVector(std::FILE* f, const Eigen::Vector3d& v) {
  std::fprintf(f, ",%.9g,%.9g,%.9g", v.x(), v.y(), v.z());
}

/// Scalar first, as on every file (docs/conventions.md).
void putQuaternion(std::FILE* f, const Eigen::Quaterniond& q) {
  std::fprintf(f, ",%.9g,%.9g,%.9g,%.9g", q.w(), q.x(), q.y(), q.z());
}

std::string absolutePath(const std::string& p) {
  return std::filesystem::weakly_canonical(std::filesystem::absolute(p)).string();
}

}  // namespace

void writeReplayHeader(std::FILE* f) {
  std::fprintf(f, "episode,t_s,r0_x_m,r0_y_m,r0_z_m,q_IB_w,q_IB_x,q_IB_y,q_IB_z");
  for (int j = 1; j <= gnc::kArmJoints; ++j) std::fprintf(f, ",qm%d_rad", j);
  std::fprintf(f,
               ",q_IT_w,q_IT_x,q_IT_y,q_IT_z,goal_x_m,goal_y_m,goal_z_m,q_IG_w,q_IG_x,q_IG_y,"
               "q_IG_z,ee_x_m,ee_y_m,ee_z_m,q_IEE_w,q_IEE_x,q_IEE_y,q_IEE_z,r_ax_m,r_tx_m,"
               "theta_deg,sat_base_torque_ticks,sat_base_force_ticks,sat_joint_torque_ticks,"
               "clearance_m,clearance_part,clearance_body\n");
}

void writeReplayRow(std::FILE* f, std::uint64_t episode, const ReplayRow& row) {
  // t from the integer tick: 0.0, 0.1, ... exactly, never an accumulated sum.
  std::fprintf(f, "%" PRIu64 ",%" PRId64 ".%" PRId64, episode, row.tick / 100,
               (row.tick / kReplayTicks) % 10);
  putVector(f, row.r0);
  putQuaternion(f, row.qIB);
  for (int j = 0; j < gnc::kArmJoints; ++j) std::fprintf(f, ",%.9g", row.qm(j));
  putQuaternion(f, row.qIT);
  putVector(f, row.goal);
  putQuaternion(f, row.qIG);
  putVector(f, row.ee);
  putQuaternion(f, row.qIEE);
  std::fprintf(f, ",%.9g,%.9g,%.9g", row.rAx, row.rTx, row.theta * core::kDegPerRad);
  if (row.saturationKnown) {
    std::fprintf(f, ",%" PRIu64 ",%" PRIu64 ",%" PRIu64, row.saturation.baseTorqueTicks,
                 row.saturation.baseForceTicks, row.saturation.jointTorqueTicks);
  } else {
    std::fprintf(f, ",,,");
  }
  std::fprintf(f, ",%.9g,%s,%s\n", row.clearance, row.clearancePart.data(), row.clearanceBody.data());
}

void writeReplayJson(const std::string& path, const ScenarioConfig& cfg,
                     const std::string& scenarioPath, std::span<const ReplayEpisode> episodes) {
  nlohmann::json panels = nlohmann::json::array();
  for (const PanelGeometry& p : cfg.target.panels) {
    panels.push_back(
        {{"mass_kg", p.mass}, {"x_extent_m", p.xExtent}, {"y_from_m", p.yFrom}, {"y_to_m", p.yTo}});
  }
  nlohmann::json list = nlohmann::json::array();
  for (const ReplayEpisode& e : episodes) {
    list.push_back({{"episode", e.episode},
                    {"seed", e.seed},
                    {"grasp_point_T_m", {e.graspPointT.x(), e.graspPointT.y(), e.graspPointT.z()}},
                    {"first_entry_s", e.firstEntryS},
                    {"success", e.success}});
  }
  const nlohmann::json j = {
      {"rate_hz", 10},
      {"urdf", absolutePath(cfg.urdfPath)},
      {"scenario", absolutePath(scenarioPath)},
      {"target",
       {{"radius_m", cfg.target.radius}, {"height_m", cfg.target.height}, {"panels", panels}}},
      {"episodes", list}};
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace syncarm::sim
