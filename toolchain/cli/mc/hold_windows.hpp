#pragma once
// The hold windows (s) for which `syncarm mc` reports the tightest
// thresholds (paper Figure 11), and their length in agent steps.

#include <cmath>
#include <cstddef>

#include "sim/mc/episode.hpp"

namespace syncarm::tools {

inline constexpr double kHoldWindows[] = {10.0, 30.0, 60.0, 90.0};
inline constexpr std::size_t kHoldWindowCount = std::size(kHoldWindows);

inline int holdSteps(const sim::EpisodeConfig& ec, double hold) {
  return static_cast<int>(
      std::ceil(hold / exec::periodS(ec.ticksPerStep, ec.controlPeriod) - 1e-9));
}

}  // namespace syncarm::tools
