// cannelloni v2 codec against byte strings written by hand from the format
// document (github mguentner/cannelloni doc/udp_format.md).
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "fsw/can/cannelloni_codec.hpp"

namespace can = syncarm::can;
namespace cn = syncarm::can::cannelloni;

namespace {
can::CanFrame make(std::uint32_t id, std::vector<std::uint8_t> d) {
  can::CanFrame f{};
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) f.data[i] = d[i];
  return f;
}
}  // namespace

TEST(Cannelloni, EncodesOneFrameAsTheDocumentSays) {
  const can::CanFrame f = make(0x181, {0x00, 0x00, 0x40, 0x00, 0xFF, 0xFF, 0xFF, 0xFF});
  std::array<std::uint8_t, 64> buf{};
  std::size_t n = 0;
  ASSERT_EQ(cn::encode(std::span(&f, 1), 7, buf, n), can::Status::kOk);
  const std::vector<std::uint8_t> want = {
      2,    0,    7,    0x00, 0x01,  // version, DATA, seq, count 1
      0x00, 0x00, 0x01, 0x81, 8,     // can_id BE, len
      0x00, 0x00, 0x40, 0x00, 0xFF, 0xFF, 0xFF, 0xFF};
  EXPECT_EQ(std::vector<std::uint8_t>(buf.begin(), buf.begin() + static_cast<long>(n)), want);
}

TEST(Cannelloni, ExtendedAndErrorFlagsTravelInTheId) {
  const can::CanFrame f = make(can::kEffFlag | 0x12345678u, {0xAA});
  std::array<std::uint8_t, 64> buf{};
  std::size_t n = 0;
  ASSERT_EQ(cn::encode(std::span(&f, 1), 0, buf, n), can::Status::kOk);
  EXPECT_EQ(buf[5], 0x92);  // 0x80000000 | 0x12345678, big-endian
  EXPECT_EQ(buf[6], 0x34);
  EXPECT_EQ(buf[8], 0x78);
}

TEST(Cannelloni, RemoteFramesCarryNoDataBytes) {
  can::CanFrame f = make(can::kRtrFlag | 0x701, {});
  f.dlc = 1;
  std::array<std::uint8_t, 64> buf{};
  std::size_t n = 0;
  ASSERT_EQ(cn::encode(std::span(&f, 1), 0, buf, n), can::Status::kOk);
  EXPECT_EQ(n, 5u + 5u);
  std::array<can::CanFrame, 4> out{};
  std::size_t count = 0;
  cn::PacketInfo info;
  ASSERT_EQ(cn::decode(std::span(buf.data(), n), out, count, info), can::Status::kOk);
  ASSERT_EQ(count, 1u);
  EXPECT_EQ(out[0], f);
}

TEST(Cannelloni, DecodesABatchedPacket) {
  // Three frames as cannelloni batches them: SYNC (dlc 1), heartbeat, empty frame.
  const std::vector<std::uint8_t> pkt = {2, 0, 200,  0,    3, 0,    0, 0, 0x80, 1,    0x05,
                                         0, 0, 0x07, 0x03, 1, 0x7F, 0, 0, 0x01, 0x23, 0};
  std::array<can::CanFrame, 8> out{};
  std::size_t count = 0;
  cn::PacketInfo info;
  ASSERT_EQ(cn::decode(pkt, out, count, info), can::Status::kOk);
  ASSERT_EQ(count, 3u);
  EXPECT_EQ(info.seq, 200);
  EXPECT_EQ(out[0], make(0x080, {0x05}));
  EXPECT_EQ(out[1], make(0x703, {0x7F}));
  EXPECT_EQ(out[2], make(0x123, {}));
}

TEST(Cannelloni, RoundTripsEveryDlc) {
  std::vector<can::CanFrame> frames;
  for (std::uint8_t d = 0; d <= 8; ++d) {
    std::vector<std::uint8_t> data(d);
    for (std::uint8_t i = 0; i < d; ++i) data[i] = static_cast<std::uint8_t>(17 * i + d);
    frames.push_back(make(0x100u + d, data));
  }
  std::array<std::uint8_t, 256> buf{};
  std::size_t n = 0;
  ASSERT_EQ(cn::encode(frames, 1, buf, n), can::Status::kOk);
  std::array<can::CanFrame, 16> out{};
  std::size_t count = 0;
  cn::PacketInfo info;
  ASSERT_EQ(cn::decode(std::span(buf.data(), n), out, count, info), can::Status::kOk);
  ASSERT_EQ(count, frames.size());
  for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(out[i], frames[i]);
}

TEST(Cannelloni, RefusesMalformedPackets) {
  std::array<can::CanFrame, 2> out{};
  std::size_t count = 9;
  cn::PacketInfo info;
  const std::vector<std::vector<std::uint8_t>> bad = {
      {},                                                            // empty
      {2, 0, 0, 0},                                                  // short header
      {1, 0, 0, 0, 0},                                               // version 1
      {2, 1, 0, 0, 0},                                               // ACK op code
      {2, 0, 0, 0, 1, 0, 0, 1},                                      // truncated frame header
      {2, 0, 0, 0, 1, 0, 0, 1, 0x81, 4, 1, 2},                       // truncated data
      {2, 0, 0, 0, 1, 0, 0, 1, 0x81, 9, 1, 2, 3, 4, 5, 6, 7, 8, 9},  // dlc 9
      {2, 0, 0, 0, 1, 0, 0, 1, 0x81, 0x81, 0},                       // CAN FD, data missing
      {2, 0, 0, 0, 1, 0, 0, 1, 0x81, 0xC1},                          // CAN FD len 65
      {2, 0, 0, 0, 0, 0xEE},                                         // trailing byte
  };
  for (const auto& p : bad) {
    EXPECT_EQ(cn::decode(p, out, count, info), can::Status::kMalformed) << p.size();
    EXPECT_EQ(count, 0u);
  }
  const std::vector<std::uint8_t> three = {2, 0, 0, 0, 3, 0, 0, 0, 1, 0,
                                           0, 0, 0, 2, 0, 0, 0, 0, 3, 0};
  EXPECT_EQ(cn::decode(three, out, count, info), can::Status::kFull);
  EXPECT_EQ(count, 0u);
}

TEST(Cannelloni, EncodeChecksArguments) {
  can::CanFrame f = make(0x1, {});
  f.dlc = 9;
  std::array<std::uint8_t, 64> buf{};
  std::size_t n = 1;
  EXPECT_EQ(cn::encode(std::span(&f, 1), 0, buf, n), can::Status::kBadArgument);
  EXPECT_EQ(n, 0u);
  f.dlc = 8;
  std::array<std::uint8_t, 12> small{};
  EXPECT_EQ(cn::encode(std::span(&f, 1), 0, small, n), can::Status::kFull);
}
