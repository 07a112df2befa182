#pragma once
// The telemetry hash: what a SIL run did, comparable across runs and slots.
#include <cstdint>

#include "fsw/core/fnv1a.hpp"
#include "fsw/io/topics.hpp"

namespace syncarm::ground {

/// FNV-1a over the deterministic fields of a telemetry frame, chained into h:
/// every field but the run id (which run, not what happened) and the
/// wall-clock-dependent ones (exec_mean_us, exec_max_us, overruns,
/// deadline_misses, events_stored, events_suppressed), zeroed.
std::uint64_t hashTelemetry(std::uint64_t h, const syncarm_msg_Telemetry& t);
inline constexpr std::uint64_t kHashSeed = core::kFnvBasis;

}  // namespace syncarm::ground
