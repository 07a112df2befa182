#include "sim/mc/campaign.hpp"

#include <exception>
#include <mutex>
#include <thread>

#include "fsw/core/fnv1a.hpp"
#include "sim/scenario/rng.hpp"

namespace syncarm::sim {
namespace {

/// Keeps every stride-th step of one episode.
class SeriesRecorder final : public EpisodeObserver {
 public:
  SeriesRecorder(const EpisodeRunner& runner, std::vector<SeriesRow>& rows, int stride)
      : m_runner(runner), m_rows(rows), m_stride(stride < 1 ? 1 : stride) {}
  void onStep(const StepRecord& r, const PlantState& s) override {
    if (r.step % m_stride != 0) return;
    SeriesRow row;
    row.t = r.t;
    row.errors = r.errors;
    row.qm = s.q.qm.head<gnc::kArmJoints>();
    row.command = r.command;
    row.reward = r.reward;
    row.sigmaMin = r.sigmaMin;
    row.minClearance = r.minClearance;
    row.baseAttitudeError = gnc::attitudeError(s.q.q0, m_runner.baseReference().q0);
    m_rows.push_back(row);
  }

 private:
  const EpisodeRunner& m_runner;
  std::vector<SeriesRow>& m_rows;
  int m_stride;
};

/// What a kept episode records: the series (per step) and the replay (per 10 ticks).
class KeptEpisode final : public EpisodeObserver {
 public:
  KeptEpisode(const EpisodeRunner& runner, std::vector<SeriesRow>& series,
              std::vector<ReplayRow>& replay, int stride)
      : m_series(runner, series, stride), m_replay(runner, replay) {}
  void onStep(const StepRecord& r, const PlantState& s) override { m_series.onStep(r, s); }
  void onTick(std::int64_t tick, const PlantState& s) override { m_replay.onTick(tick, s); }

 private:
  SeriesRecorder m_series;
  ReplayRecorder m_replay;
};

}  // namespace

ScenarioSample sampleEpisode(const ScenarioConfig& cfg, Campaign campaign, std::uint64_t seed,
                             std::uint64_t index) {
  return sampleScenario(cfg.campaign(campaignName(campaign)), -0.5 * cfg.target.height,
                        cfg.nominalQm, cfg.distance, episodeSeed(seed, index));
}

void runEpisodes(const ScenarioConfig& cfg, const EpisodeConfig& ec, const CampaignSpec& spec,
                 const GuidanceFactory& makeGuidance, const NextEpisode& next,
                 const EpisodeDone& done) {
  std::mutex failMutex;
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  auto worker = [&]() {
    try {
      EpisodeRunner runner(ec);
      std::unique_ptr<gnc::GuidanceLaw> guidance = makeGuidance(ec);
      for (int i = next(); i >= 0 && !failed; i = next()) {
        const ScenarioSample s =
            sampleEpisode(cfg, spec.campaign, spec.seed, static_cast<std::uint64_t>(i));
        std::vector<SeriesRow> series;
        std::vector<ReplayRow> replay;
        EpisodeResult r;
        if (i < spec.seriesEpisodes) {
          KeptEpisode rec(runner, series, replay, spec.seriesStride);
          r = runner.run(s, *guidance, &rec);
        } else {
          r = runner.run(s, *guidance);
        }
        done(i, std::move(r), std::move(series), std::move(replay));
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failMutex);
      if (!failure) failure = std::current_exception();
      failed = true;
    }
  };
  const int jobs = std::max(1, std::min(spec.jobs, spec.episodes));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

CampaignResult runCampaign(const ScenarioConfig& cfg, const EpisodeConfig& ec,
                           const CampaignSpec& spec, const GuidanceFactory& makeGuidance,
                           std::atomic<int>* completed) {
  CampaignResult result;
  result.episodes.resize(static_cast<std::size_t>(spec.episodes));
  result.series.resize(static_cast<std::size_t>(std::min(spec.seriesEpisodes, spec.episodes)));
  result.replay.resize(result.series.size());
  std::atomic<int> nextIndex{0};
  const NextEpisode next = [&]() {
    const int i = nextIndex++;
    return i < spec.episodes ? i : -1;
  };
  const EpisodeDone done = [&](int i, EpisodeResult&& r, std::vector<SeriesRow>&& series,
                               std::vector<ReplayRow>&& replay) {
    const auto k = static_cast<std::size_t>(i);  // each index is written by one worker only
    result.episodes[k] = std::move(r);
    if (k < result.series.size()) {
      result.series[k] = std::move(series);
      result.replay[k] = std::move(replay);
    }
    if (completed != nullptr) ++*completed;
  };
  runEpisodes(cfg, ec, spec, makeGuidance, next, done);
  return result;
}

std::uint64_t campaignHash(std::span<const std::uint64_t> episodeHashes) {
  std::uint64_t h = core::kFnvBasis;
  for (const std::uint64_t e : episodeHashes) h = core::fnv1aLe(h, e, 8);
  return h;
}

std::uint64_t campaignHash(const CampaignResult& r) {
  std::vector<std::uint64_t> hashes;
  hashes.reserve(r.episodes.size());
  for (const EpisodeResult& e : r.episodes) hashes.push_back(e.hash);
  return campaignHash(hashes);
}

}  // namespace syncarm::sim
