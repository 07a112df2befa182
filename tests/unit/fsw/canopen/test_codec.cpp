// CANopen-subset codec against hand-computed frames (CiA 301 little-endian
// payloads, docs/icd/can.md scalings).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fsw/canopen/codec.hpp"

namespace can = syncarm::can;
using namespace syncarm::canopen;

namespace {
can::CanFrame bytes(std::uint32_t id, std::initializer_list<std::uint8_t> d) {
  can::CanFrame f{};
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(d.size());
  std::size_t i = 0;
  for (std::uint8_t b : d) f.data[i++] = b;
  return f;
}
}  // namespace

TEST(CanopenCodec, NmtAndSyncFrames) {
  EXPECT_EQ(encodeNmt({NmtCommand::kStart, 0}), bytes(0x000, {0x01, 0x00}));
  EXPECT_EQ(encodeNmt({NmtCommand::kResetNode, 5}), bytes(0x000, {0x81, 0x05}));
  EXPECT_EQ(encodeSync({syncCounter(0)}), bytes(0x080, {0x01}));
  EXPECT_EQ(syncCounter(239), 240);
  EXPECT_EQ(syncCounter(240), 1);
  NmtMsg m{};
  EXPECT_EQ(decodeNmt(bytes(0x000, {0x02, 0x07}), m), CodecStatus::kOk);
  EXPECT_EQ(m.command, NmtCommand::kStop);
  EXPECT_EQ(m.node, 7);
  EXPECT_EQ(decodeNmt(bytes(0x000, {0x03, 0x07}), m), CodecStatus::kBadValue);
  EXPECT_EQ(decodeNmt(bytes(0x000, {0x01}), m), CodecStatus::kWrongDlc);
  SyncMsg s{};
  EXPECT_EQ(decodeSync(bytes(0x080, {0}), s), CodecStatus::kBadValue);
  EXPECT_EQ(decodeSync(bytes(0x080, {241}), s), CodecStatus::kBadValue);
  EXPECT_EQ(decodeSync(bytes(0x080, {}), s), CodecStatus::kWrongDlc);
}

TEST(CanopenCodec, Tpdo1ScalingIsTwoToTheTwentyFourPerRevolution) {
  // 0x00400000 = 2^22 increments = a quarter turn = pi/2 rad.
  std::uint8_t node = 0;
  Tpdo1 t{};
  ASSERT_EQ(decodeTpdo1(bytes(0x183, {0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0xC0, 0xFF}), node, t),
            CodecStatus::kOk);
  EXPECT_EQ(node, 3);
  EXPECT_EQ(t.position, 1 << 22);
  EXPECT_EQ(t.velocity, -(1 << 22));
  EXPECT_DOUBLE_EQ(fromCounts(t.position, kPositionCountsPerRad), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(fromCounts(t.velocity, kVelocityCountsPerRadPerSec), -std::numbers::pi / 2);
  EXPECT_EQ(encodeTpdo1(3, t), bytes(0x183, {0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0xC0, 0xFF}));
}

TEST(CanopenCodec, Rpdo1TorqueInMicroNewtonMetres) {
  // 100 N m = 100 000 000 uN m = 0x05F5E100; control word 0x000F.
  std::int32_t c = 0;
  ASSERT_EQ(toCounts(100.0, kTorqueCountsPerNm, c), CodecStatus::kOk);
  EXPECT_EQ(encodeRpdo1(7, {c, kCwEnable}), bytes(0x207, {0x00, 0xE1, 0xF5, 0x05, 0x0F, 0x00}));
  std::uint8_t node = 0;
  Rpdo1 r{};
  ASSERT_EQ(decodeRpdo1(bytes(0x201, {0x00, 0x1F, 0x0A, 0xFA, 0x06, 0x00}), node, r),
            CodecStatus::kOk);
  EXPECT_EQ(r.torque, -100000000);
  EXPECT_EQ(r.controlWord, 0x0006);
  EXPECT_EQ(decodeRpdo1(bytes(0x201, {0, 0, 0, 0, 0, 0, 0, 0}), node, r), CodecStatus::kWrongDlc);
}

TEST(CanopenCodec, HeartbeatAndEmcy) {
  EXPECT_EQ(encodeHeartbeat(5, {NmtState::kOperational}), bytes(0x705, {0x05}));
  std::uint8_t node = 0;
  HeartbeatMsg hb{};
  EXPECT_EQ(decodeHeartbeat(bytes(0x702, {0x7F}), node, hb), CodecStatus::kOk);
  EXPECT_EQ(hb.state, NmtState::kPreOperational);
  EXPECT_EQ(decodeHeartbeat(bytes(0x702, {0x33}), node, hb), CodecStatus::kBadValue);
  EXPECT_EQ(encodeEmcy(6, {kEmcyExcessTorque, 0x81, 150000000}),
            bytes(0x086, {0x11, 0x83, 0x81, 0x80, 0xD1, 0xF0, 0x08, 0x00}));
  EmcyMsg e{};
  ASSERT_EQ(decodeEmcy(bytes(0x086, {0x11, 0x83, 0x81, 0x80, 0xD1, 0xF0, 0x08, 0x00}), node, e),
            CodecStatus::kOk);
  EXPECT_EQ(node, 6);
  EXPECT_EQ(e.code, 0x8311);
  EXPECT_EQ(e.detail, 150000000);
}

TEST(CanopenCodec, ClassifiesOnlyTheSubset) {
  EXPECT_EQ(classify(bytes(0x080, {1})).kind, MessageKind::kSync);
  EXPECT_EQ(classify(bytes(0x081, {})).kind, MessageKind::kEmcy);
  EXPECT_EQ(classify(bytes(0x187, {})).node, 7);
  EXPECT_EQ(classify(bytes(0x188, {})).kind, MessageKind::kUnknown);  // node 8: not on this bus
  EXPECT_EQ(classify(bytes(0x180, {})).kind, MessageKind::kUnknown);  // node 0
  EXPECT_EQ(classify(bytes(0x123, {})).kind, MessageKind::kUnknown);
  EXPECT_EQ(classify(bytes(0x581, {})).kind, MessageKind::kUnknown);  // SDO: not in the subset
  EXPECT_EQ(classify(bytes(can::kEffFlag | 0x181, {})).kind, MessageKind::kUnknown);
  EXPECT_EQ(classify(bytes(can::kRtrFlag | 0x701, {})).kind, MessageKind::kUnknown);
  EXPECT_EQ(classify(bytes(0x1181, {})).kind, MessageKind::kUnknown);  // junk above bit 10
  std::uint8_t node = 0;
  Tpdo1 t{};
  EXPECT_EQ(decodeTpdo1(bytes(0x201, {0, 0, 0, 0, 0, 0}), node, t), CodecStatus::kWrongId);
}

TEST(CanopenCodec, CountsRoundToNearestAndSaturate) {
  std::int32_t c = 0;
  EXPECT_EQ(toCounts(2.4e-6, 1e6, c), CodecStatus::kOk);
  EXPECT_EQ(c, 2);
  EXPECT_EQ(toCounts(-2.6e-6, 1e6, c), CodecStatus::kOk);
  EXPECT_EQ(c, -3);
  EXPECT_EQ(toCounts(1e4, 1e6, c), CodecStatus::kOutOfRange);
  EXPECT_EQ(c, 2147483647);
  EXPECT_EQ(toCounts(-1e4, 1e6, c), CodecStatus::kOutOfRange);
  EXPECT_EQ(c, -2147483647 - 1);
  EXPECT_EQ(toCounts(std::nan(""), 1e6, c), CodecStatus::kOutOfRange);
  EXPECT_EQ(c, 0);
  // Quantization of the position scaling: the round trip error is at most half a count.
  for (double q : {0.1, -1.234567, 4.97, 100.0}) {
    ASSERT_EQ(toCounts(q, kPositionCountsPerRad, c), CodecStatus::kOk);
    EXPECT_LE(std::abs(fromCounts(c, kPositionCountsPerRad) - q),
              0.5 / kPositionCountsPerRad + 1e-15);
  }
}
