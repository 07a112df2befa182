// The two exceptions to "one command, one execution" of docs/icd/dds.md:
// a repeat of the last executed seq is answered with the stored ack and not
// executed again (the ground resends until acknowledged), and PING is
// outside the seq order (any seq, 0 included): always answered, never
// recorded, its ack's last_seq telling a new ground session where to continue.
#include "tests/unit/fsw/io/telecommand_fixture.hpp"

namespace syncarm::io::test {
namespace {

using exec::Mode;

class TelecommandRepeat : public TelecommandFixture {};

TEST_F(TelecommandRepeat, ResendOfTheLastChunkGetsTheStoredAckAndWritesNothing) {
  const std::vector<std::uint8_t> bytes(300, 0x11);
  expectAccepted(command(1, TcKind::kBeginUpload, 300));
  expectAccepted(chunk(2, bytes, 0, 100));
  const syncarm_msg_TelecommandAck stored = m_ack;
  EXPECT_EQ(stored.bytes_received, 100u);
  const std::size_t evs = m_rig->events.size();
  std::memset(&m_ack, 0, sizeof(m_ack));
  const TcResult r = send(chunk(2, bytes, 0, 100));  // executed again it would be chunk-overlap
  EXPECT_TRUE(r.reply);
  EXPECT_EQ(std::memcmp(&m_ack, &stored, sizeof(m_ack)), 0) << "not the stored ack";
  EXPECT_EQ(m_rig->tables.bytesReceived(), 100u);
  EXPECT_EQ(m_rig->tables.count(tables::TableStatus::kChunkOverlap), 0u);
  EXPECT_EQ(m_rig->handler.accepted(), 2u);
  EXPECT_EQ(m_rig->handler.rejected(), 0u);
  EXPECT_EQ(m_rig->events.size(), evs);
  expectAccepted(chunk(3, bytes, 100, 100));  // the upload goes on above it
  EXPECT_EQ(m_ack.bytes_received, 200u);
}

TEST_F(TelecommandRepeat, ResendOfTheLastModeCommandIsNotExecutedAgain) {
  enterMode(1, Mode::kSync);
  (void)m_rig->ex.commandMode(Mode::kHold);  // another cause moves the mode on; always kOk
  tick();
  ASSERT_EQ(m_rig->ex.mode(), Mode::kHold);
  const TcResult r = send(command(1, TcKind::kMode, 1));
  EXPECT_TRUE(r.reply);
  EXPECT_FALSE(r.modeCommanded);
  EXPECT_EQ(m_ack.seq, 1u);
  EXPECT_EQ(m_ack.accepted, 1);
  EXPECT_EQ(m_ack.status, 0);
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold) << "the resent MODE SYNC ran again";
  EXPECT_EQ(m_rig->handler.accepted(), 1u);
}

TEST_F(TelecommandRepeat, ResendAfterAPingStillGetsTheExecutedCommandsAck) {
  enterMode(4, Mode::kSync);
  const syncarm_msg_TelecommandAck stored = m_ack;
  expectPing(9, 4);
  std::memset(&m_ack, 0, sizeof(m_ack));
  (void)send(command(4, TcKind::kMode, 1));
  EXPECT_EQ(std::memcmp(&m_ack, &stored, sizeof(m_ack)), 0);
  EXPECT_EQ(m_ack.kind, static_cast<std::uint8_t>(TcKind::kMode));
}

class TelecommandPing : public TelecommandFixture {};

TEST_F(TelecommandPing, FirstPingOfANewSessionLearnsLastSeqZero) {
  expectPing(1, 0);
  expectPing(1, 0);  // answered every time
}

TEST_F(TelecommandPing, IsAnsweredBelowAtAndAboveTheLastSeq) {
  enterMode(5, Mode::kSync);
  expectPing(3, 5);           // below: not stale
  expectPing(5, 5);           // equal: a ping ack, not the stored MODE ack
  expectPing(100, 5);         // above: not recorded ...
  enterMode(6, Mode::kHold);  // ... so 6 is still above the last seq
  EXPECT_EQ(m_ack.last_seq, 6u);
  EXPECT_EQ(m_rig->handler.accepted(), 2u);
}

TEST_F(TelecommandPing, ReportsUploadProgressAndTheActiveImage) {
  const std::vector<std::uint8_t> bytes(64, 3);
  expectAccepted(command(1, TcKind::kBeginUpload, 1000));
  expectAccepted(chunk(2, bytes, 0, 64));
  expectPing(3, 2);
  EXPECT_EQ(m_ack.bytes_received, 64u);
  EXPECT_EQ(m_ack.image_version, 0u);
}

TEST_F(TelecommandPing, WithSeqZeroIsAnswered) {
  // Outside the seq order, so any seq: a new client may PING with 0 before it knows its last_seq.
  expectPing(0, 0);
  enterMode(3, Mode::kSync);
  expectPing(0, 3);
}

}  // namespace
}  // namespace syncarm::io::test
