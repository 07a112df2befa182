#pragma once
// The replay files (docs/icd/replay.md), written by `syncarm mc` and by the
// SIL (syncarm-sim writes the CSV, the launcher the JSON): one text format
// for both, so the SIL's rows compare byte for byte with the runner's.
//   replay.csv   one row every 10 control ticks of each replayed episode
//   replay.json  rate, URDF and scenario paths, target geometry, episodes
// Ground side: may allocate; throws std::runtime_error when a file cannot be written.

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

#include "sim/config/scenario_config.hpp"
#include "sim/mc/replay_recorder.hpp"

namespace syncarm::sim {

/// The CSV header line (with its newline).
void writeReplayHeader(std::FILE* f);
/// One CSV line: `episode`, t_s (%.1f), the row in %.9g (angles of the errors
/// in deg); the saturation columns empty when the row does not know them.
void writeReplayRow(std::FILE* f, std::uint64_t episode, const ReplayRow& row);

/// What replay.json says of one replayed episode.
struct ReplayEpisode {
  std::uint64_t episode = 0;
  std::uint64_t seed = 0;  ///< the scenario's seed (episodes.csv `seed`)
  Eigen::Vector3d graspPointT = Eigen::Vector3d::Zero();  ///< m, in T
  double firstEntryS = -1.0;  ///< s; -1 never
  bool success = false;
};

/// Writes replay.json: the URDF (cfg.urdfPath) and `scenarioPath` as absolute paths.
void writeReplayJson(const std::string& path, const ScenarioConfig& cfg,
                     const std::string& scenarioPath, std::span<const ReplayEpisode> episodes);

}  // namespace syncarm::sim
