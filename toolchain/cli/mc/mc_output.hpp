#pragma once
// Output files and the printed summary of `syncarm mc` (ground side).
//   episodes.csv  one row per episode (README.md lists the columns)
//   series.csv    one row per agent step of the selected episodes
//   replay.csv    one row every 10 control ticks of the same episodes, and
//   replay.json   what a viewer needs beside them (docs/icd/replay.md)
//   summary.json  the printed summary, machine-readable
//   run.json      how this invocation ran: ranks, threads, wall time, rate
// All but run.json depend on the campaign only (the same bytes for any ranks,
// threads, shards or resumes); run.json is the one that changes.

#include <span>
#include <string>

#include "toolchain/cli/mc/episode_record.hpp"

namespace syncarm::tools {

struct McRun {
  std::string guidance;
  std::string campaign;
  std::uint64_t seed = 0;
  int ranks = 1;
  int jobs = 1;              ///< threads per rank
  double wallSeconds = 0.0;  ///< this invocation
  int episodesRun = 0;       ///< by this invocation
  int episodesResumed = 0;   ///< taken from the journal
  double stepsRun = 0.0;     ///< agent steps of the episodes this invocation ran
  int remoteRecords = 0;     ///< episodes rank 0 received from other ranks
  std::uint64_t remoteBytes = 0;
  double serviceSeconds = 0.0;  ///< rank 0's time serving them
  double writeSeconds = 0.0;    ///< sorting and writing the final files
};

/// Writes episodes.csv. Throws std::runtime_error when the file cannot be written.
void writeEpisodes(const std::string& path, std::span<const EpisodeRecord> records);
/// Writes series.csv (all kept episodes in one file, `episode` column first).
void writeSeries(const std::string& path, std::span<const EpisodeRecord> records);
/// Writes replay.csv (the kept episodes' 10 Hz rows, `episode` column first)
/// and replay.json (scenarioPath: the --config file).
void writeReplay(const std::string& csvPath, const std::string& jsonPath,
                 std::span<const EpisodeRecord> records, const sim::ScenarioConfig& cfg,
                 const std::string& scenarioPath);
/// Prints the §4-style summary to stdout and writes it as JSON.
void writeSummary(const std::string& path, std::span<const EpisodeRecord> records,
                  const sim::EpisodeConfig& ec, const McRun& run);
/// Writes run.json.
void writeRunInfo(const std::string& path, const McRun& run);

}  // namespace syncarm::tools
