#pragma once
// OUT/result.json of `syncarm sil` (issue 16): the run's outcome for
// scripts (tests/cross/sil_aarch64.sh), so none has to parse the printed
// table: which FSW ran (architecture, command), the SIL's and the
// reference's state hash, the verdict (verdict.hpp) with every differing
// field, the telemetry hash and the wall time. Ground side: throws.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/mc/episode.hpp"
#include "syncarm.h"
#include "toolchain/cli/sil/verdict.hpp"

namespace syncarm::tools {

/// What the run was, as the launcher was told and resolved it.
struct RunInfo {
  std::string fswArch;  ///< x86_64 or aarch64
  bool fswEmulated = false;
  std::string fswCommand;  ///< the executable and what precedes the FSW's own arguments
  std::string jointBus;    ///< "DDS", "CAN-over-UDP", "SocketCAN vcan0"
  std::uint64_t seed = 0;
  std::string campaign, guidance;
};

/// The JSON text: verdict "bit-identical", "differs" or "none" (no reference).
std::string resultJson(const RunInfo& info, const syncarm_msg_EpisodeStatus& r,
                       std::uint64_t tmHash, std::size_t frames, const sim::EpisodeResult* ref,
                       const std::vector<Difference>& differences);
/// Writes resultJson(...) to `path`.
void writeResultJson(const std::string& path, const RunInfo& info,
                     const syncarm_msg_EpisodeStatus& r, std::uint64_t tmHash, std::size_t frames,
                     const sim::EpisodeResult* ref);

}  // namespace syncarm::tools
