#pragma once
// The SIL topics (docs/icd/dds.md): names and one creation order for every
// process, so every participant registers the same types under the same names.
#include "fsw/io/dds_endpoint.hpp"
#include "syncarm.h"

namespace syncarm::io {

struct Topics {
  dds_entity_t nav = 0, joint = 0, wrench = 0, torques = 0, telemetry = 0, tc = 0, ack = 0,
               episodeCmd = 0, episodeStatus = 0;
  /// Creates all nine topics. Returns kOk or kDdsError.
  IoStatus create(DdsDomain& d) noexcept;
};

/// True when every double of a[0..n) is finite.
bool allFinite(const double* a, int n) noexcept;

}  // namespace syncarm::io
