#pragma once
// DIR/campaign.json: what defines a campaign's results (guidance, campaign,
// seed, episode count, series choice, plant substeps, the bytes of the
// scenario file, the flight table and the policy image, run-time assurance
// on or off, and an injected policy fault). Every process that adds to or reads a
// journal checks it first, so a resume, a shard or a merge never mixes two
// campaigns. Wall time, ranks and threads are not in it: they change speed only.

#include <cstdint>
#include <string>

namespace syncarm::tools {

struct CampaignManifest {
  std::string guidance;
  std::string campaign;
  std::uint64_t seed = 0;
  int episodes = 0;
  int seriesEpisodes = 0;
  int seriesStride = 1;
  int plantSubsteps = 1;
  std::uint32_t configCrc = 0;  ///< CRC-32C of the scenario file
  std::uint32_t imageCrc = 0;   ///< CRC-32C of the policy image (0: none)
  std::uint32_t flightCrc = 0;  ///< CRC-32C of the flight table the scenario names
  bool rta = false;             ///< run-time assurance on (--rta, or the table's rta_enabled)
  double policyNoise = 0.0;     ///< --policy-noise sigma (0: none)
};

/// CRC-32C of a file's bytes. Throws std::runtime_error when it cannot be read.
std::uint32_t fileCrc(const std::string& path);

/// Writes DIR/campaign.json unless it exists (atomic: concurrent shards race
/// safely), then checks that the file on disk is `m`. Throws
/// std::runtime_error naming the first field that differs.
void claimManifest(const std::string& dir, const CampaignManifest& m);

/// Checks DIR/campaign.json against `m` (it must exist). Throws like claimManifest.
void checkManifest(const std::string& dir, const CampaignManifest& m);

/// Writes DIR/campaign.json over any old one (a fresh campaign).
void writeManifest(const std::string& dir, const CampaignManifest& m);

}  // namespace syncarm::tools
