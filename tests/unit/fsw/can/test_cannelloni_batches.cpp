// What real cannelloni peers send (issue 15): packets batched up to the MTU or
// the UDP maximum, CAN FD frames among classic ones, broken tails. Checked
// against an encoder written from the format document (spec_encoder.hpp),
// through the codec and through UdpCanPort on loopback.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <random>
#include <vector>

#include "fsw/can/cannelloni_codec.hpp"
#include "fsw/can/udp_port.hpp"
#include "spec_encoder.hpp"

namespace can = syncarm::can;
namespace cn = syncarm::can::cannelloni;
using can::test::SpecFrame;
using can::test::specPacket;

namespace {

constexpr std::size_t kUdpPayloadAtMtu1500 = 1500 - 20 - 8;  // IPv4 and UDP headers
constexpr std::size_t kUdpMaxPayload = 65535 - 20 - 8;

SpecFrame classic(std::uint32_t id, std::vector<std::uint8_t> d) {
  return {id, false, 0, 0, d};
}
SpecFrame fdFrame(std::uint32_t id, std::size_t len, std::uint8_t flags) {
  std::vector<std::uint8_t> d(len);
  for (std::size_t i = 0; i < len; ++i) d[i] = static_cast<std::uint8_t>(0xA0 + i);
  return {id, true, flags, 0, d};
}
can::CanFrame toFrame(const SpecFrame& s) {
  can::CanFrame f{};
  f.id = s.id;
  f.dlc = (s.id & can::kRtrFlag) != 0 ? s.rtrDlc : static_cast<std::uint8_t>(s.data.size());
  for (std::size_t i = 0; i < s.data.size() && (s.id & can::kRtrFlag) == 0; ++i)
    f.data[i] = s.data[i];
  return f;
}
/// `n` one-byte frames, ids cycling through the 11-bit range.
std::vector<SpecFrame> oneByteFrames(std::size_t n) {
  std::vector<SpecFrame> v;
  for (std::size_t i = 0; i < n; ++i)
    v.push_back(classic(static_cast<std::uint32_t>(i % 0x800), {static_cast<std::uint8_t>(i)}));
  return v;
}
/// Decodes `pkt` with the codec; the classic frames, or fails the test.
std::vector<can::CanFrame> decodeAll(const std::vector<std::uint8_t>& pkt, cn::PacketInfo& info) {
  std::vector<can::CanFrame> out(cn::kMaxFramesPerDatagram);
  std::size_t count = 0;
  EXPECT_EQ(cn::decode(pkt, out, count, info), can::Status::kOk);
  out.resize(count);
  return out;
}
std::vector<can::CanFrame> classicOf(const std::vector<SpecFrame>& v) {
  std::vector<can::CanFrame> out;
  for (const SpecFrame& s : v)
    if (!s.fd) out.push_back(toFrame(s));
  return out;
}

}  // namespace

TEST(CannelloniBatches, AFullMtuOf244OneByteFramesDecodesWhole) {
  const std::vector<SpecFrame> frames = oneByteFrames(244);
  const std::vector<std::uint8_t> pkt = specPacket(frames, 9);
  // 244 is what fits a 1500-byte MTU (5 + 244 x 6 = 1469 bytes; a 245th does not).
  EXPECT_LE(pkt.size(), kUdpPayloadAtMtu1500);
  EXPECT_GT(pkt.size() + 6, kUdpPayloadAtMtu1500);
  cn::PacketInfo info;
  EXPECT_EQ(decodeAll(pkt, info), classicOf(frames));
  EXPECT_EQ(info.frames, 244u);
  EXPECT_EQ(info.seq, 9);
}

TEST(CannelloniBatches, TheLargestDatagramsDecodeWhole) {
  EXPECT_EQ(cn::kMaxDatagram, kUdpMaxPayload);
  // 13,100 empty frames (5 bytes each) and 5,038 eight-byte frames fill 65,507 bytes.
  std::vector<SpecFrame> empty(13100, classic(0x123, {}));
  std::vector<SpecFrame> full;
  for (std::size_t i = 0; i < 5038; ++i)
    full.push_back(classic(0x181 + i % 7, {1, 2, 3, 4, 5, 6, 7, static_cast<std::uint8_t>(i)}));
  for (const auto& frames : {empty, full}) {
    const std::vector<std::uint8_t> pkt = specPacket(frames, 0);
    EXPECT_LE(pkt.size(), kUdpMaxPayload);
    EXPECT_GT(pkt.size() + 5 + frames[0].data.size(), kUdpMaxPayload)
        << "one frame more would not fit";
    cn::PacketInfo info;
    EXPECT_EQ(decodeAll(pkt, info), classicOf(frames)) << frames.size();
  }
  EXPECT_EQ(cn::kMaxFramesPerDatagram, 13100u);
}

TEST(CannelloniBatches, EncodeAndDecodeAgreeWithTheSpecEncoder) {
  std::mt19937 rng(15);  // fixed seed: the same packets every run
  constexpr std::uint32_t kFlags[] = {0, can::kEffFlag, can::kRtrFlag, can::kErrFlag};
  for (int p = 0; p < 500; ++p) {
    std::vector<SpecFrame> frames(rng() % 300);
    for (SpecFrame& s : frames) {
      s.id = kFlags[rng() % 4] | (rng() & can::kEffMask);
      if ((s.id & can::kRtrFlag) != 0) {
        s.rtrDlc = static_cast<std::uint8_t>(rng() % 9);
      } else {
        s.data.resize(rng() % 9);
        for (auto& b : s.data) b = static_cast<std::uint8_t>(rng());
      }
    }
    const auto seq = static_cast<std::uint8_t>(p);
    const std::vector<std::uint8_t> want = specPacket(frames, seq);
    const std::vector<can::CanFrame> classicFrames = classicOf(frames);
    std::vector<std::uint8_t> buf(want.size() + 16);
    std::size_t n = 0;
    ASSERT_EQ(cn::encode(classicFrames, seq, buf, n), can::Status::kOk);
    buf.resize(n);
    EXPECT_EQ(buf, want) << "packet " << p;
    cn::PacketInfo info;
    EXPECT_EQ(decodeAll(want, info), classicFrames) << "packet " << p;
    EXPECT_EQ(info.seq, seq);
  }
}

TEST(CannelloniBatches, FdFramesAreSkippedOneByOneAndTheirNeighboursKept) {
  const std::vector<SpecFrame> frames = {
      classic(0x181, {1, 2, 3, 4, 5, 6, 7, 8}),
      fdFrame(0x100, 64, 0x01),  // BRS
      classic(0x701, {5}),
      fdFrame(0x101, 0, 0),
      fdFrame(0x102, 12, 0x03),
      classic(0x080, {}),
      fdFrame(can::kEffFlag | 0x1234567, 8, 0),
      classic(can::kRtrFlag | 0x702, {}),
  };
  const std::vector<std::uint8_t> pkt = specPacket(frames, 3);
  cn::PacketInfo info;
  EXPECT_EQ(decodeAll(pkt, info), classicOf(frames));
  EXPECT_EQ(info.frames, frames.size());
  EXPECT_EQ(info.fdFrames, 4u);
  // Frame by frame: kUnsupported exactly where the FD frames are.
  std::size_t pos = cn::kHeaderSize;
  for (const SpecFrame& s : frames) {
    can::CanFrame f{};
    if (s.fd) {
      EXPECT_EQ(cn::readFrame(pkt, pos, f), can::Status::kUnsupported);
      EXPECT_EQ(f, can::CanFrame{});
    } else {
      EXPECT_EQ(cn::readFrame(pkt, pos, f), can::Status::kOk);
      EXPECT_EQ(f, toFrame(s));
    }
  }
  EXPECT_EQ(pos, pkt.size());
}

TEST(CannelloniBatches, AMalformedTailRefusesTheWholePacket) {
  std::vector<SpecFrame> frames = oneByteFrames(243);
  frames.push_back(fdFrame(0x222, 16, 0));
  const std::vector<std::uint8_t> good = specPacket(frames, 0);
  std::vector<std::vector<std::uint8_t>> bad;
  bad.emplace_back(good.begin(), good.end() - 1);   // last data byte missing
  bad.emplace_back(good.begin(), good.end() - 17);  // FD flags and data missing
  bad.push_back(good);
  bad.back().push_back(0);  // a byte after the last frame
  bad.push_back(good);
  bad.back()[4] = static_cast<std::uint8_t>(bad.back()[4] + 1);  // count one too many
  bad.push_back(good);
  bad.back()[good.size() - 18] = 0x80 | 65;  // FD length 65
  bad.push_back(specPacket(oneByteFrames(10), 0));
  bad.back()[bad.back().size() - 2] = 9;  // classic length 9
  for (std::size_t i = 0; i < bad.size(); ++i) {
    cn::PacketInfo info;
    info.frames = 7;
    EXPECT_EQ(cn::check(bad[i], info), can::Status::kMalformed) << i;
    EXPECT_EQ(info.frames, 0u) << i;
    std::vector<can::CanFrame> out(300);
    std::size_t count = 5;
    EXPECT_EQ(cn::decode(bad[i], out, count, info), can::Status::kMalformed) << i;
    EXPECT_EQ(count, 0u) << i;
  }
  cn::PacketInfo info;
  EXPECT_EQ(decodeAll(good, info).size(), 243u);
}

// ---- the same through UdpCanPort, as real datagrams on loopback ----

namespace {
void sendDatagram(std::uint16_t port, const std::vector<std::uint8_t>& bytes) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  ASSERT_EQ(::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr), 1);
  ASSERT_EQ(
      ::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
      static_cast<ssize_t>(bytes.size()));
  ::close(fd);
}
struct Receiver {
  can::UdpCanPort port;
  Receiver() { EXPECT_EQ(port.open("127.0.0.1", 0, 9), can::Status::kOk); }
  /// Receives until a timeout: the statuses and the data frames, in order.
  void drain(std::vector<can::Status>& st, std::vector<can::CanFrame>& got) {
    for (;;) {
      can::CanFrame f{};
      const can::Status s = port.receive(f, st.empty() ? 1000000 : 0);
      if (s == can::Status::kTimeout) return;
      st.push_back(s);
      if (s == can::Status::kOk) got.push_back(f);
    }
  }
};
}  // namespace

TEST(UdpCanPortBatches, ADatagramOf13100FramesArrivesWhole) {
  Receiver r;
  std::vector<SpecFrame> frames;
  for (std::size_t i = 0; i < 13100; ++i)
    frames.push_back(classic(static_cast<std::uint32_t>(i % 0x800), {}));
  sendDatagram(r.port.localPort(), specPacket(frames, 1));
  std::vector<can::Status> st;
  std::vector<can::CanFrame> got;
  r.drain(st, got);
  EXPECT_EQ(got, classicOf(frames));
  EXPECT_EQ(r.port.stats().rxFrames, 13100u);
  EXPECT_EQ(r.port.stats().malformed, 0u);
}

TEST(UdpCanPortBatches, FdFramesAreReportedOneByOneBetweenTheirNeighbours) {
  Receiver r;
  std::vector<SpecFrame> frames = oneByteFrames(240);
  frames.insert(frames.begin() + 10, fdFrame(0x300, 64, 1));
  frames.insert(frames.begin() + 100, fdFrame(0x301, 8, 0));
  frames.push_back(fdFrame(0x302, 20, 2));
  sendDatagram(r.port.localPort(), specPacket(frames, 2));
  std::vector<can::Status> st;
  std::vector<can::CanFrame> got;
  r.drain(st, got);
  ASSERT_EQ(st.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    EXPECT_EQ(st[i], frames[i].fd ? can::Status::kUnsupported : can::Status::kOk) << i;
  EXPECT_EQ(got, classicOf(frames));
  EXPECT_EQ(r.port.stats().unsupported, 3u);
  EXPECT_EQ(r.port.stats().rxFrames, 240u);
}

TEST(UdpCanPortBatches, AMalformedTailDropsThatDatagramOnlyAndIsCounted) {
  Receiver r;
  std::vector<std::uint8_t> broken = specPacket(oneByteFrames(244), 0);
  broken.pop_back();
  sendDatagram(r.port.localPort(), broken);
  const std::vector<SpecFrame> next = oneByteFrames(244);
  sendDatagram(r.port.localPort(), specPacket(next, 1));
  std::vector<can::Status> st;
  std::vector<can::CanFrame> got;
  r.drain(st, got);
  ASSERT_FALSE(st.empty());
  EXPECT_EQ(st.front(), can::Status::kMalformed);
  EXPECT_EQ(st.size(), 245u);
  EXPECT_EQ(got, classicOf(next));
  EXPECT_EQ(r.port.stats().malformed, 1u);
}
