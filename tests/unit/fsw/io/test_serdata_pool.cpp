// The flight writers' serdata pool (fsw/io/serdata_pool.hpp, pooled_writer.hpp)
// on a real Cyclone domain in this process (loopback config, a SilSlot
// domain id): against Cyclone's own serializer as the reference.
//   - prepare binds each flight type (its self-check: a pooled serdata of the
//     probe equals Cyclone's byte for byte);
//   - random samples: the pooled serdata's CDR (header, body), key and hash
//     equal the serdata Cyclone makes of the same sample (sampleOf);
//   - samples written through the pool arrive intact at a reader;
//   - every slot comes back to the pool, and an empty pool is
//     kPoolExhausted + kSerdataPoolExhausted, not a malloc;
//   - the WHC node reserve runs.
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <random>
#include <string>

#include "fsw/io/dds_warmup.hpp"
#include "fsw/io/io_config.hpp"
#include "fsw/io/io_events.hpp"
#include "fsw/io/pooled_writer.hpp"
#include "fsw/io/topics.hpp"
#include "tests/support/sil_slot.hpp"
#include "tests/unit/fsw/io/io_test_support.hpp"
#include "toolchain/cli/sil/loopback_config.hpp"

namespace syncarm::io::test {
namespace {

class SerdataPoolTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ground::useLoopbackConfig("/tmp/syncarm-serdata-pool-" + std::to_string(getpid()) + ".xml");
    s_slot = syncarm::test::SilSlot::claim();  // a domain no other test uses meanwhile
  }
  static void TearDownTestSuite() { s_slot.reset(); }
  void SetUp() override {
    ASSERT_EQ(m_dds.prepare(s_slot->domain(), &m_events), IoStatus::kOk);
    ASSERT_EQ(m_topics.create(m_dds), IoStatus::kOk);
  }
  static inline std::unique_ptr<syncarm::test::SilSlot> s_slot;
  RecordingSink m_events;
  DdsDomain m_dds;
  Topics m_topics;
};

template <typename T>
void randomize(T& s, std::mt19937& rng) {
  auto* b = reinterpret_cast<unsigned char*>(&s);
  for (std::size_t i = 0; i < sizeof s; ++i) b[i] = static_cast<unsigned char>(rng());
}

// A pooled serdata and Cyclone's of the same sample: same bytes, key, hash.
template <typename T, std::uint32_t N>
void expectSameAsCyclone(PooledWriter<T, N>& w, DdsDomain& d, dds_entity_t topic, const T& s) {
  ddsi_serdata* ref = nullptr;
  ASSERT_EQ(sampleOf(d.participant(), topic, &s, &ref, d.events()), IoStatus::kOk);
  ddsi_serdata* mine = w.pool().make(&s);
  ASSERT_NE(mine, nullptr);
  const auto* r = reinterpret_cast<const ddsi_serdata_default*>(ref);
  const auto* m = reinterpret_cast<const ddsi_serdata_default*>(mine);
  EXPECT_EQ(ddsi_serdata_size(mine), ddsi_serdata_size(ref));
  EXPECT_EQ(m->hdr.identifier, r->hdr.identifier);
  EXPECT_EQ(m->hdr.options, r->hdr.options);
  EXPECT_EQ(0, std::memcmp(m->data, r->data, r->pos));
  EXPECT_EQ(m->key.keysize, r->key.keysize);
  EXPECT_EQ(0, std::memcmp(m->key.u.stbuf, r->key.u.stbuf, r->key.keysize));
  EXPECT_EQ(mine->hash, ref->hash);
  EXPECT_TRUE(ddsi_serdata_eqkey(mine, ref));
  ddsi_serdata_unref(mine);
  ddsi_serdata_unref(ref);
}

TEST_F(SerdataPoolTest, EveryFlightTypeSerializesAsCycloneDoes) {
  std::mt19937 rng(30);
  syncarm_msg_Telemetry tm{};
  syncarm_msg_TelecommandAck ack{};
  syncarm_msg_BaseWrench wr{};
  syncarm_msg_JointTorques tq{};
  PooledWriter<syncarm_msg_Telemetry, kTelemetryPool> tmW;
  PooledWriter<syncarm_msg_TelecommandAck, kAckPool> ackW;
  PooledWriter<syncarm_msg_BaseWrench, kStreamPool> wrW;
  PooledWriter<syncarm_msg_JointTorques, kStreamPool> tqW;
  ASSERT_EQ(tmW.prepare(m_dds, m_topics.telemetry, QosProfile::kTelemetry, tm), IoStatus::kOk);
  ASSERT_EQ(ackW.prepare(m_dds, m_topics.ack, QosProfile::kCommand, ack), IoStatus::kOk);
  ASSERT_EQ(wrW.prepare(m_dds, m_topics.wrench, QosProfile::kStream, wr), IoStatus::kOk);
  ASSERT_EQ(tqW.prepare(m_dds, m_topics.torques, QosProfile::kStream, tq), IoStatus::kOk);
  for (int i = 0; i < 200; ++i) {
    randomize(tm, rng);
    randomize(ack, rng);
    ack.reason[sizeof ack.reason - 1] = '\0';
    randomize(wr, rng);
    randomize(tq, rng);
    expectSameAsCyclone(tmW, m_dds, m_topics.telemetry, tm);
    expectSameAsCyclone(ackW, m_dds, m_topics.ack, ack);
    expectSameAsCyclone(wrW, m_dds, m_topics.wrench, wr);
    expectSameAsCyclone(tqW, m_dds, m_topics.torques, tq);
  }
  EXPECT_EQ(tmW.pool().available(), kTelemetryPool);
  EXPECT_EQ(m_events.size(), 0u);
}

TEST_F(SerdataPoolTest, WrittenSamplesArriveIntactAndSlotsComeBack) {
  PooledWriter<syncarm_msg_Telemetry, kTelemetryPool> w;
  syncarm_msg_Telemetry tm{};
  tm.run_id = kRunId;
  ASSERT_EQ(w.prepare(m_dds, m_topics.telemetry, QosProfile::kTelemetry, tm), IoStatus::kOk);
  Reader<syncarm_msg_Telemetry, 64> r;  // in this participant: Cyclone delivers locally
  ASSERT_EQ(r.prepare(m_dds, m_topics.telemetry, QosProfile::kTelemetry, false), IoStatus::kOk);
  std::mt19937 rng(7);
  std::uint32_t got = 0;
  for (std::uint32_t i = 0; i < 3 * kTelemetryPool; ++i) {
    randomize(tm, rng);
    tm.run_id = kRunId;
    tm.seq = i;
    ASSERT_EQ(w.write(tm), IoStatus::kOk) << i;
    const syncarm_msg_Telemetry sent = tm;
    (void)r.take([&](const syncarm_msg_Telemetry& s) {
      EXPECT_EQ(0, std::memcmp(&s, &sent, sizeof s)) << "sample " << i << " changed on the way";
      ++got;
    });
  }
  EXPECT_EQ(got, 3 * kTelemetryPool);
  EXPECT_EQ(w.pool().available(), kTelemetryPool);  // the reader's take released each
}

TEST_F(SerdataPoolTest, AnEmptyPoolIsAStatusAndAnEvent) {
  PooledWriter<syncarm_msg_BaseWrench, kStreamPool> w;
  syncarm_msg_BaseWrench s{};
  ASSERT_EQ(w.prepare(m_dds, m_topics.wrench, QosProfile::kStream, s), IoStatus::kOk);
  ddsi_serdata* held[kStreamPool];
  for (auto& h : held) ASSERT_NE(h = w.pool().make(&s), nullptr);
  EXPECT_EQ(w.write(s), IoStatus::kPoolExhausted);
  EXPECT_EQ(m_events.countOf(events::kSerdataPoolExhausted), 1u);
  for (auto* h : held) ddsi_serdata_unref(h);
  EXPECT_EQ(w.pool().available(), kStreamPool);
  EXPECT_EQ(w.write(s), IoStatus::kOk);
}

TEST_F(SerdataPoolTest, WriteBeforePrepareIsRefused) {
  PooledWriter<syncarm_msg_BaseWrench, kStreamPool> w;
  EXPECT_EQ(w.write(syncarm_msg_BaseWrench{}), IoStatus::kNotPrepared);
}

TEST_F(SerdataPoolTest, WhcNodeReserveRuns) {
  syncarm_msg_BaseWrench s{};
  s.run_id = 77;
  EXPECT_EQ(reserveWhcNodes(m_dds.participant(), m_topics.wrench, &s, 1024, &m_events),
            IoStatus::kOk);
  EXPECT_EQ(m_events.size(), 0u);
}

}  // namespace
}  // namespace syncarm::io::test
