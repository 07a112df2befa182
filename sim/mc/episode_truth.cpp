#include "sim/mc/episode_truth.hpp"

#include <algorithm>
#include <cstring>

#include "fsw/core/assert.hpp"
#include "sim/plant/state_hash.hpp"

namespace syncarm::sim {

EpisodeTruth::EpisodeTruth(const EpisodeConfig& config) : m_config(config), m_data(config.model) {
  SYNCARM_ASSERT(m_scorer.configure(config.scorer()) == gnc::Status::kOk);
  if (config.collisionTruth) {
    m_clearance.configure(config.model, config.target, config.clearance, config.truthSearch,
                         config.collisionTerminates);
  }
}

void EpisodeTruth::tick(const PlantState& s, double t) {
  if (m_clearance.configured()) m_clearance.tick(s, t);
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
  m_t = 0.0;
  if (m_clearance.configured()) {
    m_clearance.reset();
    m_clearance.tick(s, 0.0);
    m_result.clearance = m_clearance.summary();
  }
  m_clearance.beginStep();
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
  m_t = static_cast<double>(m_result.steps * m_config.ticksPerStep) * m_config.controlPeriod;
  bool done = score.done;
  if (m_clearance.configured()) {
    if (m_clearance.stepTicks() == 0) m_clearance.tick(s, m_t);  // no per-tick calls this step
    m_result.clearance = m_clearance.summary();
    m_result.terminatedCollision = m_result.clearance.contact;
    if (m_result.terminatedCollision) m_result.success.success = false;  // a contact is a failure
    done = done || m_result.terminatedCollision;
    m_clearance.beginStep();
  }
  return done;
}

}  // namespace syncarm::sim
