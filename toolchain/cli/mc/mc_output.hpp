#pragma once
// Output files and the printed summary of `syncarm mc` (ground side).
//   episodes.csv  one row per episode (README.md lists the columns)
//   series.csv    one row per agent step of the selected episodes
//   summary.json  the printed summary, machine-readable

#include <string>

#include "sim/mc/campaign.hpp"

namespace syncarm::tools {

/// Hold windows (s) for which the tightest thresholds are written (Figure 11).
inline constexpr double kHoldWindows[] = {10.0, 30.0, 60.0, 90.0};

struct McRun {
  std::string guidance;
  std::string campaign;
  std::uint64_t seed = 0;
  int jobs = 1;
  double wallSeconds = 0.0;
};

/// Writes episodes.csv. Throws std::runtime_error when the file cannot be written.
void writeEpisodes(const std::string& path, const sim::CampaignResult& r,
                   const sim::EpisodeConfig& ec);
/// Writes series.csv (all kept episodes in one file, `episode` column first).
void writeSeries(const std::string& path, const sim::CampaignResult& r);
/// Prints the §4-style summary to stdout and writes it as JSON.
void writeSummary(const std::string& path, const sim::CampaignResult& r,
                  const sim::EpisodeConfig& ec, const McRun& run);

}  // namespace syncarm::tools
