#include "sim/mc/episode_truth.hpp"

#include <algorithm>
#include <cstring>

#include "fsw/core/assert.hpp"
#include "sim/plant/state_hash.hpp"

namespace syncarm::sim {

EpisodeTruth::EpisodeTruth(const EpisodeConfig& config) : m_config(config), m_data(config.model) {
  SYNCARM_ASSERT(m_scorer.configure(config.scorer()) == gnc::Status::kOk);
}

gnc::EeErrors EpisodeTruth::sense(const PlantState& s, double& sigma) {
  gnc::RobotState x;
  x.q = s.q;
  x.u = s.u;
  const gnc::Sensing sensed = gnc::sense(m_config.model, m_data, x, desired(s));
  sigma = sensed.sigmaMin;
  return sensed.errors;
}

void EpisodeTruth::hash(const PlantState& s) {
  hashState(m_result.hash, s);
}

void EpisodeTruth::reset(const ScenarioSample& sample, const PlantState& s) {
  m_sample = sample;
  m_result = EpisodeResult{};
  m_result.sample = sample;
  m_result.hash = kStateHashSeed;
  m_result.posErr.reserve(static_cast<std::size_t>(m_config.stepsPerEpisode));
  m_result.angErr.reserve(static_cast<std::size_t>(m_config.stepsPerEpisode));
  double sigma = 0.0;
  const gnc::EeErrors e = sense(s, sigma);
  m_scorer.reset(e);
  m_result.minSigma = sigma;
}

bool EpisodeTruth::endOfStep(const PlantState& s) {
  double sigma = 0.0;
  const gnc::EeErrors e = sense(s, sigma);
  const gnc::StepScore score = m_scorer.step(e, sigma);
  m_result.rewardSum += score.reward;
  ++m_result.steps;
  hash(s);
  m_result.minSigma = std::min(m_result.minSigma, sigma);
  m_result.posErr.push_back(std::max(e.rAx, e.rTx));
  m_result.angErr.push_back(e.theta);
  m_result.terminatedSingular = score.singular;
  m_result.success = m_scorer.report();
  return score.done;
}

}  // namespace syncarm::sim
