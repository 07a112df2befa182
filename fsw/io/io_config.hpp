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

/// Cyclone's receive buffers (its Sizing, added after the launcher's config
/// by DdsDomain::prepare). Cyclone carves each received datagram out of a
/// buffer of ReceiveBufferSize (default 1 MiB) and moves on through it while
/// messages are held (discovery, fragments): its pages become resident one
/// by one, about 10 kB per episode, and that RSS creep lasts the hundred
/// episodes a 1 MiB buffer takes to fill (issue 30 item 4, measured:
/// tests/soak/README.md). 32 KiB buffers fill and are freed every few
/// episodes. The chunk (the largest datagram received) is 32 KiB: the
/// SIL's peers send at most Cyclone's MaxMessageSize (14,720 bytes).
inline constexpr int kDdsReceiveBufferBytes = 32 * 1024;  ///< as in kDdsSizingXml
inline constexpr const char* kDdsSizingXml =
    "<CycloneDDS><Domain Id=\"any\"><Sizing><ReceiveBufferSize>32 KiB</ReceiveBufferSize>"
    "<ReceiveBufferChunkSize>32 KiB</ReceiveBufferChunkSize></Sizing></Domain></CycloneDDS>";

static_assert(kTelemetryPool > static_cast<std::uint32_t>(kTelemetryDepth));
static_assert(kAckPool >= static_cast<std::uint32_t>(kCommandDepth));

}  // namespace syncarm::io
