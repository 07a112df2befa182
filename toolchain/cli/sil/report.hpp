#pragma once
// Printouts and files of `syncarm sil`: progress bar, success table,
// telemetry CSV (+ hash), plots (python3 + matplotlib, when available).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/mc/episode.hpp"
#include "syncarm.h"

namespace syncarm::tools {

/// Redraws one progress line on stderr from an EpisodeStatus.
void progressBar(const syncarm_msg_EpisodeStatus& s, double wallS);
/// Writes one row per frame; returns the telemetry hash (ground::hashTelemetry chain).
std::uint64_t writeTelemetryCsv(const std::string& path,
                                const std::vector<syncarm_msg_Telemetry>& tm);
/// The success table: SIL (sim truth + FSW telemetry, column `label`) beside
/// the reference (if any), then the verdict (verdict.hpp). `quantized`: the
/// joint path was CAN and `ref` is the CAN-quantized reference.
void printTable(std::FILE* f, const syncarm_msg_EpisodeStatus& r,
                const std::vector<syncarm_msg_Telemetry>& tm, std::uint64_t tmHash,
                const sim::EpisodeResult* ref, const std::string& label, bool quantized);
/// Runs toolchain/cli/sil/plot_telemetry.py on OUT/telemetry.csv (best effort).
void plot(const std::string& out);

}  // namespace syncarm::tools
