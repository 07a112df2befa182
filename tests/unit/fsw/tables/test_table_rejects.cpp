// Every bad chunk and every bad image is rejected with its own status and an
// event, and through all of it the active policy's action on a fixed
// observation stays bit-identical.
#include <gtest/gtest.h>
#include <sodium.h>

#include <functional>

#include "tests/unit/fsw/tables/table_fixture.hpp"

namespace {

using namespace syncarm;
using tables::EventId;
using tables::TableStatus;
using test::Bytes;
using test::signedImage;
using test::smallSpec;

class TableRejects : public test::TableFixture {
 protected:
  void SetUp() override {
    TableFixture::SetUp();
    activate(signedImage(smallSpec(1, 10)));
    m_before = activeAction();
    m_next = signedImage(smallSpec(2, 11));
  }
  // The status came with an event carrying it, and the policy is untouched.
  void expectRejected(TableStatus got, TableStatus want, EventId event) {
    EXPECT_EQ(got, want) << tables::toString(got);
    EXPECT_EQ(m_events.last().id, event);
    EXPECT_EQ(m_events.last().arg0, static_cast<std::uint32_t>(want));
    m_svc->onGuidanceRelease();
    EXPECT_EQ(m_svc->activeVersion(), 10u);
    EXPECT_TRUE(sameBits(activeAction(), m_before));
  }
  Bytes forged(const std::function<void(Bytes&)>& edit) {
    Bytes img = m_next;
    edit(img);
    image::signImage(img, test::testKey());
    return img;
  }
  test::Action m_before{};
  Bytes m_next;
};

TEST_F(TableRejects, ChunkOutOfOrder) {
  ASSERT_EQ(m_svc->beginUpload(static_cast<std::uint32_t>(m_next.size())), TableStatus::kOk);
  expectRejected(sendChunk(m_next, 100, 100), TableStatus::kChunkOutOfOrder,
                 EventId::kChunkRejected);
  EXPECT_EQ(m_events.last().arg1, 100u);
}

TEST_F(TableRejects, ChunkOverlapping) {
  ASSERT_EQ(m_svc->beginUpload(static_cast<std::uint32_t>(m_next.size())), TableStatus::kOk);
  ASSERT_EQ(sendChunk(m_next, 0, 200), TableStatus::kOk);
  expectRejected(sendChunk(m_next, 150, 100), TableStatus::kChunkOverlap, EventId::kChunkRejected);
  expectRejected(sendChunk(m_next, 0, 200), TableStatus::kChunkOverlap, EventId::kChunkRejected);
}

TEST_F(TableRejects, ChunkPastTheEnd) {
  ASSERT_EQ(m_svc->beginUpload(static_cast<std::uint32_t>(m_next.size() - 10)), TableStatus::kOk);
  ASSERT_EQ(sendChunk(m_next, 0, 1000), TableStatus::kOk);
  expectRejected(sendChunk(m_next, 1000, 120), TableStatus::kChunkPastEnd, EventId::kChunkRejected);
  const std::uint8_t byte = 0;
  expectRejected(m_svc->writeChunk(0xFFFFFFFFu, &byte, 1, nn::crc32c(&byte, 1)),
                 TableStatus::kChunkPastEnd, EventId::kChunkRejected);  // no wrap-around
}

TEST_F(TableRejects, ChunkWithBadCrc) {
  ASSERT_EQ(m_svc->beginUpload(static_cast<std::uint32_t>(m_next.size())), TableStatus::kOk);
  const std::uint32_t crc = nn::crc32c(m_next.data(), 500) ^ 1u;
  expectRejected(m_svc->writeChunk(0, m_next.data(), 500, crc), TableStatus::kChunkBadCrc,
                 EventId::kChunkRejected);
  EXPECT_EQ(m_svc->bytesReceived(), 0u);
}

TEST_F(TableRejects, ChunkBadLengthAndNoUpload) {
  expectRejected(sendChunk(m_next, 0, 100), TableStatus::kNoUpload, EventId::kChunkRejected);
  ASSERT_EQ(m_svc->beginUpload(static_cast<std::uint32_t>(m_next.size())), TableStatus::kOk);
  expectRejected(m_svc->writeChunk(0, m_next.data(), 0, 0), TableStatus::kChunkBadLength,
                 EventId::kChunkRejected);
  Bytes big(tables::kMaxChunkSize + 1, 0);
  expectRejected(m_svc->writeChunk(0, big.data(), static_cast<std::uint32_t>(big.size()),
                                   nn::crc32c(big.data(), big.size())),
                 TableStatus::kChunkBadLength, EventId::kChunkRejected);
}

TEST_F(TableRejects, RejectedChunksChangeNothing) {
  ASSERT_EQ(m_svc->beginUpload(static_cast<std::uint32_t>(m_next.size())), TableStatus::kOk);
  ASSERT_EQ(sendChunk(m_next, 0, 400), TableStatus::kOk);
  EXPECT_NE(sendChunk(m_next, 800, 100), TableStatus::kOk);
  EXPECT_NE(sendChunk(m_next, 300, 200), TableStatus::kOk);
  EXPECT_NE(m_svc->writeChunk(400, m_next.data() + 400, 100, 0), TableStatus::kOk);
  ASSERT_EQ(sendChunk(m_next, 400, m_next.size() - 400), TableStatus::kOk);
  EXPECT_EQ(m_svc->commit(), TableStatus::kOk);
}

TEST_F(TableRejects, BadUploadSizeIncompleteAndPending) {
  expectRejected(m_svc->beginUpload(0), TableStatus::kBadUploadSize, EventId::kUploadRejected);
  expectRejected(m_svc->beginUpload(nn::kMaxImageSize + 1), TableStatus::kBadUploadSize,
                 EventId::kUploadRejected);
  expectRejected(m_svc->commit(), TableStatus::kNoUpload, EventId::kCommitRejected);
  ASSERT_EQ(m_svc->beginUpload(static_cast<std::uint32_t>(m_next.size())), TableStatus::kOk);
  ASSERT_EQ(sendChunk(m_next, 0, 500), TableStatus::kOk);
  expectRejected(m_svc->commit(), TableStatus::kIncomplete, EventId::kCommitRejected);
  ASSERT_EQ(sendChunk(m_next, 500, m_next.size() - 500), TableStatus::kOk);
  ASSERT_EQ(m_svc->commit(), TableStatus::kOk);
  EXPECT_EQ(m_svc->beginUpload(10), TableStatus::kSwapPending);
  EXPECT_EQ(m_svc->commit(), TableStatus::kSwapPending);
  EXPECT_EQ(m_svc->rollback(), TableStatus::kSwapPending);
}

TEST_F(TableRejects, EventsAreThrottledCountersAreNot) {
  const std::uint64_t before = m_events.total();
  for (int i = 0; i < 2000; ++i) EXPECT_EQ(sendChunk(m_next, 0, 10), TableStatus::kNoUpload);
  EXPECT_EQ(m_svc->count(TableStatus::kNoUpload), 2000u);
  // The first kEventThrottleBurst, then one at count 1024.
  EXPECT_EQ(m_events.total() - before, tables::kEventThrottleBurst + 1);
  EXPECT_TRUE(sameBits(activeAction(), m_before));
}

TEST_F(TableRejects, EachBadImageHasItsOwnStatus) {
  struct Case {
    const char* name;
    Bytes image;
    TableStatus want;
  };
  Bytes truncated(m_next.begin(), m_next.end() - 1);
  Bytes badCrc = m_next;
  badCrc[nn::kHeaderSize + 3] ^= 0x80;
  Bytes badSig = m_next;
  badSig[m_next.size() - 5] ^= 0x01;
  const std::vector<Case> cases = {
      {"truncated", truncated, TableStatus::kImageTruncated},
      {"magic", forged([](Bytes& b) { b[3] = 'x'; }), TableStatus::kImageBadMagic},
      {"format", forged([](Bytes& b) { image::putU16(b, nn::off::kFormatVersion, 9); }),
       TableStatus::kImageBadFormatVersion},
      {"header", forged([](Bytes& b) { b[nn::off::kReserved1] = 1; }),
       TableStatus::kImageBadHeader},
      {"dims", forged([](Bytes& b) { image::putU16(b, nn::off::kDims + 2, 600); }),
       TableStatus::kImageBadDims},
      {"size", forged([](Bytes& b) { image::putU16(b, nn::off::kDims + 2, 5); }),
       TableStatus::kImageSizeMismatch},
      {"shape", signedImage(test::randomSpec({32, 4, 6}, 3, 11)), TableStatus::kImageWrongShape},
      {"activation", forged([](Bytes& b) { b[nn::off::kActivations + 1] = 7; }),
       TableStatus::kImageBadActivation},
      {"scale", forged([](Bytes& b) { image::putF32(b, nn::off::kActionScale, 1.0f); }),
       TableStatus::kImageBadActionScale},
      {"value", forged([](Bytes& b) { image::putF32(b, nn::kHeaderSize + 400, std::nanf("")); }),
       TableStatus::kImageBadValue},
      {"version0", forged([](Bytes& b) { image::putU32(b, nn::off::kImageVersion, 0); }),
       TableStatus::kImageBadVersion},
      {"crc", badCrc, TableStatus::kImageBadCrc},
      {"signature", badSig, TableStatus::kImageBadSignature},
      {"key", signedImage(smallSpec(2, 11), test::untrustedKey()), TableStatus::kImageUnknownKey},
      {"older", signedImage(smallSpec(2, 9)), TableStatus::kOlderVersion},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    expectRejected(uploadAndCommit(c.image), c.want, EventId::kCommitRejected);
    EXPECT_EQ(m_svc->count(c.want), 1u);
  }
  EXPECT_EQ(uploadAndCommit(m_next), TableStatus::kOk);  // the good one still goes in
}

TEST_F(TableRejects, EverySingleByteCorruptionThroughTheService) {
  const Bytes& good = m_next;
  Bytes bad = good;
  std::uint32_t rejected = 0;
  for (std::size_t pos = 0; pos < good.size(); ++pos) {
    for (unsigned mask = 1; mask < 256; ++mask) {
      bad[pos] = static_cast<std::uint8_t>(good[pos] ^ mask);
      const TableStatus s = uploadAndCommit(bad);
      ASSERT_NE(s, TableStatus::kOk) << pos << " ^ " << mask;
      ++rejected;
    }
    bad[pos] = good[pos];
    m_svc->onGuidanceRelease();
    ASSERT_TRUE(sameBits(activeAction(), m_before)) << pos;
  }
  std::uint32_t counted = 0;
  for (int s = 1; s < static_cast<int>(TableStatus::kCount_); ++s) {
    counted += m_svc->count(static_cast<TableStatus>(s));
  }
  EXPECT_EQ(counted, rejected);
  EXPECT_EQ(m_svc->activeVersion(), 10u);
  EXPECT_EQ(uploadAndCommit(good), TableStatus::kOk);
}

}  // namespace
