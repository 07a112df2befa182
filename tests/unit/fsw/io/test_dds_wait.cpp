// DdsDomain::wait's spin-then-block (issue 30): on a real loopback domain
// (one participant; a local write reaches its reader at once), the budget is
// checked, a spinning wait sees a sample written before or during it, and an
// empty one still ends in kTimeout (the blocking rest of the timeout). No
// assertion on wall time: the figures are docs/sil.md's, from
// tests/bench/sil/ab_sil.py.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/topics.hpp"
#include "tests/support/sil_slot.hpp"
#include "toolchain/cli/sil/loopback_config.hpp"

namespace io = syncarm::io;

namespace {

struct Domain {
  std::unique_ptr<syncarm::test::SilSlot> slot = syncarm::test::SilSlot::claim();  // no cross-talk
  io::DdsDomain dds;
  io::Topics topics;
  io::Writer<syncarm_msg_EpisodeCommand> writer;
  io::Reader<syncarm_msg_EpisodeCommand> reader;
  Domain() {
    const std::string dir = ::testing::TempDir();
    syncarm::ground::useLoopbackConfig(dir + "/dds_wait_cyclonedds.xml");
    EXPECT_EQ(dds.prepare(slot->domain(), nullptr), io::IoStatus::kOk);
    EXPECT_EQ(topics.create(dds), io::IoStatus::kOk);
    EXPECT_EQ(writer.prepare(dds, topics.episodeCmd, io::QosProfile::kCommand), io::IoStatus::kOk);
    EXPECT_EQ(reader.prepare(dds, topics.episodeCmd, io::QosProfile::kCommand, true),
              io::IoStatus::kOk);
  }
  int takeSeqs(std::uint32_t& last) {
    return reader.take([&](const syncarm_msg_EpisodeCommand& c) { last = c.seq; });
  }
};

syncarm_msg_EpisodeCommand command(std::uint32_t seq) {
  syncarm_msg_EpisodeCommand c{};
  c.run_id = 7;
  c.seq = seq;
  return c;
}

}  // namespace

TEST(DdsWait, TheSpinBudgetIsCheckedAndKeptWhenRefused) {
  Domain d;
  EXPECT_EQ(d.dds.spinNs(), 0);  // the default: block at once
  EXPECT_EQ(d.dds.setSpin(50'000), io::IoStatus::kOk);
  EXPECT_EQ(d.dds.spinNs(), 50'000);
  EXPECT_EQ(d.dds.setSpin(-1), io::IoStatus::kBadConfig);
  EXPECT_EQ(d.dds.setSpin(io::DdsDomain::kMaxSpinNs + 1), io::IoStatus::kBadConfig);
  EXPECT_EQ(d.dds.spinNs(), 50'000);
  EXPECT_EQ(d.dds.setSpin(io::DdsDomain::kMaxSpinNs), io::IoStatus::kOk);
}

TEST(DdsWait, ASpinningWaitTimesOutWhenNothingComesAndSeesWhatWasWritten) {
  Domain d;
  ASSERT_EQ(d.dds.setSpin(200'000), io::IoStatus::kOk);
  EXPECT_EQ(d.dds.wait(0), io::IoStatus::kTimeout);          // a poll: no spin
  EXPECT_EQ(d.dds.wait(100'000), io::IoStatus::kTimeout);    // budget above the timeout
  EXPECT_EQ(d.dds.wait(2'000'000), io::IoStatus::kTimeout);  // spin, then block the rest
  ASSERT_EQ(d.writer.write(command(1)), io::IoStatus::kOk);
  EXPECT_EQ(d.dds.wait(2'000'000), io::IoStatus::kOk);
  std::uint32_t last = 0;
  EXPECT_EQ(d.takeSeqs(last), 1);
  EXPECT_EQ(last, 1u);
}

TEST(DdsWait, ASampleWrittenDuringTheWaitEndsItWithOk) {
  // Spinning (1 ms budget) or blocked after it: either way the sample ends
  // the wait, well before its 5 s timeout, and nothing is lost.
  for (const std::int64_t spin : {std::int64_t{0}, std::int64_t{1'000'000}}) {
    Domain d;
    ASSERT_EQ(d.dds.setSpin(spin), io::IoStatus::kOk);
    std::atomic<bool> written{false};
    std::thread t([&] {
      std::this_thread::sleep_for(std::chrono::microseconds(300));
      written = d.writer.write(command(9)) == io::IoStatus::kOk;
    });
    const io::IoStatus w = d.dds.wait(5'000'000'000);
    t.join();
    EXPECT_TRUE(written);
    EXPECT_EQ(w, io::IoStatus::kOk) << "spin " << spin;
    std::uint32_t last = 0;
    EXPECT_EQ(d.takeSeqs(last), 1);
    EXPECT_EQ(last, 9u);
  }
}
