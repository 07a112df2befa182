// SIL faults: the simulator killed mid-episode; malformed telecommands and
// bad policy uploads during an episode.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include "fsw/tables/table_service.hpp"
#include "tests/sil/dds/sil_fixture.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace syncarm::test {
namespace {

using io::TcKind;
using io::TcStatus;

std::uint8_t k(TcKind kind) {
  return static_cast<std::uint8_t>(kind);
}

TEST(SilFaults, SimKilledMidEpisodeFswHoldsOnStaleNav) {
  SilPair p("dls", "", SilPair::ddsJoints(), 250);  // the flight stale timeout
  p.start(2, sim::Campaign::kNominal, 0);
  std::uint32_t killedAt = 0;
  // Kill the simulator once it is 20 s (2,000 ticks) into the episode.
  const syncarm_msg_EpisodeStatus s = p.ground().waitEpisode(
      [&](const syncarm_msg_EpisodeStatus& st) {
        if (killedAt == 0 && st.tick >= 2000) {
          p.sim().kill();
          killedAt = st.tick;
        }
      },
      [&] { return killedAt == 0; }, 300.0);
  ASSERT_GT(killedAt, 0U);
  ASSERT_GE(p.sim().wait(5.0), 0);  // reaped: it is gone
  // The FSW, alone now, ticks on stale data every stale timeout (250 ms):
  // wait for its HOLD frame.
  const syncarm_msg_Telemetry* hold = nullptr;
  for (int i = 0; i < 200 && hold == nullptr; ++i) {  // up to ~10 s
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    (void)p.ground().command(k(TcKind::kPing));  // also pumps telemetry
    for (const syncarm_msg_Telemetry& t : p.ground().telemetry()) {
      if (t.mode == 2) {
        hold = &t;
        break;
      }
    }
  }
  ASSERT_NE(hold, nullptr) << "no HOLD telemetry after the sim was killed";
  EXPECT_EQ(hold->hold_reason, 2) << "hold reason should be nav-stale";
  // Detected at the 3rd tick without fresh nav (kNavStale), HOLD applied at
  // the next tick boundary (a task's mode request takes effect at its job's
  // deadline): the HOLD frame is the 4th stale tick's, whatever executive
  // tick it falls on (a periodic frame due there is this one).
  EXPECT_EQ(hold->nav_age, 4U);
  // nav_stale counts since boot, in ticks: every tick the FSW ran without
  // fresh nav, the 4 after the last fresh tick and any before it (a loaded
  // host that stalls the sim for a stale timeout, 250 ms, gets one: the
  // FSW's rule, not an error).
  const syncarm_msg_Telemetry& start = p.ground().telemetry().front();
  ASSERT_EQ(start.mode, 1);
  ASSERT_EQ(start.episode_tick, 0U);
  EXPECT_EQ(hold->nav_stale - start.nav_stale, staleTicksBetween(start, *hold));
  EXPECT_GE(hold->episode_tick + 1, killedAt);  // the last fresh tick: just before the kill
  std::printf(
      "sim killed at the status of tick %u: last fresh tick %u, HOLD frame at exec tick "
      "%llu, nav_age %u, nav_stale %u (%u before the last fresh tick)\n",
      killedAt, hold->episode_tick, static_cast<unsigned long long>(hold->exec_tick), hold->nav_age,
      hold->nav_stale, hold->nav_stale - hold->nav_age);
  (void)s;
}

/// Seven raw telecommands, each malformed in one way, sent mid-episode;
/// their acks are appended to `acks` (acks 0..6 in expectRejections).
void sendMalformedCommands(ground::Ground& g, std::vector<syncarm_msg_TelecommandAck>& acks) {
  auto tc = std::make_unique<syncarm_msg_Telecommand>();
  std::memset(tc.get(), 0, sizeof(*tc));
  tc->run_id = g.runId();
  tc->source = g.source();
  tc->seq = g.nextSeq();
  tc->kind = 99;  // unknown kind
  acks.push_back(g.commandRaw(*tc));
  tc->seq = g.nextSeq();
  tc->kind = k(TcKind::kMode);
  tc->arg0 = 7;  // no such mode
  acks.push_back(g.commandRaw(*tc));
  tc->seq = g.nextSeq();
  tc->arg0 = 1;
  tc->length = 5000;  // above the 4096-byte field
  acks.push_back(g.commandRaw(*tc));
  tc->seq = g.nextSeq();
  tc->kind = k(TcKind::kCommit);
  tc->arg0 = 0;
  tc->length = 3;  // data on a command that takes none
  acks.push_back(g.commandRaw(*tc));
  tc->seq = 0;  // seq 0
  tc->length = 0;
  acks.push_back(g.commandRaw(*tc));
  tc->seq = 1;  // below the last executed seq
  acks.push_back(g.commandRaw(*tc));
  tc->seq = g.nextSeq();
  tc->kind = k(TcKind::kChunk);  // a chunk with no upload begun
  tc->length = 16;
  acks.push_back(g.commandRaw(*tc));
}

/// Three bad uploads of `good` (a signed image), sent mid-episode; their
/// acks (four: the CRC case is a begin and a chunk) are appended to `acks`.
void sendBadUploads(ground::Ground& g, const std::vector<std::uint8_t>& good,
                    std::vector<syncarm_msg_TelecommandAck>& acks) {
  // A corrupted image: one weight byte flipped after signing.
  std::vector<std::uint8_t> bad = good;
  bad[nn::kHeaderSize + 1000] ^= 0x40;
  acks.push_back(g.upload(bad));
  // An unsigned image (key id and signature zero).
  acks.push_back(g.upload(image::packImage(gentleSpec(6))));
  // A chunk whose CRC does not match its data.
  acks.push_back(g.command(k(TcKind::kBeginUpload), static_cast<std::uint32_t>(good.size())));
  acks.push_back(g.command(k(TcKind::kChunk), 0, good.data(), 4096, 0xDEADBEEFu));
}

/// Every ack of the two senders above refused with its own status (the
/// begin-upload alone accepted), and no image ever made active.
void expectRejections(const std::vector<syncarm_msg_TelecommandAck>& acks) {
  const TcStatus expected[] = {TcStatus::kBadKind,       TcStatus::kBadArgument,
                               TcStatus::kBadLength,     TcStatus::kBadLength,
                               TcStatus::kBadSeq,        TcStatus::kStaleSeq,
                               TcStatus::kTableRejected, TcStatus::kTableRejected,
                               TcStatus::kTableRejected, TcStatus::kOk,
                               TcStatus::kTableRejected};
  for (std::size_t i = 0; i < acks.size(); ++i) {
    EXPECT_EQ(acks[i].status, static_cast<std::uint16_t>(expected[i]))
        << "ack " << i << ": " << acks[i].reason;
    EXPECT_EQ(acks[i].accepted, expected[i] == TcStatus::kOk ? 1 : 0) << "ack " << i;
    EXPECT_EQ(acks[i].image_version, 0U);
  }
  EXPECT_STREQ(acks[0].reason, "bad-kind");
  EXPECT_EQ(acks[6].table_status, static_cast<std::uint16_t>(tables::TableStatus::kNoUpload));
  EXPECT_EQ(acks[7].table_status, static_cast<std::uint16_t>(tables::TableStatus::kImageBadCrc));
  EXPECT_EQ(acks[8].table_status,
            static_cast<std::uint16_t>(tables::TableStatus::kImageUnknownKey));
  EXPECT_EQ(acks[10].table_status, static_cast<std::uint16_t>(tables::TableStatus::kChunkBadCrc));
}

TEST(SilFaults, MalformedTelecommandsAndBadUploadsRejectedEpisodeUnharmed) {
  SilPair p;
  p.start(4, sim::Campaign::kNominal, 400);
  bool done = false;
  std::vector<syncarm_msg_TelecommandAck> acks;
  const std::vector<std::uint8_t> good = gentlePolicy(5);
  const syncarm_msg_EpisodeStatus s = p.ground().waitEpisode(
      [&](const syncarm_msg_EpisodeStatus& st) {
        if (done || st.tick < 3000) return;
        done = true;
        sendMalformedCommands(p.ground(), acks);
        sendBadUploads(p.ground(), good, acks);
      },
      {}, 600.0);
  ASSERT_TRUE(done);
  ASSERT_EQ(acks.size(), 11U);
  expectRejections(acks);
  // The episode went on unharmed: the result is the reference's, to the bit.
  ASSERT_EQ(s.state, 2);
  const sim::EpisodeResult r = referenceRun(4, sim::Campaign::kNominal, 400);
  EXPECT_EQ(s.hash, r.hash);
  EXPECT_EQ(s.longest_inside, r.success.longestInside);
  const syncarm_msg_Telemetry& t = p.ground().telemetry().back();
  EXPECT_EQ(t.mode, 1);
  EXPECT_GE(t.tc_rejected, 9U);
  EXPECT_EQ(t.image_version, 0U);
}

}  // namespace
}  // namespace syncarm::test
