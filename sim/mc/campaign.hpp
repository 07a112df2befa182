#pragma once
// A Monte Carlo campaign on std::thread workers (ground side: may allocate).
// Episode i always gets the scenario episodeSeed(seed, i) and runs alone in
// one EpisodeRunner, so the results — and their bits — do not depend on the
// number of jobs, on scheduling or on which process runs it (syncarm mc
// spreads episodes over MPI ranks with runEpisodes); they are stored by index.

#include <atomic>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "sim/mc/episode.hpp"
#include "sim/mc/replay_recorder.hpp"

namespace syncarm::sim {

/// One row of a time series (one agent step of one episode), SI units.
struct SeriesRow {
  double t = 0.0;
  gnc::EeErrors errors;
  gnc::ArmVector qm = gnc::ArmVector::Zero();
  gnc::ArmVector command = gnc::ArmVector::Zero();
  Eigen::Vector3d baseAttitudeError = Eigen::Vector3d::Zero();  ///< rad, q0 vs q0*
  double reward = 0.0;
  double sigmaMin = 0.0;
  double minClearance = 1e300;  ///< m, the step's smallest clearance (collision truth)
};

/// The scenario of episode `index` of a campaign with master seed `seed`.
ScenarioSample sampleEpisode(const ScenarioConfig& cfg, Campaign campaign, std::uint64_t seed,
                             std::uint64_t index);

struct CampaignSpec {
  Campaign campaign = Campaign::kNominal;
  std::uint64_t seed = 1;
  int episodes = 1;
  int jobs = 1;
  int seriesEpisodes = 0;  ///< episodes 0..k-1 keep a time series and the replay rows
  int seriesStride = 1;    ///< keep every k-th step of those
};

struct CampaignResult {
  std::vector<EpisodeResult> episodes;         ///< by index
  std::vector<std::vector<SeriesRow>> series;  ///< by index, first seriesEpisodes
  std::vector<std::vector<ReplayRow>> replay;  ///< by index, first seriesEpisodes (10 Hz)
};

/// Makes one guidance law per worker.
using GuidanceFactory = std::function<std::unique_ptr<gnc::GuidanceLaw>(const EpisodeConfig&)>;

/// Hands a worker the index of its next episode; -1 when none is left.
using NextEpisode = std::function<int()>;
/// Takes one finished episode, its series and its replay rows (both empty
/// unless index < seriesEpisodes).
using EpisodeDone = std::function<void(int index, EpisodeResult&&, std::vector<SeriesRow>&&,
                                       std::vector<ReplayRow>&&)>;

/// Runs episodes on spec.jobs threads until `next` says -1. Both callbacks
/// are called from the worker threads (concurrently: they must be safe).
/// An exception in a worker stops the others' next fetch and is rethrown.
void runEpisodes(const ScenarioConfig& cfg, const EpisodeConfig& ec, const CampaignSpec& spec,
                 const GuidanceFactory& makeGuidance, const NextEpisode& next,
                 const EpisodeDone& done);

/// Runs the whole campaign. `completed` (optional) counts finished episodes for a progress bar.
CampaignResult runCampaign(const ScenarioConfig& cfg, const EpisodeConfig& ec,
                           const CampaignSpec& spec, const GuidanceFactory& makeGuidance,
                           std::atomic<int>* completed = nullptr);

/// Order-independent digest of a campaign: FNV-1a over the episode hashes in index order.
std::uint64_t campaignHash(std::span<const std::uint64_t> episodeHashes);
std::uint64_t campaignHash(const CampaignResult& r);

}  // namespace syncarm::sim
