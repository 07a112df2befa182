// Several ground clients (docs/icd/dds.md § Several ground clients): each
// source has its own seq order; a repeat returns the stored ack only when it
// is the same command (same digest), the same seq with another command is
// seq-reused and never executed; source 0 is bad-source; a new source beyond
// kMaxSources is too-many-sources. Each refusal of the source protocol logs
// kTcSourceRejected(source, status) before kTcRejected(seq, status).
#include "tests/unit/fsw/io/telecommand_fixture.hpp"

namespace syncarm::io::test {
namespace {

using exec::Mode;

class TelecommandSources : public TelecommandFixture {
 protected:
  syncarm_msg_Telecommand& from(std::uint32_t source, std::uint32_t seq, TcKind kind,
                                std::uint32_t arg0 = 0) {
    makeTc(m_tc, kRunId, seq, kind, arg0, source);
    return m_tc;
  }
  /// The last two events: kTcSourceRejected(source, want) then kTcRejected(seq, want).
  void expectSourceEvents(std::uint32_t source, std::uint32_t seq, TcStatus want) const {
    ASSERT_GE(m_rig->events.size(), 2u);
    const std::size_t n = m_rig->events.size();
    ASSERT_LE(n, RecordingSink::kCapacity);
    const exec::Event& ev = eventAt(n - 2);
    EXPECT_EQ(ev.id, events::kTcSourceRejected);
    EXPECT_EQ(ev.a0, static_cast<std::int32_t>(source));
    EXPECT_EQ(ev.a1, static_cast<std::int32_t>(want));
    EXPECT_EQ(m_rig->events.last().id, events::kTcRejected);
    EXPECT_EQ(m_rig->events.last().a0, static_cast<std::int32_t>(seq));
    EXPECT_EQ(m_rig->events.last().a1, static_cast<std::int32_t>(want));
  }
  exec::Event eventAt(std::size_t i) const { return m_rig->events.at(i); }
  /// Sends `tc`, expects a refusal `want` of the source protocol, nothing executed.
  void expectSourceRejected(const syncarm_msg_Telecommand& tc, TcStatus want, const char* reason) {
    const std::uint32_t rej = m_rig->handler.rejected();
    const std::size_t evs = m_rig->events.size();
    const TcResult r = send(tc);
    expectAnswers(tc, r);
    EXPECT_FALSE(r.shutdown);
    EXPECT_FALSE(r.modeCommanded);
    EXPECT_EQ(m_ack.accepted, 0);
    EXPECT_EQ(m_ack.status, static_cast<std::uint16_t>(want));
    EXPECT_STREQ(m_ack.reason, reason);
    EXPECT_EQ(m_rig->handler.rejected(), rej + 1);
    EXPECT_EQ(m_rig->events.size(), evs + 2);
    expectSourceEvents(tc.source, tc.seq, want);
  }
};

TEST_F(TelecommandSources, SourceZeroIsBadSourceForEveryKindPingIncluded) {
  expectSourceRejected(from(0, 1, TcKind::kMode, 1), TcStatus::kBadSource, "bad-source");
  expectSourceRejected(from(0, 1, TcKind::kShutdown), TcStatus::kBadSource, "bad-source");
  expectSourceRejected(from(0, 0, TcKind::kPing), TcStatus::kBadSource, "bad-source");
  EXPECT_EQ(m_ack.last_seq, 0u);
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);
}

TEST_F(TelecommandSources, TheOldFailureASecondClientsShutdownOnAUsedSeqIsItsOwnCommand) {
  // Issue 15: client B's SHUTDOWN with the seq of client A's MODE got A's
  // stored ack. Now B's seq 5 is B's own: executed, its own ack.
  expectAccepted(from(101, 5, TcKind::kMode, 1));
  const TcResult r = expectAccepted(from(202, 5, TcKind::kShutdown));
  EXPECT_TRUE(r.shutdown);
  EXPECT_EQ(m_ack.source, 202u);
  EXPECT_EQ(m_ack.kind, static_cast<std::uint8_t>(TcKind::kShutdown));
  EXPECT_EQ(m_ack.last_seq, 5u);
}

TEST_F(TelecommandSources, TheSameSourcesSeqWithAnotherCommandIsSeqReusedAndNotExecuted) {
  expectAccepted(from(101, 5, TcKind::kMode, 1));
  expectSourceRejected(from(101, 5, TcKind::kShutdown), TcStatus::kSeqReused, "seq-reused");
  EXPECT_EQ(m_ack.last_seq, 5u);
  expectSourceRejected(from(101, 5, TcKind::kMode, 2), TcStatus::kSeqReused, "seq-reused");
  // The original is still the one answered from the store.
  std::memset(&m_ack, 0, sizeof(m_ack));
  const TcResult r = send(from(101, 5, TcKind::kMode, 1));
  EXPECT_FALSE(r.modeCommanded);
  EXPECT_EQ(m_ack.accepted, 1);
  EXPECT_EQ(m_ack.kind, static_cast<std::uint8_t>(TcKind::kMode));
  EXPECT_EQ(m_ack.digest, tcDigest(from(101, 5, TcKind::kMode, 1)));
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);  // MODE HOLD on the reused seq never ran
}

TEST_F(TelecommandSources, AChunkWhoseDataDiffersOnTheSameSeqIsSeqReused) {
  std::vector<std::uint8_t> bytes(64, 0x11);
  expectAccepted(from(7, 1, TcKind::kBeginUpload, 64));
  makeChunk(m_tc, kRunId, 2, bytes, 0, 32, 7);
  expectAccepted(m_tc);
  bytes[3] = 0x12;  // same kind, offset, length; other data and CRC
  makeChunk(m_tc, kRunId, 2, bytes, 0, 32, 7);
  expectSourceRejected(m_tc, TcStatus::kSeqReused, "seq-reused");
  EXPECT_EQ(m_rig->tables.bytesReceived(), 32u);
}

TEST_F(TelecommandSources, StaleSeqIsPerSource) {
  expectAccepted(from(1, 50, TcKind::kMode, 1));
  expectAccepted(from(2, 3, TcKind::kMode, 1));  // not stale: source 2 has its own order
  EXPECT_EQ(m_ack.last_seq, 3u);
  expectRejected(from(1, 49, TcKind::kMode, 2), TcStatus::kStaleSeq, "stale-seq");
  EXPECT_EQ(m_ack.last_seq, 50u);
  expectRejected(from(2, 2, TcKind::kMode, 2), TcStatus::kStaleSeq, "stale-seq");
  EXPECT_EQ(m_ack.last_seq, 3u);
}

TEST_F(TelecommandSources, TheLaunchersShutdownIsNotStaleAfterAnotherClientsCommand) {
  expectAccepted(from(10, 1, TcKind::kMode, 1));
  expectAccepted(from(20, 900, TcKind::kMode, 1));  // another client far above
  EXPECT_TRUE(expectAccepted(from(10, 2, TcKind::kShutdown)).shutdown);
}

TEST_F(TelecommandSources, PingCarriesItsOwnSourcesLastSeq) {
  expectAccepted(from(1, 7, TcKind::kMode, 1));
  expectAccepted(from(2, 3, TcKind::kMode, 1));
  send(from(1, 0, TcKind::kPing));
  EXPECT_EQ(m_ack.last_seq, 7u);
  EXPECT_EQ(m_ack.source, 1u);
  send(from(2, 0, TcKind::kPing));
  EXPECT_EQ(m_ack.last_seq, 3u);
  send(from(3, 0, TcKind::kPing));  // unknown source: 0, and it takes no slot
  EXPECT_EQ(m_ack.last_seq, 0u);
  EXPECT_EQ(m_ack.accepted, 1);
}

TEST_F(TelecommandSources, ASeventeenthSourceIsTooManySourcesTheKnownOnesGoOn) {
  const std::uint32_t id = 1000;
  for (std::uint32_t i = 0; i < kMaxSources; ++i) expectAccepted(from(id + i, 1, TcKind::kMode, 0));
  expectSourceRejected(from(id + static_cast<std::uint32_t>(kMaxSources), 1, TcKind::kMode, 0),
                       TcStatus::kTooManySources, "too-many-sources");
  send(from(id + static_cast<std::uint32_t>(kMaxSources), 0,
            TcKind::kPing));  // PING still answered: it takes no slot
  EXPECT_EQ(m_ack.accepted, 1);
  expectAccepted(from(id, 2, TcKind::kMode, 0));  // a known source goes on
  // A rejected field check never claims a slot: a bad command of a new
  // source, table full, is bad-kind (its fields first), not too-many-sources.
  syncarm_msg_Telecommand& bad =
      from(id + static_cast<std::uint32_t>(kMaxSources) + 1, 1, TcKind::kMode, 0);
  bad.kind = 0;
  expectRejected(bad, TcStatus::kBadKind, "bad-kind");
}

TEST_F(TelecommandSources, ARejectedCommandOfANewSourceTakesNoSlot) {
  std::uint32_t id = 1;
  for (std::size_t i = 0; i + 1 < kMaxSources; ++i) expectAccepted(from(id++, 1, TcKind::kMode, 0));
  for (int i = 0; i < 5; ++i) {  // bad arguments from five other new sources
    expectRejected(from(id + 100 + i, 1, TcKind::kMode, 9), TcStatus::kBadArgument, "bad-argument");
  }
  expectAccepted(from(id, 1, TcKind::kMode, 0));  // the last free slot is still free
}

TEST_F(TelecommandSources, ACrcOnACommandWithoutDataIsBadArgument) {
  std::uint32_t seq = 1;
  const std::pair<TcKind, std::uint32_t> kinds[] = {
      {TcKind::kMode, 1},     {TcKind::kBeginUpload, 100}, {TcKind::kCommit, 0},
      {TcKind::kRollback, 0}, {TcKind::kShutdown, 0},      {TcKind::kPing, 0},
  };
  for (const auto& [kind, arg] : kinds) {
    syncarm_msg_Telecommand& tc = command(seq++, kind, arg);
    tc.crc = 0xDEADBEEF;
    expectRejected(tc, TcStatus::kBadArgument, "bad-argument");
  }
}

TEST(TelecommandDigest, CoversEveryFieldAndOnlyDataUpToLength) {
  syncarm_msg_Telecommand a{};
  makeTc(a, kRunId, 3, TcKind::kChunk, 16, 9);
  a.length = 4;
  a.crc = 77;
  a.data[0] = 1;
  const std::uint32_t d = tcDigest(a);
  EXPECT_NE(d, 0u);
  syncarm_msg_Telecommand b = a;
  b.data[4] = 0xFF;  // beyond length: not part of the command
  EXPECT_EQ(tcDigest(b), d);
  const auto changed = [&](auto mutate) {
    syncarm_msg_Telecommand c = a;
    mutate(c);
    return tcDigest(c) != d;
  };
  EXPECT_TRUE(changed([](auto& c) { c.run_id ^= 1; }));
  EXPECT_TRUE(changed([](auto& c) { c.source ^= 1; }));
  EXPECT_TRUE(changed([](auto& c) { c.seq ^= 1; }));
  EXPECT_TRUE(changed([](auto& c) { c.kind ^= 1; }));
  EXPECT_TRUE(changed([](auto& c) { c.arg0 ^= 1; }));
  EXPECT_TRUE(changed([](auto& c) { c.crc ^= 1; }));
  EXPECT_TRUE(changed([](auto& c) { c.length ^= 1; }));
  EXPECT_TRUE(changed([](auto& c) { c.data[3] ^= 1; }));
  // The ICD's byte layout, written out here independently of the handler.
  std::vector<std::uint8_t> bytes;
  for (const std::uint32_t v : {a.run_id, a.source, a.seq, a.arg0, a.crc, a.length}) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  bytes.push_back(a.kind);
  bytes.insert(bytes.end(), a.data, a.data + a.length);
  EXPECT_EQ(d, nn::crc32c(bytes.data(), bytes.size()));
}

}  // namespace
}  // namespace syncarm::io::test
