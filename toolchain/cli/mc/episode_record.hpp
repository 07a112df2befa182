#pragma once
// One finished episode as `syncarm mc` keeps it: every number its output
// files need (episodes.csv row, summary statistics, series and replay rows), and a
// framed binary form for the journal and for MPI messages. The output files
// are written from records only, so a campaign gathered from ranks, shards or
// a resumed journal gives the same bytes as one uninterrupted run.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/mc/campaign.hpp"
#include "toolchain/cli/mc/hold_windows.hpp"

namespace syncarm::tools {

struct EpisodeRecord {
  std::uint64_t index = 0;
  sim::EpisodeResult summary;  ///< posErr/angErr left empty: the tightest values below stand for them
  std::array<double, kHoldWindowCount> tightPosition{};  ///< m, per kHoldWindows entry
  std::array<double, kHoldWindowCount> tightAngle{};     ///< rad
  std::vector<sim::SeriesRow> series;
  std::vector<sim::ReplayRow> replay;  ///< 10 Hz rows (replay.csv); empty unless kept
};

/// The record of episode `index` (its per-step errors reduced to the tightest thresholds).
EpisodeRecord makeRecord(std::uint64_t index, const sim::EpisodeResult& r,
                         std::vector<sim::SeriesRow> series, std::vector<sim::ReplayRow> replay,
                         const sim::EpisodeConfig& ec);

/// Appends the framed record: magic ("SMC4"), payload length, payload, CRC-32C of the payload.
void encodeRecord(const EpisodeRecord& r, std::vector<std::uint8_t>& out);

enum class DecodeStatus { kOk, kTruncated, kBadMagic, kBadLength, kBadCrc };

/// Decodes the frame at the start of `in`; `used` is its size in bytes. A
/// frame cut short (a writer killed mid-write) is kTruncated.
DecodeStatus decodeRecord(std::span<const std::uint8_t> in, EpisodeRecord& r, std::size_t& used);

const char* decodeStatusName(DecodeStatus s);

/// FNV-1a over the episode hashes in index order (records sorted by index).
std::uint64_t campaignHash(std::span<const EpisodeRecord> records);

}  // namespace syncarm::tools
