// Table service life cycle: boot with no / bad / good persisted image,
// commit then swap only at the guidance release, persistence by atomic
// rename, version monotonicity, rollback, and no allocation after configure.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/alloc_counter.hpp"
#include "tests/unit/fsw/tables/table_fixture.hpp"

namespace {

using namespace syncarm;
using tables::EventId;
using tables::TableStatus;
using test::Bytes;
using test::signedImage;
using test::smallSpec;

class TableService : public test::TableFixture {};

TEST_F(TableService, BootWithoutImageHolds) {
  EXPECT_EQ(m_svc->boot(), TableStatus::kNoImage);
  EXPECT_EQ(m_svc->activeModel(), nullptr);
  EXPECT_EQ(m_svc->activeVersion(), 0u);
  EXPECT_EQ(m_events.last().id, EventId::kBootHold);
  EXPECT_EQ(m_events.last().arg0, static_cast<std::uint32_t>(TableStatus::kNoImage));
}

TEST_F(TableService, BootWithCorruptImageHolds) {
  Bytes img = signedImage(smallSpec(1, 3));
  img[300] ^= 0x10;
  image::writeFile(m_path, img);
  EXPECT_EQ(m_svc->boot(), TableStatus::kImageBadCrc);
  EXPECT_EQ(m_svc->activeModel(), nullptr);
  EXPECT_EQ(m_events.last().id, EventId::kBootHold);
  EXPECT_EQ(m_events.last().arg0, static_cast<std::uint32_t>(TableStatus::kImageBadCrc));

  image::writeFile(m_path, Bytes(img.begin(), img.begin() + 500));
  EXPECT_EQ(m_svc->boot(), TableStatus::kImageTruncated);
  EXPECT_EQ(m_svc->activeModel(), nullptr);
}

TEST_F(TableService, CommitSwapsAtTheNextGuidanceReleaseOnly) {
  const Bytes v1 = signedImage(smallSpec(1, 1));
  ASSERT_EQ(test::TableFixture::upload(v1), TableStatus::kOk);
  ASSERT_EQ(m_svc->commit(), TableStatus::kOk);
  EXPECT_TRUE(m_svc->swapPending());
  EXPECT_EQ(m_svc->activeModel(), nullptr);  // still HOLD until the release
  EXPECT_EQ(m_events.last().id, EventId::kCommitAccepted);
  m_svc->onGuidanceRelease();
  EXPECT_FALSE(m_svc->swapPending());
  ASSERT_NE(m_svc->activeModel(), nullptr);
  EXPECT_EQ(m_svc->activeVersion(), 1u);
  EXPECT_EQ(m_events.last().id, EventId::kSwapped);
  m_svc->onGuidanceRelease();  // nothing armed: no change
  EXPECT_EQ(m_svc->activeVersion(), 1u);
}

TEST_F(TableService, LastGoodImagePersistsAndBoots) {
  const Bytes v4 = signedImage(test::defaultSpec(2, 4));
  activate(v4);
  const test::Action before = activeAction();
  EXPECT_EQ(image::readFile(m_path), v4);
  EXPECT_FALSE(std::filesystem::exists(m_path + ".tmp"));
  m_svc = makeService();  // a reboot
  ASSERT_EQ(m_svc->boot(), TableStatus::kOk);
  EXPECT_EQ(m_svc->activeVersion(), 4u);
  EXPECT_EQ(m_events.last().id, EventId::kBootLoaded);
  EXPECT_TRUE(sameBits(activeAction(), before));
}

TEST_F(TableService, OlderOrEqualVersionIsRejected) {
  activate(signedImage(smallSpec(1, 5)));
  const test::Action before = activeAction();
  EXPECT_EQ(uploadAndCommit(signedImage(smallSpec(2, 4))), TableStatus::kOlderVersion);
  EXPECT_EQ(m_events.last().id, EventId::kCommitRejected);
  EXPECT_EQ(m_events.last().arg0, static_cast<std::uint32_t>(TableStatus::kOlderVersion));
  EXPECT_EQ(uploadAndCommit(signedImage(smallSpec(2, 5))), TableStatus::kOlderVersion);
  m_svc->onGuidanceRelease();
  EXPECT_EQ(m_svc->activeVersion(), 5u);
  EXPECT_TRUE(sameBits(activeAction(), before));
  EXPECT_EQ(uploadAndCommit(signedImage(smallSpec(2, 6))), TableStatus::kOk);
}

TEST_F(TableService, RollbackReturnsToThePreviousImage) {
  const Bytes v1 = signedImage(smallSpec(1, 1));
  activate(v1);
  const test::Action a1 = activeAction();
  EXPECT_EQ(m_svc->rollback(), TableStatus::kNoPrevious);  // nothing before v1
  activate(signedImage(smallSpec(2, 2)));
  const test::Action a2 = activeAction();
  EXPECT_FALSE(sameBits(a1, a2));
  ASSERT_EQ(m_svc->rollback(), TableStatus::kOk);
  EXPECT_EQ(m_events.last().id, EventId::kRollbackRequested);
  EXPECT_EQ(m_svc->activeVersion(), 2u);  // not before the release
  m_svc->onGuidanceRelease();
  EXPECT_EQ(m_svc->activeVersion(), 1u);
  EXPECT_TRUE(sameBits(activeAction(), a1));
  EXPECT_EQ(image::readFile(m_path), v1);  // boot would load v1 too
  // A new upload overwrites the standby slot: nothing to roll back to.
  ASSERT_EQ(m_svc->beginUpload(100), TableStatus::kOk);
  EXPECT_EQ(m_svc->rollback(), TableStatus::kNoPrevious);
  EXPECT_EQ(m_events.last().id, EventId::kRollbackRejected);
}

TEST_F(TableService, PersistFailureIsAnEventNotALostPolicy) {
  tables::TableService::Config cfg;
  cfg.keys = test::trustedKeys();
  const std::string bad = (m_dir / "missing-dir" / "policy.img").string();
  cfg.persistPath = bad.c_str();
  cfg.events = &m_events;
  ASSERT_EQ(m_svc->configure(cfg), TableStatus::kOk);
  ASSERT_EQ(uploadAndCommit(signedImage(smallSpec(1, 1))), TableStatus::kOk);
  EXPECT_EQ(m_events.last().id, EventId::kPersistFailed);
  m_svc->onGuidanceRelease();
  EXPECT_EQ(m_svc->activeVersion(), 1u);
}

TEST_F(TableService, ConfigureNeedsKeysAndPath) {
  auto svc = std::make_unique<tables::TableService>();
  tables::TableService::Config cfg;
  cfg.persistPath = m_path.c_str();
  EXPECT_EQ(svc->configure(cfg), TableStatus::kNotConfigured);  // no key
  cfg.keys = test::trustedKeys();
  cfg.persistPath = nullptr;
  EXPECT_EQ(svc->configure(cfg), TableStatus::kNotConfigured);
  EXPECT_EQ(svc->beginUpload(10), TableStatus::kNotConfigured);
  EXPECT_EQ(svc->boot(), TableStatus::kNotConfigured);
}

TEST_F(TableService, NothingAllocatesAfterConfigure) {
  const Bytes v1 = signedImage(test::defaultSpec(3, 1));
  const Bytes v2 = signedImage(test::defaultSpec(4, 2));
  Bytes bad = v2;
  bad[1000] ^= 1;
  ASSERT_TRUE(test::allocCounterIsLive());  // a zero below means something
  const test::AllocationScope scope;
  activate(v1);
  EXPECT_EQ(uploadAndCommit(bad), TableStatus::kImageBadCrc);
  activate(v2);
  (void)activeAction();
  EXPECT_EQ(m_svc->rollback(), TableStatus::kOk);
  m_svc->onGuidanceRelease();
  (void)activeAction();
  EXPECT_EQ(m_svc->boot(), TableStatus::kOk);
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
