#include "sim/mc/campaign.hpp"

#include <thread>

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
    row.baseAttitudeError = gnc::attitudeError(s.q.q0, m_runner.baseReference().q0);
    m_rows.push_back(row);
  }

 private:
  const EpisodeRunner& m_runner;
  std::vector<SeriesRow>& m_rows;
  int m_stride;
};

}  // namespace

ScenarioSample sampleEpisode(const ScenarioConfig& cfg, Campaign campaign, std::uint64_t seed,
                             std::uint64_t index) {
  return sampleScenario(cfg.campaign(campaignName(campaign)), -0.5 * cfg.target.height,
                        cfg.nominalQm, cfg.distance, episodeSeed(seed, index));
}

CampaignResult runCampaign(const ScenarioConfig& cfg, const EpisodeConfig& ec,
                           const CampaignSpec& spec, const GuidanceFactory& makeGuidance,
                           std::atomic<int>* completed) {
  CampaignResult result;
  const auto n = static_cast<std::size_t>(spec.episodes);
  result.episodes.resize(n);
  result.series.resize(static_cast<std::size_t>(std::min(spec.seriesEpisodes, spec.episodes)));
  std::atomic<int> next{0};
  auto worker = [&]() {
    EpisodeRunner runner(ec);
    std::unique_ptr<gnc::GuidanceLaw> guidance = makeGuidance(ec);
    for (int i = next++; i < spec.episodes; i = next++) {
      const ScenarioSample s =
          sampleEpisode(cfg, spec.campaign, spec.seed, static_cast<std::uint64_t>(i));
      const auto k = static_cast<std::size_t>(i);
      if (k < result.series.size()) {
        SeriesRecorder rec(runner, result.series[k], spec.seriesStride);
        result.episodes[k] = runner.run(s, *guidance, &rec);
      } else {
        result.episodes[k] = runner.run(s, *guidance);
      }
      if (completed != nullptr) ++*completed;
    }
  };
  const int jobs = std::max(1, std::min(spec.jobs, spec.episodes));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  return result;
}

std::uint64_t campaignHash(const CampaignResult& r) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const EpisodeResult& e : r.episodes) {
    for (int b = 0; b < 8; ++b) {
      h ^= (e.hash >> (8 * b)) & 0xFFU;
      h *= 0x100000001B3ULL;
    }
  }
  return h;
}

}  // namespace syncarm::sim
