#include "fsw/gnc/saturation.hpp"

#include <algorithm>

namespace syncarm::gnc {
namespace {

/// Clamps tau[first, first + count) to +/- limit; returns the number clamped.
int clampRange(model::VectorU& tau, int first, int count, double limit) {
  int clamped = 0;
  for (int i = first; i < first + count; ++i) {
    const double v = std::clamp(tau(i), -limit, limit);
    if (v != tau(i)) {
      tau(i) = v;
      ++clamped;
    }
  }
  return clamped;
}

}  // namespace

bool saturate(const ActuatorLimits& limits, model::VectorU& tau, SaturationCounters& counters) {
  const int n = static_cast<int>(tau.size()) - 6;
  const int nBase = clampRange(tau, 0, 3, limits.baseTorque);
  const int fBase = clampRange(tau, 3, 3, limits.baseForce);
  const int tArm = clampRange(tau, 6, n, limits.jointTorque);
  counters.baseTorqueTicks += nBase > 0 ? 1 : 0;
  counters.baseForceTicks += fBase > 0 ? 1 : 0;
  counters.jointTorqueTicks += tArm > 0 ? 1 : 0;
  counters.clampedComponents += static_cast<std::uint64_t>(nBase + fBase + tArm);
  return nBase + fBase + tArm > 0;
}

}  // namespace syncarm::gnc
