// CAN-over-UDP on loopback: two ports, filters, tunneled error frames,
// malformed datagrams counted, batched packets from a cannelloni-like peer.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <thread>
#include <vector>

#include "fsw/can/udp_port.hpp"

namespace can = syncarm::can;

namespace {
struct Pair {
  can::UdpCanPort a, b;
  Pair() {
    EXPECT_EQ(a.open("127.0.0.1", 0, 0), can::Status::kOk);
    EXPECT_EQ(b.open("127.0.0.1", 0, a.localPort()), can::Status::kOk);
    EXPECT_EQ(a.setRemotePort(b.localPort()), can::Status::kOk);
  }
};
can::CanFrame frame(std::uint32_t id, std::uint8_t dlc, std::uint8_t fill) {
  can::CanFrame f{};
  f.id = id;
  f.dlc = dlc;
  for (std::uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<std::uint8_t>(fill + i);
  return f;
}
void sendRaw(std::uint16_t port, const std::vector<std::uint8_t>& bytes) {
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
}  // namespace

TEST(UdpCanPort, CarriesFramesBothWays) {
  Pair p;
  const can::CanFrame f = frame(0x201, 6, 10);
  ASSERT_EQ(p.a.send(f), can::Status::kOk);
  can::CanFrame got{};
  ASSERT_EQ(p.b.receive(got, 1000000), can::Status::kOk);
  EXPECT_EQ(got, f);
  const can::CanFrame g = frame(can::kEffFlag | 0x1ABCDEFu, 8, 0xF0);
  ASSERT_EQ(p.b.send(g), can::Status::kOk);
  ASSERT_EQ(p.a.receive(got, 1000000), can::Status::kOk);
  EXPECT_EQ(got, g);
  EXPECT_EQ(p.a.stats().rxFrames, 1u);
  EXPECT_EQ(p.b.stats().txFrames, 1u);
}

TEST(UdpCanPort, TimesOutWhenNothingArrives) {
  Pair p;
  can::CanFrame got{};
  EXPECT_EQ(p.b.receive(got, 0), can::Status::kTimeout);
  EXPECT_EQ(p.b.receive(got, 2000), can::Status::kTimeout);
}

TEST(UdpCanPort, RxSpinIsCheckedAndASpinningReceiveGetsWhatArrives) {
  Pair p;
  EXPECT_EQ(p.b.setRxSpin(-1), can::Status::kBadArgument);
  EXPECT_EQ(p.b.setRxSpin(can::UdpCanPort::kMaxRxSpinUs + 1), can::Status::kBadArgument);
  ASSERT_EQ(p.b.setRxSpin(can::UdpCanPort::kMaxRxSpinUs), can::Status::kOk);
  can::CanFrame got{};
  EXPECT_EQ(p.b.receive(got, 0), can::Status::kTimeout);     // a poll: no spin
  EXPECT_EQ(p.b.receive(got, 300), can::Status::kTimeout);   // budget above the timeout
  EXPECT_EQ(p.b.receive(got, 5000), can::Status::kTimeout);  // spin, then ppoll the rest
  // A frame sent while the receiver spins (or after, once it blocks) is received.
  const can::CanFrame f = frame(0x181, 8, 3);
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    EXPECT_EQ(p.a.send(f), can::Status::kOk);
  });
  const can::Status s = p.b.receive(got, 5'000'000);
  t.join();
  ASSERT_EQ(s, can::Status::kOk);
  EXPECT_EQ(got, f);
  EXPECT_EQ(p.b.stats().rxFrames, 1u);
}

TEST(UdpCanPort, FiltersLikeCanRawFilter) {
  Pair p;
  const std::array<can::CanFilter, 1> flt{{{0x200, 0x780}}};  // 0x200..0x27F
  ASSERT_EQ(p.b.setFilters(flt), can::Status::kOk);
  ASSERT_EQ(p.a.send(frame(0x181, 8, 0)), can::Status::kOk);
  ASSERT_EQ(p.a.send(frame(0x203, 6, 0)), can::Status::kOk);
  can::CanFrame got{};
  ASSERT_EQ(p.b.receive(got, 1000000), can::Status::kOk);
  EXPECT_EQ(got.cobId(), 0x203u);
  EXPECT_EQ(p.b.stats().rxFiltered, 1u);
}

TEST(UdpCanPort, TunneledBusOffErrorFrameIsSurfaced) {
  Pair p;
  can::CanFrame err{};
  err.id = can::kErrFlag | can::kErrBusOff;
  err.dlc = 8;
  ASSERT_EQ(p.a.send(err), can::Status::kOk);
  can::CanFrame got{};
  EXPECT_EQ(p.b.receive(got, 1000000), can::Status::kBusOff);
  EXPECT_EQ(p.b.busState(), can::BusState::kBusOff);
  can::CanFrame restarted{};
  restarted.id = can::kErrFlag | can::kErrRestarted;
  restarted.dlc = 8;
  ASSERT_EQ(p.a.send(restarted), can::Status::kOk);
  EXPECT_EQ(p.b.receive(got, 1000000), can::Status::kErrorFrame);
  EXPECT_EQ(p.b.busState(), can::BusState::kErrorActive);
  EXPECT_EQ(p.b.stats().errorFrames, 2u);
}

TEST(UdpCanPort, MalformedDatagramsAreCountedAndDropped) {
  Pair p;
  sendRaw(p.b.localPort(), {0xDE, 0xAD, 0xBE, 0xEF});
  sendRaw(p.b.localPort(), {2, 0, 0, 0, 1, 0, 0, 1, 0x81, 8, 1});  // truncated
  can::CanFrame got{};
  EXPECT_EQ(p.b.receive(got, 1000000), can::Status::kMalformed);
  EXPECT_EQ(p.b.receive(got, 1000000), can::Status::kMalformed);
  EXPECT_EQ(p.b.stats().malformed, 2u);
  ASSERT_EQ(p.a.send(frame(0x80, 1, 1)), can::Status::kOk);
  EXPECT_EQ(p.b.receive(got, 1000000), can::Status::kOk);  // the port keeps working
}

TEST(UdpCanPort, AcceptsBatchedPacketsInOrder) {
  Pair p;
  sendRaw(p.b.localPort(), {2, 0, 5, 0, 2, 0, 0, 0, 0x80, 1, 9, 0, 0, 0x07, 0x01, 1, 5});
  can::CanFrame got{};
  ASSERT_EQ(p.b.receive(got, 1000000), can::Status::kOk);
  EXPECT_EQ(got.cobId(), 0x080u);
  EXPECT_EQ(got.data[0], 9);
  ASSERT_EQ(p.b.receive(got, 1000000), can::Status::kOk);
  EXPECT_EQ(got.cobId(), 0x701u);
  EXPECT_EQ(got.data[0], 5);
}

TEST(UdpCanPort, ChecksArgumentsAndState) {
  can::UdpCanPort u;
  can::CanFrame f{};
  EXPECT_EQ(u.send(f), can::Status::kWrongState);
  EXPECT_EQ(u.receive(f, 0), can::Status::kWrongState);
  EXPECT_EQ(u.open("not an ip", 0, 0), can::Status::kBadArgument);
  ASSERT_EQ(u.open("127.0.0.1", 0, 1), can::Status::kOk);
  EXPECT_EQ(u.open("127.0.0.1", 0, 1), can::Status::kWrongState);
  f.dlc = 9;
  EXPECT_EQ(u.send(f), can::Status::kBadArgument);
  std::array<can::CanFilter, can::kMaxFilters + 1> many{};
  EXPECT_EQ(u.setFilters(many), can::Status::kBadArgument);
}

#include "fsw/can/socketcan_port.hpp"

// On a host whose kernel has no CAN (or no such interface) SocketCAN's open
// fails with a status and the errno, never an exception or a crash.
TEST(SocketCanPortOnHost, OpenOfAMissingInterfaceIsAnOsError) {
  can::SocketCanPort p;
  EXPECT_EQ(p.open("nocan9"), can::Status::kOsError);
  EXPECT_NE(p.stats().lastErrno, 0);
  can::CanFrame f{};
  EXPECT_EQ(p.send(f), can::Status::kWrongState);
  EXPECT_EQ(p.receive(f, 0), can::Status::kWrongState);
  EXPECT_EQ(p.setFilters({}), can::Status::kWrongState);
}

namespace {
/// A plain UDP socket on loopback: sees the datagrams exactly as sent.
struct RawPeer {
  int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  std::uint16_t port = 0;
  RawPeer() {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len), 0);
    port = ntohs(a.sin_port);
  }
  ~RawPeer() { ::close(fd); }
  /// Frame count of the next datagram (cannelloni header bytes 3-4), -1 if none.
  int nextDatagramFrames() {
    std::array<std::uint8_t, 2048> buf{};
    const ssize_t n = ::recv(fd, buf.data(), buf.size(), 0);
    if (n < 5) return -1;
    return (buf[3] << 8) | buf[4];
  }
};
}  // namespace

TEST(UdpCanPort, BatchingSendsTheQueueAsOneDatagramOnFlush) {
  RawPeer peer;
  can::UdpCanPort a;
  ASSERT_EQ(a.open("127.0.0.1", 0, peer.port), can::Status::kOk);
  ASSERT_EQ(a.setTxBatching(true), can::Status::kOk);
  for (std::uint8_t i = 0; i < 8; ++i) ASSERT_EQ(a.send(frame(0x201 + i, 6, i)), can::Status::kOk);
  EXPECT_EQ(peer.nextDatagramFrames(), -1) << "queued, not sent";
  ASSERT_EQ(a.flush(), can::Status::kOk);
  EXPECT_EQ(peer.nextDatagramFrames(), 8);
  EXPECT_EQ(a.flush(), can::Status::kOk);  // nothing queued: nothing sent
  EXPECT_EQ(peer.nextDatagramFrames(), -1);
  // A full queue goes out by itself; switching batching off sends the rest.
  for (std::uint32_t i = 0; i < can::kUdpTxBatch + 1; ++i)
    ASSERT_EQ(a.send(frame(0x80, 1, 0)), can::Status::kOk);
  EXPECT_EQ(peer.nextDatagramFrames(), static_cast<int>(can::kUdpTxBatch));
  ASSERT_EQ(a.setTxBatching(false), can::Status::kOk);
  EXPECT_EQ(peer.nextDatagramFrames(), 1);
  ASSERT_EQ(a.send(frame(0x80, 1, 0)), can::Status::kOk);  // unbatched: at once
  EXPECT_EQ(peer.nextDatagramFrames(), 1);
  EXPECT_EQ(a.stats().txFrames, 8u + can::kUdpTxBatch + 2);
}

TEST(UdpCanPort, BatchedFramesArriveInOrderAtAPort) {
  Pair p;
  ASSERT_EQ(p.a.setTxBatching(true), can::Status::kOk);
  for (std::uint8_t i = 0; i < 8; ++i) ASSERT_EQ(p.a.send(frame(0x181 + i % 7, 8, i)), can::Status::kOk);
  ASSERT_EQ(p.a.flush(), can::Status::kOk);
  for (std::uint8_t i = 0; i < 8; ++i) {
    can::CanFrame got{};
    ASSERT_EQ(p.b.receive(got, 1000000), can::Status::kOk);
    EXPECT_EQ(got, frame(0x181 + i % 7, 8, i));
  }
}
