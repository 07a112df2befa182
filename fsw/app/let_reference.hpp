#pragma once
// The in-process reference of the lockstep mission: sim/mc's EpisodeRunner
// driven through its step() API on the LET schedule the executive imposes —
// the command computed from the observation at the start of step n is
// applied during step n + 1 (step 0: zero command). Same seed, same
// functions: the mission's hash must equal this one bit for bit.

#include "fsw/gnc/guidance.hpp"
#include "sim/mc/episode.hpp"

namespace syncarm::app {

/// Result of the reference run.
struct ReferenceResult {
  int steps = 0;
  std::uint64_t hash = 0;  ///< EpisodeRunner::hash()
  bool terminatedSingular = false;
  gnc::SuccessReport success;
};

/// Runs up to `steps` agent steps of `sample` with `law` (reset here). Ground
/// side (allocates).
ReferenceResult runLetReference(const sim::EpisodeConfig& config, gnc::GuidanceLaw& law,
                                const sim::ScenarioSample& sample, int steps);

}  // namespace syncarm::app
