#include "fsw/gnc/episode_scorer.hpp"

namespace syncarm::gnc {

Status EpisodeScorer::configure(const ScorerConfig& c) {
  if (!(c.controlPeriod > 0.0) || c.ticksPerStep <= 0 || c.stepsPerEpisode <= 0 ||
      !(c.singularityThreshold >= 0.0)) {
    return Status::kBadArgument;
  }
  const double stepPeriod = exec::periodS(c.ticksPerStep, c.controlPeriod);
  if (const Status s = m_monitor.configure(c.thresholds, stepPeriod); s != Status::kOk) return s;
  m_config = c;
  m_reward = Reward(c.reward);
  m_steps = 0;
  return Status::kOk;
}

void EpisodeScorer::reset(const EeErrors& initial) {
  m_monitor.reset();
  m_reward.reset(initial);
  m_steps = 0;
}

double EpisodeScorer::time() const {
  return static_cast<double>(m_steps * m_config.ticksPerStep) * m_config.controlPeriod;
}

StepScore EpisodeScorer::step(const EeErrors& e, double sigmaMin) {
  ++m_steps;
  StepScore s;
  s.reward = m_reward.step(e);
  s.inside = m_monitor.update(time(), e);
  s.singular = sigmaMin < m_config.singularityThreshold;
  s.done = s.singular || m_steps >= m_config.stepsPerEpisode;
  return s;
}

}  // namespace syncarm::gnc
