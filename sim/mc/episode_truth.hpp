#pragma once
// The simulator's own scoring of an episode, from the true plant state at the
// end of every agent step, exactly as the reference runner does it
// (sim/mc/episode.cpp: sense(), step()): gnc::sense's EE errors and sigma_min
// into the one scorer (gnc::EpisodeScorer), and the FNV-1a hash of the plant
// state. So the SIL's
// result and hash compare one to one with `EpisodeRunner::run`.
#include <cstdint>
#include <optional>

#include "sim/mc/episode.hpp"

namespace syncarm::sim {

class EpisodeTruth {
 public:
  explicit EpisodeTruth(const EpisodeConfig& config);
  /// Start of an episode at the plant state s (t = 0).
  void reset(const ScenarioSample& sample, const PlantState& s);
  /// After every control tick (t: tick * dt): the collision truth on s.
  /// A sim that does not call it gets the check at step ends only.
  void tick(const PlantState& s, double t);
  /// End of the next agent step: scores the state s. Returns true when the
  /// episode ends here (last step, singular, or a contact in the step).
  bool endOfStep(const PlantState& s);
  /// The desired EE state at the target state (ICD NavState ee_*).
  gnc::EeState desired(const PlantState& s) const { return desiredEeState(m_sample, s.target); }
  /// Result so far (saturation counters: not known to the sim, left zero).
  const EpisodeResult& result() const { return m_result; }
  /// The collision truth (its last tick's check: the replay rows).
  const ClearanceTracker& clearanceTracker() const { return m_clearance; }

 private:
  gnc::EeErrors sense(const PlantState& s, double& sigma);
  void hash(const PlantState& s);

  const EpisodeConfig& m_config;
  model::RobotData m_data;
  gnc::EpisodeScorer m_scorer;
  ScenarioSample m_sample;
  EpisodeResult m_result;
  ClearanceTracker m_clearance;
  double m_t = 0.0;  ///< s, at the last step end
};

}  // namespace syncarm::sim
