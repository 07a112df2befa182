// The journal that makes `syncarm mc` resumable: a record survives the
// round trip bit for bit; a frame cut short is told apart from a damaged one;
// a torn tail and duplicates are dropped, a conflicting duplicate refused;
// the manifest refuses to mix two campaigns. Records carry the replay rows
// (docs/icd/replay.md) and are refused in the older SMC1 framing.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "fsw/nn/crc32c.hpp"
#include "tests/unit/sim/mc/mc_fixtures.hpp"
#include "toolchain/cli/mc/campaign_manifest.hpp"
#include "toolchain/cli/mc/journal.hpp"

namespace syncarm::tools {
namespace {

namespace fs = std::filesystem;

/// Records of three short real episodes (0 and 1 keep a series).
const std::vector<EpisodeRecord>& records() {
  static const std::vector<EpisodeRecord> recs = [] {
    sim::EpisodeConfig ec = sim::test::episodeConfig();
    ec.stepsPerEpisode = 60;
    const sim::CampaignSpec spec{sim::Campaign::kNominal, 5, 3, 1, 2, 1};
    sim::CampaignResult r = sim::runCampaign(sim::test::scenario(), ec, spec, sim::test::makeDls);
    std::vector<EpisodeRecord> out;
    for (std::size_t i = 0; i < 3; ++i) {
      std::vector<sim::SeriesRow> series = i < 2 ? r.series[i] : std::vector<sim::SeriesRow>{};
      std::vector<sim::ReplayRow> replay = i < 2 ? r.replay[i] : std::vector<sim::ReplayRow>{};
      EpisodeRecord rec = makeRecord(i, r.episodes[i], std::move(series), std::move(replay), ec);
      // The reduction to tightest values is sim::tightestPosition on the full per-step errors.
      EXPECT_EQ(rec.tightPosition[1],
                sim::tightestPosition(r.episodes[i], holdSteps(ec, kHoldWindows[1]), ec.thresholds.angle));
      out.push_back(std::move(rec));
    }
    return out;
  }();
  return recs;
}

std::vector<std::uint8_t> frame(const EpisodeRecord& r) {
  std::vector<std::uint8_t> b;
  encodeRecord(r, b);
  return b;
}

fs::path freshDir(const char* name) {
  const fs::path d = fs::temp_directory_path() / ("syncarm_mc_journal_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(EpisodeRecord, RoundTripsBitForBit) {
  for (const EpisodeRecord& r : records()) {
    const std::vector<std::uint8_t> b = frame(r);
    EpisodeRecord back;
    std::size_t used = 0;
    ASSERT_EQ(decodeRecord(b, back, used), DecodeStatus::kOk);
    EXPECT_EQ(used, b.size());
    EXPECT_EQ(frame(back), b);
    EXPECT_EQ(back.summary.hash, r.summary.hash);
    EXPECT_EQ(back.summary.rewardSum, r.summary.rewardSum);
    EXPECT_EQ(back.summary.sample.graspPointT, r.summary.sample.graspPointT);
    EXPECT_EQ(back.series.size(), r.series.size());
    if (!r.series.empty()) {
      EXPECT_EQ(back.series.back().qm, r.series.back().qm);
    }
    ASSERT_EQ(back.replay.size(), r.replay.size());
    for (std::size_t k = 0; k < r.replay.size(); ++k) {
      const sim::ReplayRow &a = back.replay[k], &b = r.replay[k];
      EXPECT_EQ(a.tick, b.tick);
      EXPECT_EQ(a.r0, b.r0);
      EXPECT_EQ(a.qIB.coeffs(), b.qIB.coeffs());
      EXPECT_EQ(a.qm, b.qm);
      EXPECT_EQ(a.qIT.coeffs(), b.qIT.coeffs());
      EXPECT_EQ(a.goal, b.goal);
      EXPECT_EQ(a.qIG.coeffs(), b.qIG.coeffs());
      EXPECT_EQ(a.ee, b.ee);
      EXPECT_EQ(a.qIEE.coeffs(), b.qIEE.coeffs());
      EXPECT_EQ(a.rAx, b.rAx);
      EXPECT_EQ(a.rTx, b.rTx);
      EXPECT_EQ(a.theta, b.theta);
      EXPECT_EQ(a.saturationKnown, b.saturationKnown);
      EXPECT_EQ(a.saturation.jointTorqueTicks, b.saturation.jointTorqueTicks);
      EXPECT_EQ(a.saturation.baseForceTicks, b.saturation.baseForceTicks);
      EXPECT_EQ(a.saturation.baseTorqueTicks, b.saturation.baseTorqueTicks);
    }
  }
  EXPECT_EQ(records()[0].series.size(), 60U);
  EXPECT_TRUE(records()[2].series.empty());
  // 60 steps of 30 ticks, a row every 10 ticks from tick 0: 181 rows, the
  // last at the episode's end with the runner's final errors to the bit.
  const EpisodeRecord& kept = records()[0];
  ASSERT_EQ(kept.replay.size(), 181U);
  EXPECT_EQ(kept.replay.front().tick, 0);
  EXPECT_EQ(kept.replay.back().tick, 1800);
  EXPECT_EQ(kept.replay.back().rAx, kept.summary.success.final.rAx);
  EXPECT_EQ(kept.replay.back().theta, kept.summary.success.final.theta);
  EXPECT_EQ(kept.replay.back().saturation.jointTorqueTicks,
            kept.summary.saturation.jointTorqueTicks);
  EXPECT_TRUE(records()[2].replay.empty());
  // Every quaternion of the rows in memory is a unit one (the file keeps 9 digits).
  for (const sim::ReplayRow& row : kept.replay) {
    for (const Eigen::Quaterniond* q : {&row.qIB, &row.qIT, &row.qIG, &row.qIEE})
      EXPECT_NEAR(q->norm(), 1.0, 1e-12) << row.tick;
  }
}

TEST(EpisodeRecord, AnSmc1FrameOrABadReplayFlagIsRefused) {
  std::vector<std::uint8_t> b = frame(records()[0]);
  EpisodeRecord r;
  std::size_t used = 0;
  std::vector<std::uint8_t> old = b;
  old[3] = '1';  // "SMC1": the frame before the replay rows
  EXPECT_EQ(decodeRecord(old, r, used), DecodeStatus::kBadMagic);
  old[3] = '2';  // "SMC2": the frame before the collision truth
  EXPECT_EQ(decodeRecord(old, r, used), DecodeStatus::kBadMagic);
  old[3] = '3';  // "SMC3": the frame before the joint-limit truth and the RTA counters
  EXPECT_EQ(decodeRecord(old, r, used), DecodeStatus::kBadMagic);
  EXPECT_EQ(b[0], 'S');
  EXPECT_EQ(b[3], '4');
  // The last replay row's saturation flag (before its 3 counters, its
  // clearance and place names, and the CRC) set to 2, the CRC made right
  // again: decode is strict about the flag.
  const std::size_t flag = b.size() - 4 - (8 + 2 * sizeof(sim::PlaceName)) - 3 * 8 - 1;
  ASSERT_EQ(b[flag], 1);
  b[flag] = 2;
  const std::uint32_t crc = nn::crc32c(b.data() + 8, b.size() - 12);
  std::memcpy(b.data() + b.size() - 4, &crc, sizeof crc);
  EXPECT_EQ(decodeRecord(b, r, used), DecodeStatus::kBadLength);
}

TEST(EpisodeRecord, ACutShortFrameIsTruncatedAndAFlippedBitIsACrcError) {
  const std::vector<std::uint8_t> b = frame(records()[1]);
  EpisodeRecord r;
  std::size_t used = 0;
  for (std::size_t n = 0; n < b.size(); n += 97) {
    EXPECT_EQ(decodeRecord({b.data(), n}, r, used), DecodeStatus::kTruncated) << n;
  }
  EXPECT_EQ(decodeRecord({b.data(), b.size() - 1}, r, used), DecodeStatus::kTruncated);
  for (std::size_t at : {std::size_t{8}, b.size() / 2, b.size() - 5}) {
    std::vector<std::uint8_t> bad = b;
    bad[at] ^= 0x10;
    EXPECT_EQ(decodeRecord(bad, r, used), DecodeStatus::kBadCrc) << at;
  }
  std::vector<std::uint8_t> magic = b;
  magic[0] ^= 1;
  EXPECT_EQ(decodeRecord(magic, r, used), DecodeStatus::kBadMagic);
}

TEST(Journal, ATornTailIsDroppedDuplicatesMergeAndAConflictIsRefused) {
  const fs::path dir = freshDir("torn");
  std::string first;
  {
    JournalWriter w(dir, "run");
    for (const EpisodeRecord& r : records()) w.append(r);
    first = w.path();
  }
  // A writer killed in the middle of its last record.
  fs::resize_file(first, fs::file_size(first) - 5);
  JournalContents c = readJournal(dir);
  ASSERT_EQ(c.records.size(), 2U);
  EXPECT_EQ(c.tornTails, 1);
  EXPECT_EQ(c.records[1].summary.hash, records()[1].summary.hash);
  {
    JournalWriter again(dir, "run");  // a resumed run writes a file of its own
    EXPECT_NE(again.path(), first);
    again.append(records()[2]);
    again.append(records()[0]);  // ran twice (e.g. by two shards): same bytes
  }
  c = readJournal(dir);
  ASSERT_EQ(c.records.size(), 3U);
  EXPECT_EQ(c.duplicates, 1);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(frame(c.records[i]), frame(records()[i]));
  EXPECT_EQ(campaignHash(c.records), campaignHash(records()));
  {
    EpisodeRecord other = records()[1];
    other.summary.hash ^= 1;
    JournalWriter w(dir, "shard-1");
    w.append(other);
  }
  EXPECT_THROW(readJournal(dir), std::runtime_error);
}

TEST(Journal, DamageInsideAFileIsAnError) {
  const fs::path dir = freshDir("damaged");
  std::string path;
  {
    JournalWriter w(dir, "run");
    w.append(records()[0]);
    w.append(records()[1]);
    path = w.path();
  }
  {
    std::FILE* f = std::fopen(path.c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    std::fseek(f, 40, SEEK_SET);
    std::fputc(0x55, f);
    std::fclose(f);
  }
  EXPECT_THROW(readJournal(dir), std::runtime_error);
}

TEST(CampaignManifest, ASecondCampaignInTheFolderIsRefused) {
  const fs::path dir = freshDir("manifest");
  const CampaignManifest m{"dls", "nominal", 1, 10, 2, 1, 1, 0x1234, 0};
  claimManifest(dir, m);
  claimManifest(dir, m);  // a second shard of the same campaign
  checkManifest(dir, m);
  CampaignManifest other = m;
  other.seed = 2;
  EXPECT_THROW(claimManifest(dir, other), std::runtime_error);
  EXPECT_THROW(checkManifest(dir, other), std::runtime_error);
  EXPECT_THROW(checkManifest(freshDir("none"), m), std::runtime_error);
}

}  // namespace
}  // namespace syncarm::tools
