// Policy upload during a running SIL episode (SPEC §9): the swap happens at
// a guidance boundary; a rollback returns to the previous image there too.
#include <gtest/gtest.h>

#include "tests/sil/dds/sil_fixture.hpp"

namespace syncarm::test {
namespace {

std::uint8_t k(io::TcKind kind) {
  return static_cast<std::uint8_t>(kind);
}

TEST(SilUpload, PolicySwitchesAtGuidanceBoundary) {
  SilPair p("policy");
  ASSERT_EQ(p.ground().upload(gentlePolicy(1)).accepted, 1);
  p.start(6, sim::Campaign::kNominal, 500);
  const std::vector<std::uint8_t> v2 = gentlePolicy(2);
  std::uint32_t tickBeforeCommit = 0;
  bool sent = false;
  syncarm_msg_TelecommandAck commitAck{};
  const syncarm_msg_EpisodeStatus s = p.ground().waitEpisode(
      [&](const syncarm_msg_EpisodeStatus& st) {
        if (sent || st.tick < 3000) return;
        sent = true;
        tickBeforeCommit = st.tick;  // the sim was at least here before the upload began
        commitAck = p.ground().upload(v2);
      },
      {}, 600.0);
  ASSERT_TRUE(sent);
  ASSERT_EQ(commitAck.accepted, 1) << commitAck.reason;
  ASSERT_EQ(s.state, 2);
  EXPECT_EQ(s.steps, 500U);
  const std::vector<syncarm_msg_Telemetry>& tm = p.ground().telemetry();
  const syncarm_msg_Telemetry& last = tm.back();
  EXPECT_EQ(last.image_version, 2U);
  EXPECT_EQ(last.mode, 1);  // still SYNC: no HOLD at the swap
  EXPECT_EQ(last.guidance_faults, 0U);
  ASSERT_NE(last.image_switch_tick, 0xFFFFFFFFu);
  EXPECT_EQ(last.image_switch_tick % 30, 0U) << "swap off a guidance boundary";
  EXPECT_GT(last.image_switch_tick, tickBeforeCommit);
  // Every frame before the swap tick shows version 1, every one from it on version 2.
  for (const syncarm_msg_Telemetry& t : tm) {
    if (t.episode != last.episode || t.episode_tick == 0) continue;
    EXPECT_EQ(t.image_version, t.episode_tick < last.image_switch_tick ? 1U : 2U)
        << "tick " << t.episode_tick;
  }
  // Rollback between episodes, then a short episode: version 1 is back.
  const syncarm_msg_TelecommandAck rb = p.ground().command(k(io::TcKind::kRollback));
  EXPECT_EQ(rb.accepted, 1) << rb.reason;
  p.ground().startEpisode(6, 0, 20);
  const syncarm_msg_EpisodeStatus s2 = p.ground().waitEpisode({}, {}, 300.0);
  ASSERT_EQ(s2.state, 2);
  EXPECT_EQ(p.ground().telemetry().back().image_version, 1U);
  EXPECT_EQ(p.ground().telemetry().back().image_switch_tick, 0U);  // swapped at the first boundary
}

}  // namespace
}  // namespace syncarm::test
