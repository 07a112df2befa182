#pragma once
// Init-time warm-up of Cyclone DDS state that its write path would otherwise
// allocate on the flight I/O thread (issue 30). Both use writers on a
// private partition (kInitPartition) of the flight topics: no reader of the
// ICD (default partition) ever matches them, so nothing of this reaches
// another process but the discovery of the short-lived endpoints.
#include <dds/dds.h>

#include <cstdint>

#include "fsw/exec/event_sink.hpp"
#include "fsw/io/io_status.hpp"

struct ddsi_serdata;

namespace syncarm::io {

/// The partition of the warm-up endpoints (never one of the ICD's).
inline constexpr const char* kInitPartition = "syncarm.init";

/// Writer-history (WHC) nodes put in Cyclone's node freelist at init. A
/// RELIABLE write takes one until every reader acknowledged the sample;
/// the freelist is split per thread (4 magazines of 256 nodes), so what the
/// I/O thread takes back after the ACKs can sit in the receive thread's
/// magazine for up to 256 nodes. Enough for the deepest history (telemetry,
/// KEEP_LAST 512) + acks (16 per source) + 4 x 256 parked, with margin;
/// Cyclone keeps at most 8,192. 4,096 x 144 bytes = 576 kB.
inline constexpr std::uint32_t kWhcNodeReserve = 4096;

/// Writes `sample` once on `topic` through a private-partition writer into
/// a private-partition reader of the same participant and takes it back as
/// Cyclone's serdata (its sertype is the topic's; its bytes are what
/// dds_write sends). `*out` holds one reference: the caller unrefs it.
/// Init time. Returns kOk or kDdsError (event kDdsCallFailed).
IoStatus sampleOf(dds_entity_t participant, dds_entity_t topic, const void* sample,
                  ddsi_serdata** out, exec::EventSink* events) noexcept;

/// Fills Cyclone's WHC node freelist with `nodes` nodes: a TRANSIENT_LOCAL
/// KEEP_LAST `nodes` writer on `topic` (private partition) keeps `nodes`
/// samples of `sample`'s instance, then unregisters it, which hands every
/// node to the freelist of the calling thread (the I/O thread: call it on
/// that thread), and is deleted. Init time. Returns kOk or kDdsError.
IoStatus reserveWhcNodes(dds_entity_t participant, dds_entity_t topic, const void* sample,
                         std::uint32_t nodes, exec::EventSink* events) noexcept;

}  // namespace syncarm::io
