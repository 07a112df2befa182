// Every malformed Telecommand field gets the status docs/icd/dds.md gives
// it (1 bad-seq, 2 stale-seq, 3 bad-kind, 4 bad-argument, 5 bad-length),
// is counted as rejected, logs kTcRejected(seq, status), and changes
// nothing; a command of another run gets no reply at all.
#include "tests/unit/fsw/io/telecommand_fixture.hpp"

namespace syncarm::io::test {
namespace {

using exec::Mode;

class TelecommandFields : public TelecommandFixture {};

TEST_F(TelecommandFields, SeqZeroIsBadSeq) {
  expectRejected(command(0, TcKind::kMode, 1), TcStatus::kBadSeq, "bad-seq");
  EXPECT_EQ(m_ack.last_seq, 0u);
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);  // not executed
}

TEST_F(TelecommandFields, SeqBelowTheLastExecutedIsStaleSeq) {
  enterMode(5, Mode::kSync);
  expectRejected(command(4, TcKind::kMode, 2), TcStatus::kStaleSeq, "stale-seq");
  EXPECT_EQ(m_ack.last_seq, 5u);
  expectRejected(command(1, TcKind::kMode, 2), TcStatus::kStaleSeq, "stale-seq");
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);
}

TEST_F(TelecommandFields, SeqAboveTheLastWithAGapIsAccepted) {
  enterMode(1, Mode::kSync);
  enterMode(10, Mode::kHold);  // "> 0, increasing": gaps are allowed
  EXPECT_EQ(m_ack.last_seq, 10u);
}

TEST_F(TelecommandFields, ARejectedSeqIsNotTheLastExecuted) {
  // A rejected command changes nothing: last_seq stays, so the same seq,
  // corrected, is a new command (not a repeat answered from the store).
  enterMode(1, Mode::kSync);
  expectRejected(command(2, TcKind::kMode, 7), TcStatus::kBadArgument, "bad-argument");
  EXPECT_EQ(m_ack.last_seq, 1u);
  expectRejected(command(2, TcKind::kMode, 7), TcStatus::kBadArgument, "bad-argument");
  enterMode(2, Mode::kHold);
}

TEST_F(TelecommandFields, AnotherRunIdGetsNoReplyAndLeavesNoTrace) {
  syncarm_msg_Telecommand& tc = command(7, TcKind::kMode, 1);
  tc.run_id = kRunId + 1;
  std::memset(&m_ack, 0xA5, sizeof(m_ack));
  const syncarm_msg_TelecommandAck before = m_ack;
  const TcResult r = send(tc);
  EXPECT_FALSE(r.reply);
  EXPECT_FALSE(r.modeCommanded);
  EXPECT_EQ(std::memcmp(&m_ack, &before, sizeof(m_ack)), 0) << "the ack was touched";
  EXPECT_EQ(m_rig->handler.accepted(), 0u);
  EXPECT_EQ(m_rig->handler.rejected(), 0u);
  EXPECT_EQ(m_rig->events.size(), 0u);
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);
  enterMode(1, Mode::kSync);  // its seq 7 was not recorded as ours
}

TEST_F(TelecommandFields, UnknownKindIsBadKind) {
  std::uint32_t seq = 1;
  for (const std::uint8_t kind : {0, 8, 9, 100, 255}) {
    syncarm_msg_Telecommand& tc = command(seq++, TcKind::kMode);
    tc.kind = kind;
    expectRejected(tc, TcStatus::kBadKind, "bad-kind");
  }
  EXPECT_EQ(m_rig->handler.rejected(), 5u);
  EXPECT_EQ(m_rig->events.countOf(events::kTcRejected), 5u);
}

TEST_F(TelecommandFields, ModeArgumentOutsideZeroToTwoIsBadArgument) {
  expectRejected(command(1, TcKind::kMode, 3), TcStatus::kBadArgument, "bad-argument");
  expectRejected(command(2, TcKind::kMode, 0xFFFFFFFFu), TcStatus::kBadArgument, "bad-argument");
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);
}

TEST_F(TelecommandFields, NonZeroArgumentWhereNoneIsTakenIsBadArgument) {
  std::uint32_t seq = 1;
  for (const TcKind k : {TcKind::kCommit, TcKind::kRollback, TcKind::kShutdown}) {
    expectRejected(command(seq++, k, 1), TcStatus::kBadArgument, "bad-argument");
    expectRejected(command(seq++, k, 0x80000000u), TcStatus::kBadArgument, "bad-argument");
  }
  EXPECT_EQ(m_rig->tables.count(tables::TableStatus::kNoUpload), 0u);    // commit never ran
  EXPECT_EQ(m_rig->tables.count(tables::TableStatus::kNoPrevious), 0u);  // rollback never ran
}

TEST_F(TelecommandFields, PingWithAnArgumentIsBadArgument) {
  // PING takes no argument (ICD table: "—"); being outside the seq order
  // does not exempt it from the field checks.
  expectRejected(command(1, TcKind::kPing, 1), TcStatus::kBadArgument, "bad-argument");
  enterMode(5, Mode::kSync);
  expectRejected(command(3, TcKind::kPing, 1), TcStatus::kBadArgument, "bad-argument");
  EXPECT_EQ(m_ack.last_seq, 5u);  // outside the seq order still: not stale-seq
}

TEST_F(TelecommandFields, PingWithDataIsBadLength) {
  std::uint32_t seq = 1;
  for (const std::uint32_t len : {1u, 4096u, 4097u}) {
    syncarm_msg_Telecommand& tc = command(seq++, TcKind::kPing);
    tc.length = len;
    expectRejected(tc, TcStatus::kBadLength, "bad-length");
  }
}

TEST_F(TelecommandFields, LengthAboveTheDataCapacityIsBadLength) {
  ASSERT_EQ(sizeof(m_tc.data), 4096u);
  std::uint32_t seq = 1;
  expectAccepted(command(seq++, TcKind::kBeginUpload, 10'000));
  for (const std::uint32_t len : {4097u, 8192u, 0xFFFFFFFFu}) {
    syncarm_msg_Telecommand& tc = command(seq++, TcKind::kChunk, 0);
    tc.length = len;
    expectRejected(tc, TcStatus::kBadLength, "bad-length");
    EXPECT_EQ(m_ack.bytes_received, 0u);
  }
  syncarm_msg_Telecommand& mode = command(seq++, TcKind::kMode, 1);
  mode.length = 4097;
  expectRejected(mode, TcStatus::kBadLength, "bad-length");
  EXPECT_EQ(m_rig->tables.bytesReceived(), 0u);
}

TEST_F(TelecommandFields, AChunkOfExactlyTheCapacityIsNotBadLength) {
  const std::vector<std::uint8_t> bytes(8192, 0x5A);
  expectAccepted(command(1, TcKind::kBeginUpload, 8192));
  expectAccepted(chunk(2, bytes, 0, 4096));
  EXPECT_EQ(m_ack.bytes_received, 4096u);
  EXPECT_EQ(m_ack.table_status, 0u);
}

TEST_F(TelecommandFields, DataOnACommandThatTakesNoneIsBadLength) {
  std::uint32_t seq = 1;
  const std::pair<TcKind, std::uint32_t> kinds[] = {
      {TcKind::kMode, 1},     {TcKind::kBeginUpload, 100}, {TcKind::kCommit, 0},
      {TcKind::kRollback, 0}, {TcKind::kShutdown, 0},
  };
  for (const auto& [kind, arg] : kinds) {
    for (const std::uint32_t len : {1u, 4096u}) {
      syncarm_msg_Telecommand& tc = command(seq++, kind, arg);
      tc.length = len;
      expectRejected(tc, TcStatus::kBadLength, "bad-length");
    }
  }
  EXPECT_EQ(m_rig->handler.rejected(), 10u);
  EXPECT_EQ(m_rig->handler.accepted(), 0u);
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);   // MODE not executed
  const std::vector<std::uint8_t> bytes(16, 1);  // BEGIN_UPLOAD not executed:
  send(chunk(seq, bytes, 0, 16));
  EXPECT_EQ(m_ack.table_status, static_cast<std::uint16_t>(tables::TableStatus::kNoUpload));
}

}  // namespace
}  // namespace syncarm::io::test
