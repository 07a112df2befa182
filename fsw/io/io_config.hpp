#pragma once
// Sizes of fsw/io (STYLE §5): the writer-history depths of the ICD's QoS
// profiles (docs/icd/dds.md § QoS) and the serdata pools of the flight
// writers (pooled_writer.hpp), which those depths bound.
#include <cstdint>

namespace syncarm::io {

/// KEEP_LAST depth of the command profile (telecommands, acks, episode control).
inline constexpr std::int32_t kCommandDepth = 16;
/// KEEP_LAST depth of the telemetry profile.
inline constexpr std::int32_t kTelemetryDepth = 512;

/// Telemetry serdata: one instance (run_id), so Cyclone's history holds at
/// most kTelemetryDepth frames not yet acknowledged, plus a few in flight.
inline constexpr std::uint32_t kTelemetryPool = kTelemetryDepth + 32;
/// Ack serdata: kCommandDepth per instance (run_id, source) not yet
/// acknowledged; 8 clients' worth at once, while acks come back in
/// milliseconds and a client waits for each before the next.
inline constexpr std::uint32_t kAckPool = 8 * kCommandDepth;
/// Per-tick BEST_EFFORT commands: a serdata lives only for its send.
inline constexpr std::uint32_t kStreamPool = 8;

static_assert(kTelemetryPool > static_cast<std::uint32_t>(kTelemetryDepth));
static_assert(kAckPool >= static_cast<std::uint32_t>(kCommandDepth));

}  // namespace syncarm::io
