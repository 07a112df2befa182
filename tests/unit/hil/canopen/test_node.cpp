// One joint drive: NMT state machine, RPDO latched at the next SYNC, heartbeat
// every 10 SYNCs, torque limit refused with EMCY, control-word gating.
#include <gtest/gtest.h>

#include "hil/canopen/node.hpp"

namespace can = syncarm::can;
using namespace syncarm::hil::canopen;

namespace {
can::CanFrame rpdo(std::uint8_t node, double tau, std::uint16_t cw) {
  std::int32_t c = 0;
  (void)toCounts(tau, kTorqueCountsPerNm, c);
  return encodeRpdo1(node, {c, cw});
}
struct Booted {
  Node n{2, 100.0};
  NodeOutputs out;
  Booted() {
    n.boot(out);
    out.count = 0;
    EXPECT_EQ(n.handle(encodeNmt({NmtCommand::kStart, 0}), out), NodeEvent::kNone);
  }
};
}  // namespace

TEST(CanopenNode, BootsToPreOperationalWithABootUpMessage) {
  Node n(4, 100.0);
  NodeOutputs out;
  n.boot(out);
  ASSERT_EQ(out.count, 1u);
  EXPECT_EQ(out.frames[0].cobId(), 0x704u);
  EXPECT_EQ(out.frames[0].data[0], 0x00);
  EXPECT_EQ(n.state(), NmtState::kPreOperational);
  // No PDOs in PRE-OPERATIONAL: a SYNC is not acted on, an RPDO is not taken.
  out.count = 0;
  EXPECT_EQ(n.handle(encodeSync({1}), out), NodeEvent::kNone);
  EXPECT_EQ(n.handle(rpdo(4, 5.0, kCwEnable), out), NodeEvent::kNone);
  EXPECT_EQ(n.counters().rpdos, 0u);
}

TEST(CanopenNode, NmtCommandsAddressedToItOrToAll) {
  Node n(4, 100.0);
  NodeOutputs out;
  n.boot(out);
  (void)n.handle(encodeNmt({NmtCommand::kStart, 3}), out);
  EXPECT_EQ(n.state(), NmtState::kPreOperational);
  (void)n.handle(encodeNmt({NmtCommand::kStart, 4}), out);
  EXPECT_EQ(n.state(), NmtState::kOperational);
  (void)n.handle(encodeNmt({NmtCommand::kStop, 0}), out);
  EXPECT_EQ(n.state(), NmtState::kStopped);
  (void)n.handle(encodeNmt({NmtCommand::kEnterPreOperational, 0}), out);
  EXPECT_EQ(n.state(), NmtState::kPreOperational);
  out.count = 0;
  (void)n.handle(encodeNmt({NmtCommand::kResetNode, 4}), out);
  ASSERT_EQ(out.count, 1u);  // boot-up again
  EXPECT_EQ(out.frames[0].data[0], 0x00);
}

TEST(CanopenNode, TorqueIsAppliedAtTheNextSyncNotBefore) {
  Booted b;
  (void)b.n.handle(rpdo(2, 12.5, kCwEnable), b.out);
  EXPECT_DOUBLE_EQ(b.n.appliedTorque(), 0.0);
  ASSERT_EQ(b.n.handle(encodeSync({1}), b.out), NodeEvent::kSync);
  EXPECT_DOUBLE_EQ(b.n.latch(), 12.5);
  (void)b.n.handle(rpdo(2, -3.0, kCwEnable), b.out);
  EXPECT_DOUBLE_EQ(b.n.appliedTorque(), 12.5);  // still the old command until SYNC
  EXPECT_EQ(b.n.handle(encodeSync({2}), b.out), NodeEvent::kSync);
  EXPECT_DOUBLE_EQ(b.n.latch(), -3.0);
  // Another node's RPDO is not ours.
  (void)b.n.handle(rpdo(3, 50.0, kCwEnable), b.out);
  EXPECT_DOUBLE_EQ(b.n.latch(), -3.0);
}

TEST(CanopenNode, ControlWordGatesTheTorque) {
  Booted b;
  (void)b.n.handle(rpdo(2, 7.0, kCwDisable), b.out);
  EXPECT_DOUBLE_EQ(b.n.latch(), 0.0);
  (void)b.n.handle(rpdo(2, 7.0, kCwEnable & ~kCwQuickStop), b.out);  // quick stop active
  EXPECT_DOUBLE_EQ(b.n.latch(), 0.0);
  (void)b.n.handle(rpdo(2, 7.0, kCwEnable), b.out);
  EXPECT_DOUBLE_EQ(b.n.latch(), 7.0);
}

TEST(CanopenNode, RefusesTorqueBeyondItsLimitAndReportsByEmcy) {
  Booted b;
  b.out.count = 0;
  (void)b.n.handle(rpdo(2, 150.0, kCwEnable), b.out);
  ASSERT_EQ(b.out.count, 1u);
  EmcyMsg e{};
  std::uint8_t node = 0;
  ASSERT_EQ(decodeEmcy(b.out.frames[0], node, e), CodecStatus::kOk);
  EXPECT_EQ(node, 2);
  EXPECT_EQ(e.code, kEmcyExcessTorque);
  EXPECT_EQ(e.detail, 150000000);
  EXPECT_DOUBLE_EQ(b.n.latch(), 0.0);
  // Repeated refusals do not flood the bus with EMCY.
  b.out.count = 0;
  (void)b.n.handle(rpdo(2, -101.0, kCwEnable), b.out);
  EXPECT_EQ(b.out.count, 0u);
  EXPECT_EQ(b.n.counters().refused, 2u);
  // A command within the limit is taken again and the error is reset.
  (void)b.n.handle(rpdo(2, 100.0, kCwEnable), b.out);
  ASSERT_EQ(b.out.count, 1u);
  ASSERT_EQ(decodeEmcy(b.out.frames[0], node, e), CodecStatus::kOk);
  EXPECT_EQ(e.code, kEmcyNoError);
  EXPECT_DOUBLE_EQ(b.n.latch(), 100.0);
}

TEST(CanopenNode, HeartbeatEveryTenSyncsAndTpdoOnlyWhenOperational) {
  Booted b;
  std::size_t heartbeats = 0;
  for (int k = 0; k < 30; ++k) {
    b.out.count = 0;
    (void)b.n.handle(encodeSync({syncCounter(static_cast<std::uint64_t>(k))}), b.out);
    for (std::size_t i = 0; i < b.out.count; ++i) {
      if (b.out.frames[i].cobId() == 0x702u) {
        ++heartbeats;
        EXPECT_EQ(b.out.frames[i].data[0], 0x05);
      }
    }
  }
  EXPECT_EQ(heartbeats, 3u);
  b.out.count = 0;
  b.n.sample(1.0, -0.5, b.out);
  ASSERT_EQ(b.out.count, 1u);
  EXPECT_EQ(b.out.frames[0].cobId(), 0x182u);
  (void)b.n.handle(encodeNmt({NmtCommand::kStop, 2}), b.out);
  b.out.count = 0;
  b.n.sample(1.0, -0.5, b.out);
  EXPECT_EQ(b.out.count, 0u);
}

TEST(CanopenNode, IgnoresMalformedFramesAddressedToIt) {
  Booted b;
  can::CanFrame f = rpdo(2, 1.0, kCwEnable);
  f.dlc = 4;
  EXPECT_EQ(b.n.handle(f, b.out), NodeEvent::kIgnored);
  EXPECT_EQ(b.n.handle(can::CanFrame{0x080, 0, {}}, b.out), NodeEvent::kIgnored);
  EXPECT_EQ(b.n.counters().ignored, 2u);
}
