// BEGIN_UPLOAD / CHUNK / COMMIT / ROLLBACK through the telecommand handler
// (docs/icd/dds.md): a good upload is accepted and swaps only at the next
// guidance boundary; every table-service refusal is status 7 table-rejected
// with table_status = the TableStatus and reason = its name (e.g.
// image-bad-crc), counted, logged, and leaves the active image untouched.
#include "tests/unit/fsw/io/telecommand_fixture.hpp"

namespace syncarm::io::test {
namespace {

using syncarm::test::signedImage;
using syncarm::test::smallSpec;
using tables::TableStatus;
using Bytes = std::vector<std::uint8_t>;

class TelecommandTables : public TelecommandFixture {
 protected:
  /// Uploads `img` in 500-byte chunks from seq `seq` on; returns the next seq.
  std::uint32_t upload(const Bytes& img, std::uint32_t seq) {
    expectAccepted(command(seq++, TcKind::kBeginUpload, static_cast<std::uint32_t>(img.size())));
    for (std::size_t at = 0; at < img.size(); at += 500) {
      expectAccepted(chunk(seq++, img, at, std::min<std::size_t>(500, img.size() - at)));
    }
    EXPECT_EQ(m_ack.bytes_received, img.size());
    return seq;
  }
  /// `tc` is refused by the table service with `why`; the active image stays.
  void expectTableRejected(const syncarm_msg_Telecommand& tc, TableStatus why) {
    const std::uint32_t version = m_rig->tables.activeVersion();
    expectRejected(tc, TcStatus::kTableRejected, tables::toString(why));
    EXPECT_EQ(m_ack.table_status, static_cast<std::uint16_t>(why));
    m_rig->tables.onGuidanceRelease();  // a boundary: nothing may be armed
    EXPECT_EQ(m_rig->tables.activeVersion(), version);
  }
};

TEST_F(TelecommandTables, UploadCommitSwapsAtTheNextGuidanceBoundary) {
  const std::uint32_t seq = upload(signedImage(smallSpec(1, 3)), 1);
  expectAccepted(command(seq, TcKind::kCommit));
  EXPECT_EQ(m_ack.image_version, 0u);  // active version after the command: not yet
  EXPECT_EQ(m_rig->tables.activeVersion(), 0u);
  m_rig->tables.onGuidanceRelease();
  EXPECT_EQ(m_rig->tables.activeVersion(), 3u);
  expectPing(seq + 1, seq);
  EXPECT_EQ(m_ack.image_version, 3u);
}

TEST_F(TelecommandTables, RollbackReturnsToThePreviousImageAtTheNextBoundary) {
  std::uint32_t seq = upload(signedImage(smallSpec(1, 3)), 1);
  expectAccepted(command(seq++, TcKind::kCommit));
  m_rig->tables.onGuidanceRelease();
  seq = upload(signedImage(smallSpec(2, 4)), seq);
  expectAccepted(command(seq++, TcKind::kCommit));
  m_rig->tables.onGuidanceRelease();
  ASSERT_EQ(m_rig->tables.activeVersion(), 4u);
  expectAccepted(command(seq++, TcKind::kRollback));
  EXPECT_EQ(m_ack.image_version, 4u);
  m_rig->tables.onGuidanceRelease();
  EXPECT_EQ(m_rig->tables.activeVersion(), 3u);
}

TEST_F(TelecommandTables, UploadRefusals) {
  const Bytes img = signedImage(smallSpec(1, 3));
  expectTableRejected(chunk(1, img, 0, 100), TableStatus::kNoUpload);
  expectTableRejected(command(2, TcKind::kBeginUpload, 0), TableStatus::kBadUploadSize);
  expectTableRejected(command(3, TcKind::kCommit), TableStatus::kNoUpload);
  expectAccepted(command(4, TcKind::kBeginUpload, static_cast<std::uint32_t>(img.size())));
  syncarm_msg_Telecommand& bad = chunk(5, img, 0, 100);
  bad.crc ^= 1U;
  expectTableRejected(bad, TableStatus::kChunkBadCrc);
  EXPECT_EQ(m_ack.bytes_received, 0u);  // a rejected chunk changes nothing
  expectTableRejected(chunk(6, img, 100, 100), TableStatus::kChunkOutOfOrder);
  expectTableRejected(chunk(7, img, 0, 0), TableStatus::kChunkBadLength);
  expectAccepted(chunk(8, img, 0, 100));
  expectTableRejected(chunk(9, img, 50, 100), TableStatus::kChunkOverlap);
  Bytes padded = img;  // one byte beyond the announced size
  padded.push_back(0);
  expectTableRejected(chunk(10, padded, 100, img.size() - 99), TableStatus::kChunkPastEnd);
  expectTableRejected(command(11, TcKind::kCommit), TableStatus::kIncomplete);
  EXPECT_EQ(m_ack.bytes_received, 100u);
  EXPECT_EQ(m_rig->handler.rejected(), 9u);
  EXPECT_EQ(m_rig->events.countOf(events::kTcRejected), 9u);
}

TEST_F(TelecommandTables, ACorruptImageIsImageBadCrcAndTheRunningPolicyStays) {
  std::uint32_t seq = upload(signedImage(smallSpec(1, 3)), 1);
  expectAccepted(command(seq++, TcKind::kCommit));
  m_rig->tables.onGuidanceRelease();
  Bytes corrupt = signedImage(smallSpec(2, 4));
  corrupt[300] ^= 0x10;  // inside the weights; the chunks carry their own good CRCs
  seq = upload(corrupt, seq);
  expectTableRejected(command(seq, TcKind::kCommit), TableStatus::kImageBadCrc);
  EXPECT_STREQ(m_ack.reason, "image-bad-crc");
  EXPECT_EQ(m_ack.image_version, 3u);
}

TEST_F(TelecommandTables, RollbackWithoutPreviousAndCommitWhileSwapPendingAreRefused) {
  expectTableRejected(command(1, TcKind::kRollback), TableStatus::kNoPrevious);
  std::uint32_t seq = upload(signedImage(smallSpec(1, 3)), 2);
  expectAccepted(command(seq++, TcKind::kCommit));
  // Armed, not yet swapped: a second commit or a rollback must wait.
  EXPECT_EQ(send(command(seq++, TcKind::kCommit)).reply, true);
  EXPECT_EQ(m_ack.status, static_cast<std::uint16_t>(TcStatus::kTableRejected));
  EXPECT_EQ(m_ack.table_status, static_cast<std::uint16_t>(TableStatus::kSwapPending));
  EXPECT_STREQ(m_ack.reason, "swap-pending");
  m_rig->tables.onGuidanceRelease();
  EXPECT_EQ(m_rig->tables.activeVersion(), 3u);  // the armed swap was not disturbed
}

TEST_F(TelecommandTables, ShutdownIsAcceptedAndReported) {
  const TcResult r = expectAccepted(command(1, TcKind::kShutdown));
  EXPECT_TRUE(r.shutdown);
  EXPECT_FALSE(r.modeCommanded);
}

}  // namespace
}  // namespace syncarm::io::test
