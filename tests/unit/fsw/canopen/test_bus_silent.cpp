// A bus that goes away without error frames (issue 15): real cannelloni does
// not forward error frames, and after a bus-off it drops frames without a
// word, so the master sees only silence. All drives silent -> bus silent ->
// faulted() (the FSW's HOLD, reason joint-bus) within kBusSilentLimit SYNCs,
// distinct from one lost drive; CAN FD frames from the tunnel are skipped and
// counted. Ticks, never wall time.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <vector>

#include "fsw/can/cannelloni_codec.hpp"
#include "fsw/can/loop_bus.hpp"
#include "fsw/can/udp_port.hpp"
#include "fsw/canopen/can_joint_bus.hpp"
#include "rig.hpp"

namespace can = syncarm::can;
namespace io = syncarm::io;
using namespace syncarm::canopen::test;
using co::MasterStatus;

namespace {

constexpr std::array<double, co::kNodes> kTau = {1, 1, 1, 1, 1, 1, 1};

/// The master and the drives on an in-memory bus, cycled through CanJointBus
/// the way the FSW does; `tunnelUp` false models cannelloni dropping every
/// frame after a bus-off: the drives get nothing and nothing comes back.
struct SilentRig {
  can::LoopBus bus;
  br::RigidJoints joints{kInertia, kDt};
  br::DriveSet drives{joints, kLimit};
  co::Master master{bus.port(0)};
  co::CanJointBus jb{master, 0};
  std::uint32_t k = 0;  ///< the tick the last SYNC opened
  bool tunnelUp = true;
  SilentRig() {
    drives.attachShared(bus.port(1));
    EXPECT_EQ(drives.configure(), can::Status::kOk);
    EXPECT_EQ(drives.boot(), can::Status::kOk);
    (void)drives.service(0);
    EXPECT_EQ(jb.start(1), io::IoStatus::kOk);
    service();
  }
  void service() {
    if (tunnelUp) {
      (void)drives.service(0);
    } else {
      can::CanFrame f{};
      while (bus.port(1).receive(f, 0) != can::Status::kTimeout) {
      }  // lost in the tunnel
    }
  }
  /// Collects tick k (its measurement), sends its torques and SYNC(k+1).
  io::JointMeasurement tick() {
    io::JointMeasurement m;
    EXPECT_EQ(jb.pollStates(m), io::IoStatus::kOk) << k;
    io::JointCommand c;
    c.episode = 1;
    c.tick = k++;
    c.tau = kTau;
    EXPECT_EQ(jb.sendTorques(c), io::IoStatus::kOk) << k;
    service();
    return m;
  }
};

}  // namespace

TEST(CanBusSilent, AllDrivesSilentWithoutErrorFramesIsDeclaredWithinTheStatedTicks) {
  SilentRig r;
  for (int i = 0; i < 30; ++i) (void)r.tick();
  ASSERT_FALSE(r.jb.faulted());
  r.tunnelUp = false;  // SYNC(k) and everything after are lost; no error frame ever comes
  (void)r.tick();      // tick k-1's answers were already in
  const std::uint32_t firstUnanswered = r.k;
  std::uint32_t declared = 0;
  while (r.k < firstUnanswered + 10 && declared == 0) {
    const std::uint32_t now = r.k;
    const io::JointMeasurement m = r.tick();
    EXPECT_EQ(m.missing, 0x7Fu) << now;
    if (r.jb.busSilent()) declared = now;
  }
  ASSERT_NE(declared, 0u) << "never declared";
  EXPECT_EQ(declared - firstUnanswered + 1, co::kBusSilentLimit) << "latency, ticks";
  EXPECT_EQ(co::kBusSilentLimit, 2u) << "the bound docs/icd/can.md states";
  EXPECT_EQ(r.master.busSilentTick(), declared);
  EXPECT_TRUE(r.jb.faulted()) << "-> HOLD, reason joint-bus";
  EXPECT_EQ(r.jb.faultBits(), 0xFF) << "every drive lost and the bus bit";
  EXPECT_FALSE(r.master.busOff()) << "no error frame said so";
  EXPECT_EQ(r.master.counters().errorFrames, 0u);
  EXPECT_EQ(r.master.counters().busSilent, 1u);
  // The tunnel comes back: the first frame from any drive ends the silence.
  r.tunnelUp = true;
  for (int i = 0; i < 3; ++i) (void)r.tick();
  EXPECT_FALSE(r.jb.busSilent());
  EXPECT_EQ(r.master.counters().busSilent, 1u);
}

TEST(CanBusSilent, OneSilentDriveIsALostDriveNotASilentBus) {
  SilentRig r;
  for (int i = 0; i < 30; ++i) (void)r.tick();
  r.drives.node(3).inject().silent = true;
  for (int i = 0; i < 30; ++i) (void)r.tick();
  EXPECT_TRUE(r.jb.faulted());
  EXPECT_FALSE(r.jb.busSilent());
  EXPECT_EQ(r.jb.faultBits(), 1U << 2) << "drive 3 only";
}

TEST(CanBusSilent, SilenceBeforeNmtStartIsNotCounted) {
  can::LoopBus bus;
  co::Master master(bus.port(0));
  ASSERT_EQ(master.configure(), MasterStatus::kOk);
  for (std::uint64_t k = 0; k < 10; ++k) {
    ASSERT_EQ(master.sendSync(k), MasterStatus::kOk);
    ASSERT_EQ(master.collect(0), MasterStatus::kOk) << "nodes not started: no fault";
  }
  EXPECT_FALSE(master.busSilent());
}

// ---- over CAN-over-UDP, the way a cannelloni tunnel carries the bus ----

namespace {
/// A cannelloni peer: batches whatever it forwards into one datagram, the
/// way cannelloni does with `-t` (and may put CAN FD frames among them).
struct TunnelPeer {
  can::UdpCanPort master;
  int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  std::uint16_t port = 0;
  TunnelPeer() {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len), 0);
    port = ntohs(a.sin_port);
    EXPECT_EQ(master.open("127.0.0.1", 0, port), can::Status::kOk);
  }
  ~TunnelPeer() { ::close(fd); }
  void send(const std::vector<std::uint8_t>& pkt) const {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    to.sin_port = htons(master.localPort());
    EXPECT_EQ(::sendto(fd, pkt.data(), pkt.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(pkt.size()));
  }
  /// Appends one frame in the wire format (big-endian id, len, [flags], data).
  static void put(std::vector<std::uint8_t>& pkt, std::uint32_t id, std::uint8_t len, bool fd) {
    for (int s = 24; s >= 0; s -= 8) pkt.push_back(static_cast<std::uint8_t>(id >> s));
    pkt.push_back(fd ? static_cast<std::uint8_t>(0x80 | len) : len);
    if (fd) pkt.push_back(0x01);
    for (std::uint8_t i = 0; i < len; ++i) pkt.push_back(i);
  }
  /// The seven TPDO1s answering a SYNC, with an FD frame after each of them.
  static std::vector<std::uint8_t> answers(std::uint8_t seq) {
    std::vector<std::uint8_t> pkt = {2, 0, seq, 0, 2 * co::kNodes};
    for (std::uint8_t n = 1; n <= co::kNodes; ++n) {
      put(pkt, co::tpdo1Cob(n), co::kDlcTpdo1, false);
      put(pkt, 0x400u + n, 64, true);
    }
    return pkt;
  }
};
}  // namespace

TEST(CanBusSilent, OverATunnelFdFramesAreSkippedAndASilentBusHolds) {
  TunnelPeer t;
  co::Master master(t.master);
  co::CanJointBus jb(master, 20000);  // each wait 20 ms; no assertion on time
  ASSERT_EQ(jb.start(1), io::IoStatus::kOk);
  std::uint32_t k = 0;
  std::uint32_t declared = 0;
  constexpr std::uint32_t kUpTicks = 5;
  for (; k < kUpTicks + 6 && declared == 0; ++k) {
    if (k < kUpTicks) t.send(TunnelPeer::answers(static_cast<std::uint8_t>(k)));
    io::JointMeasurement m;
    // pollStates() waits in slices: kTimeout while the window is open.
    io::IoStatus st = io::IoStatus::kTimeout;
    for (int slice = 0; slice < 1000 && st == io::IoStatus::kTimeout; ++slice) {
      st = jb.pollStates(m);
      if (st == io::IoStatus::kTimeout) {
        EXPECT_TRUE(jb.awaitingStates()) << k;
      }
    }
    ASSERT_EQ(st, io::IoStatus::kOk) << k;
    EXPECT_FALSE(jb.awaitingStates());
    EXPECT_EQ(m.missing, k < kUpTicks ? 0u : 0x7Fu) << k;
    if (jb.busSilent()) declared = k;
    io::JointCommand c;
    c.episode = 1;
    c.tick = k;
    c.tau = kTau;
    ASSERT_EQ(jb.sendTorques(c), io::IoStatus::kOk) << k;
  }
  EXPECT_EQ(master.counters().unsupported, kUpTicks * co::kNodes) << "one per FD frame";
  EXPECT_EQ(t.master.stats().unsupported, kUpTicks * co::kNodes);
  EXPECT_EQ(jb.rejected(), kUpTicks * co::kNodes) << "reported as joint_rejected";
  ASSERT_NE(declared, 0u);
  EXPECT_EQ(declared - kUpTicks + 1, co::kBusSilentLimit) << "latency, ticks";
  EXPECT_TRUE(jb.faulted());
  EXPECT_EQ(jb.faultBits() & 0x80, 0x80);
  EXPECT_EQ(master.counters().errorFrames, 0u);
}
