#include "sim/dds/episode_truth.hpp"

#include <algorithm>
#include <cstring>

#include "fsw/core/assert.hpp"
#include "fsw/gnc/singularity.hpp"
#include "sim/plant/state_hash.hpp"

namespace syncarm::sim {

EpisodeTruth::EpisodeTruth(const EpisodeConfig& config) : m_config(config), m_data(config.model) {
  SYNCARM_ASSERT(
      m_monitor.configure(config.thresholds, config.controlPeriod * config.ticksPerStep) ==
      gnc::Status::kOk);
  m_reward = gnc::Reward(config.reward);
}

gnc::EeErrors EpisodeTruth::sense(const PlantState& s, double& sigma) {
  gnc::RobotState x;
  x.q = s.q;
  x.u = s.u;
  const gnc::EeState measured = gnc::measureEe(m_config.model, m_data, x);
  sigma = gnc::sigmaMin(gnc::armJacobian(m_data.Jee));
  return gnc::eeErrors(x.q.q0, measured, desired(s));
}

void EpisodeTruth::hash(const PlantState& s) {
  hashState(m_result.hash, s);
}

void EpisodeTruth::reset(const ScenarioSample& sample, const PlantState& s) {
  m_sample = sample;
  m_monitor.reset();
  m_result = EpisodeResult{};
  m_result.sample = sample;
  m_result.hash = kStateHashSeed;
  double sigma = 0.0;
  const gnc::EeErrors e = sense(s, sigma);
  m_reward.reset(e);
  m_result.minSigma = sigma;
}

bool EpisodeTruth::endOfStep(std::int64_t tick, const PlantState& s) {
  double sigma = 0.0;
  const gnc::EeErrors e = sense(s, sigma);
  const double t = static_cast<double>(tick) * m_config.controlPeriod;
  m_result.rewardSum += m_reward.step(e);
  (void)m_monitor.update(t, e);  // the report holds what counts
  const bool singular = sigma < m_config.singularityThreshold;
  ++m_result.steps;
  hash(s);
  m_result.minSigma = std::min(m_result.minSigma, sigma);
  m_result.posErr.push_back(std::max(e.rAx, e.rTx));
  m_result.angErr.push_back(e.theta);
  m_result.terminatedSingular = singular;
  m_result.success = m_monitor.report();
  return singular || m_result.steps >= m_config.stepsPerEpisode;
}

}  // namespace syncarm::sim
