#pragma once
// The one scorer of an episode (SPEC §4, §6): at the end of every agent step,
// from the EE errors and sigma_min of the state at that instant, the shaped
// reward (Eq. 11-13 + bonus), the success monitor, the singularity check and
// the episode's end. The reference runner, the simulator's truth, the
// in-process mission and the flight guidance task all score through it, so
// their results can only differ by what they feed it.

#include <cstdint>

#include "fsw/config/flight_keys.hpp"
#include "fsw/exec/rate_group_table.hpp"
#include "fsw/gnc/reward.hpp"
#include "fsw/gnc/singularity.hpp"
#include "fsw/gnc/success_monitor.hpp"

namespace syncarm::gnc {

/// What scoring needs; fixed for a campaign.
struct ScorerConfig {
  SuccessThresholds thresholds;
  RewardParams reward;
  double controlPeriod = exec::kMinorFrameS;  ///< s, one tick
  /// Ticks per agent step (the guidance period).
  std::int64_t ticksPerStep = exec::kGuidancePeriodTicks;
  /// Agent steps of an episode: one SPEC §4 episode (1400).
  std::int64_t stepsPerEpisode = config::kEpisodeSteps;
  double singularityThreshold = kDefaultSingularityThreshold;  ///< on sigma_min
};

/// The score of one agent step.
struct StepScore {
  double reward = 0.0;
  bool inside = false;    ///< the errors are inside the success thresholds
  bool singular = false;  ///< sigma_min below the threshold: the episode ends
  bool done = false;      ///< last step or singular
};

class EpisodeScorer {
 public:
  /// Returns kBadArgument for a non-positive period, step count or threshold.
  [[nodiscard]] Status configure(const ScorerConfig& c);
  /// Start of an episode with the initial errors (the reward's first U).
  void reset(const EeErrors& initial);
  /// End of the next agent step, errors and sigma_min of the state then.
  StepScore step(const EeErrors& e, double sigmaMin);

  /// Agent steps scored since reset().
  std::int64_t steps() const { return m_steps; }
  /// Time at the end of the last scored step, s: ticks x period (no drift).
  double time() const;
  const SuccessReport& report() const { return m_monitor.report(); }
  const ScorerConfig& config() const { return m_config; }

 private:
  ScorerConfig m_config;
  SuccessMonitor m_monitor;
  Reward m_reward;
  std::int64_t m_steps = 0;
};

}  // namespace syncarm::gnc
