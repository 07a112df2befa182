#pragma once
// Fixture of the telecommand tests: a TelecommandHandler on a real, started
// exec::Executive (lockstep clock, no tasks) and a real tables::TableService
// (trusted test key, persisted image in a scratch folder, booted with no
// image), its events recorded unthrottled. Helpers send one command and
// check the acknowledgement, the counters and the event against what
// docs/icd/dds.md § Telecommands says.

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "fsw/exec/event_log.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/lockstep_clock.hpp"
#include "fsw/io/io_events.hpp"
#include "fsw/io/telecommand.hpp"
#include "fsw/tables/table_service.hpp"
#include "tests/unit/fsw/io/io_test_support.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace syncarm::io::test {

/// Everything the handler talks to; large (table service): heap, before start().
struct TelecommandRig {
  ScratchDir dir;
  exec::EventLog log;
  exec::LockstepClock clock{log};
  exec::Executive ex{log};
  tables::CountingEventSink tableEvents;
  tables::TableService tables;
  RecordingSink events;  ///< the handler's events, unthrottled
  TelecommandHandler handler{kRunId, ex, tables, events};
  std::uint64_t nextTick = 0;
};

class TelecommandFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    m_rig = std::make_unique<TelecommandRig>();
    tables::TableService::Config tc{syncarm::test::trustedKeys(), m_rig->dir.imagePath(),
                                    &m_rig->tableEvents};
    ASSERT_EQ(m_rig->tables.configure(tc), tables::TableStatus::kOk);
    ASSERT_EQ(m_rig->tables.boot(), tables::TableStatus::kNoImage);
    exec::ExecConfig ec;
    ec.table = kLoggedFlightTable;
    ec.realtimePriority = false;
    ASSERT_EQ(m_rig->ex.configure(ec, m_rig->clock), exec::Status::kOk);
    ASSERT_EQ(m_rig->ex.start(), exec::Status::kOk);
    tick();  // tick 0: STANDBY, as after boot
  }
  void TearDown() override { ASSERT_EQ(m_rig->ex.stop(), exec::Status::kOk); }

  /// One executive tick (a commanded mode takes effect at it).
  void tick() { ASSERT_EQ(m_rig->clock.release(m_rig->nextTick++), exec::Status::kOk); }

  /// A command of our run with every other field zero.
  syncarm_msg_Telecommand& command(std::uint32_t seq, TcKind kind, std::uint32_t arg0 = 0) {
    makeTc(m_tc, kRunId, seq, kind, arg0);
    return m_tc;
  }
  syncarm_msg_Telecommand& chunk(std::uint32_t seq, const std::vector<std::uint8_t>& image,
                                 std::size_t at, std::size_t n) {
    makeChunk(m_tc, kRunId, seq, image, at, n);
    return m_tc;
  }
  /// Hands `tc` to the handler; the ack lands in m_ack.
  TcResult send(const syncarm_msg_Telecommand& tc) { return m_rig->handler.handle(tc, m_ack); }

  /// The ack answers `tc`: a reply for this run, its source, seq, kind and digest.
  void expectAnswers(const syncarm_msg_Telecommand& tc, const TcResult& r) const {
    EXPECT_TRUE(r.reply);
    EXPECT_EQ(m_ack.run_id, kRunId);
    EXPECT_EQ(m_ack.source, tc.source);
    EXPECT_EQ(m_ack.seq, tc.seq);
    EXPECT_EQ(m_ack.kind, tc.kind);
    EXPECT_EQ(m_ack.digest, tcDigest(tc));
  }

  /// Sends `tc` and expects it accepted: ack ok for its seq and kind, one
  /// more accepted, no more rejected, a kTcAccepted(seq, kind) event.
  TcResult expectAccepted(const syncarm_msg_Telecommand& tc) {
    const std::uint32_t acc = m_rig->handler.accepted(), rej = m_rig->handler.rejected();
    const TcResult r = send(tc);
    expectAnswers(tc, r);
    EXPECT_EQ(m_ack.accepted, 1);
    EXPECT_EQ(m_ack.status, 0) << m_ack.reason;
    EXPECT_STREQ(m_ack.reason, "ok");
    EXPECT_EQ(m_rig->handler.accepted(), acc + 1);
    EXPECT_EQ(m_rig->handler.rejected(), rej);
    EXPECT_EQ(m_rig->events.last().id, events::kTcAccepted);
    EXPECT_EQ(m_rig->events.last().a0, static_cast<std::int32_t>(tc.seq));
    EXPECT_EQ(m_rig->events.last().a1, tc.kind);
    return r;
  }

  /// Sends `tc` and expects it rejected with `want` (ICD status number and
  /// name in `reason`): one more rejected, no more accepted, a
  /// kTcRejected(seq, status) event, and nothing executed.
  TcResult expectRejected(const syncarm_msg_Telecommand& tc, TcStatus want, const char* reason) {
    const std::uint32_t acc = m_rig->handler.accepted(), rej = m_rig->handler.rejected();
    const std::size_t evs = m_rig->events.size();
    const TcResult r = send(tc);
    expectAnswers(tc, r);
    EXPECT_EQ(m_ack.accepted, 0);
    EXPECT_EQ(m_ack.status, static_cast<std::uint16_t>(want)) << m_ack.reason;
    EXPECT_STREQ(m_ack.reason, reason);
    EXPECT_EQ(m_rig->handler.accepted(), acc);
    EXPECT_EQ(m_rig->handler.rejected(), rej + 1);
    EXPECT_EQ(m_rig->events.size(), evs + 1);
    EXPECT_EQ(m_rig->events.last().id, events::kTcRejected);
    EXPECT_EQ(m_rig->events.last().a0, static_cast<std::int32_t>(tc.seq));
    EXPECT_EQ(m_rig->events.last().a1, static_cast<std::int32_t>(want));
    EXPECT_FALSE(r.shutdown);
    EXPECT_FALSE(r.modeCommanded);
    return r;
  }

  /// PING `seq` is answered ok with last_seq `last` and leaves no trace
  /// (no counter, no event: PING is never recorded).
  void expectPing(std::uint32_t seq, std::uint32_t last) {
    const std::uint32_t acc = m_rig->handler.accepted(), rej = m_rig->handler.rejected();
    const std::size_t evs = m_rig->events.size();
    std::memset(&m_ack, 0xA5, sizeof(m_ack));
    const TcResult r = send(command(seq, TcKind::kPing));
    EXPECT_TRUE(r.reply);
    EXPECT_FALSE(r.modeCommanded);
    EXPECT_FALSE(r.shutdown);
    EXPECT_EQ(m_ack.run_id, kRunId);
    EXPECT_EQ(m_ack.seq, seq);
    EXPECT_EQ(m_ack.kind, static_cast<std::uint8_t>(TcKind::kPing));
    EXPECT_EQ(m_ack.accepted, 1);
    EXPECT_EQ(m_ack.status, 0);
    EXPECT_EQ(m_ack.table_status, 0);
    EXPECT_EQ(m_ack.last_seq, last);
    EXPECT_EQ(m_ack.image_version, m_rig->tables.activeVersion());
    EXPECT_EQ(m_ack.bytes_received, m_rig->tables.bytesReceived());
    EXPECT_STREQ(m_ack.reason, "ok");
    EXPECT_EQ(m_rig->handler.accepted(), acc);
    EXPECT_EQ(m_rig->handler.rejected(), rej);
    EXPECT_EQ(m_rig->events.size(), evs);
  }

  /// Accepts MODE `m` with `seq` and runs the tick that applies it.
  void enterMode(std::uint32_t seq, exec::Mode m) {
    expectAccepted(command(seq, TcKind::kMode, static_cast<std::uint32_t>(m)));
    tick();
    ASSERT_EQ(m_rig->ex.mode(), m);
  }

  std::unique_ptr<TelecommandRig> m_rig;
  syncarm_msg_Telecommand m_tc{};
  syncarm_msg_TelecommandAck m_ack{};
};

}  // namespace syncarm::io::test
