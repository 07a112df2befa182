#pragma once
// Actuator saturation (SPEC §3): every component of tau = [n0 (B), f0 (I),
// taum] is clamped to its limit; the clamps are counted for telemetry.

#include <cstdint>

#include "fsw/gnc/gnc_config.hpp"
#include "fsw/model/config.hpp"

namespace syncarm::gnc {

/// Ticks on which at least one component of a group was clamped, and the
/// total clamped components, since the last reset.
struct SaturationCounters {
  std::uint64_t baseTorqueTicks = 0;
  std::uint64_t baseForceTicks = 0;
  std::uint64_t jointTorqueTicks = 0;
  std::uint64_t clampedComponents = 0;
};

/// Clamps tau (size 6 + n) in place per component and updates the counters.
/// Returns true when anything was clamped.
bool saturate(const ActuatorLimits& limits, model::VectorU& tau, SaturationCounters& counters);

}  // namespace syncarm::gnc
