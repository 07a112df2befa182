// SocketCAN tests: run inside the QEMU guest on a real vcan0 (run_vcan.sh),
// skipped where the kernel has no CAN or vcan0 does not exist. Covers the
// port (send/receive, per-node CAN_RAW_FILTER, timeouts, error frames and
// bus-off surfaced), the master and seven drives on separate sockets, the
// stopped-drive fault, and can-utils interop (canplayer/cansend into the
// master; a candump recording of the bus decoded after the run).
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "fsw/can/socketcan_port.hpp"
#include "hil/can/candump_log.hpp"
#include "tests/unit/fsw/canopen/replay_check.hpp"
#include "tests/unit/fsw/canopen/rig.hpp"

extern char** environ;

namespace can = syncarm::can;
using namespace syncarm::canopen::test;
using co::MasterStatus;

namespace {
const char* ifName() {
  const char* e = std::getenv("SYNCARM_CAN_IF");
  return e != nullptr ? e : "vcan0";
}

#define REQUIRE_VCAN(port)                                                        \
  do {                                                                            \
    const can::Status s_ = (port).open(ifName());                                 \
    if (s_ != can::Status::kOk) {                                                 \
      GTEST_SKIP() << "no " << ifName() << " (errno " << (port).stats().lastErrno \
                   << "): run through tests/sil/vcan/run_vcan.sh";                \
    }                                                                             \
  } while (0)

can::CanFrame frame(std::uint32_t id, std::uint8_t dlc, std::uint8_t fill) {
  can::CanFrame f{};
  f.id = id;
  f.dlc = dlc;
  for (std::uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<std::uint8_t>(fill + i);
  return f;
}

int run(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int st = 0;
  if (waitpid(pid, &st, 0) != pid) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/// Master on one socket, drive i on its own socket with its own filter; the
/// drives run in their own thread (vcan delivers through a softirq, so a
/// single-threaded rig would depend on timing).
struct VcanRig {
  can::SocketCanPort masterPort;
  std::array<can::SocketCanPort, co::kNodes> drivePorts;
  std::array<can::CanPort*, co::kNodes> ptrs{};
  std::unique_ptr<LockstepRig> rig;
  std::atomic<bool> stop{false};
  std::atomic<int> driveErrors{0};
  std::thread bridge;
  bool open() {
    if (masterPort.open(ifName()) != can::Status::kOk) return false;
    for (std::size_t i = 0; i < co::kNodes; ++i) {
      if (drivePorts[i].open(ifName()) != can::Status::kOk) return false;
      ptrs[i] = &drivePorts[i];
    }
    rig = std::make_unique<LockstepRig>(masterPort, drivePorts[0]);
    rig->drives.attachPerNode(ptrs);
    return true;
  }
  /// configure, boot, NMT start, SYNC(0), with the drive thread running.
  bool start() {
    if (rig->drives.configure() != can::Status::kOk ||
        rig->master.configure() != MasterStatus::kOk || rig->drives.boot() != can::Status::kOk) {
      return false;
    }
    bridge = std::thread([this] {
      while (!stop.load()) {
        if (rig->drives.service(20000) != can::Status::kOk) driveErrors.fetch_add(1);
      }
    });
    return rig->master.sendNmt(co::NmtCommand::kStart, 0) == MasterStatus::kOk &&
           rig->master.sendSync(0) == MasterStatus::kOk;
  }
  ~VcanRig() {
    stop.store(true);
    if (bridge.joinable()) bridge.join();
  }
};
constexpr std::array<double, co::kNodes> kTau = {1.0, -2.0, 3.0, -4.0, 5.0, -6.0, 7.0};
}  // namespace

TEST(SocketCan, SendsAndReceivesBetweenSockets) {
  can::SocketCanPort a, b;
  REQUIRE_VCAN(a);
  ASSERT_EQ(b.open(ifName()), can::Status::kOk);
  const can::CanFrame f = frame(0x181, 8, 3);
  ASSERT_EQ(a.send(f), can::Status::kOk);
  can::CanFrame got{};
  ASSERT_EQ(b.receive(got, 1000000), can::Status::kOk);
  EXPECT_EQ(got, f);
  EXPECT_EQ(a.receive(got, 0), can::Status::kTimeout);  // own frames are not received
  const can::CanFrame e = frame(can::kEffFlag | 0x1234567u, 3, 9);
  ASSERT_EQ(b.send(e), can::Status::kOk);
  ASSERT_EQ(a.receive(got, 1000000), can::Status::kOk);
  EXPECT_EQ(got, e);
}

TEST(SocketCan, TimesOutNonBlocking) {
  can::SocketCanPort a;
  REQUIRE_VCAN(a);
  can::CanFrame got{};
  EXPECT_EQ(a.receive(got, 0), can::Status::kTimeout);
  EXPECT_EQ(a.receive(got, 5000), can::Status::kTimeout);
}

TEST(SocketCan, PerNodeRawFilterPassesOnlyItsCobIds) {
  can::SocketCanPort master, node3;
  REQUIRE_VCAN(master);
  ASSERT_EQ(node3.open(ifName()), can::Status::kOk);
  constexpr std::uint32_t kExact = can::kSffMask | can::kEffFlag | can::kRtrFlag;
  const std::array<can::CanFilter, 3> flt{{{0x000, kExact}, {0x080, kExact}, {0x203, kExact}}};
  ASSERT_EQ(node3.setFilters(flt), can::Status::kOk);
  for (std::uint32_t id :
       {0x202u, 0x183u, 0x080u, 0x203u, 0x703u, 0x000u, can::kEffFlag | 0x203u}) {
    ASSERT_EQ(master.send(frame(id, id == 0x080u ? 1 : 2, 0)), can::Status::kOk);
  }
  std::vector<std::uint32_t> seen;
  can::CanFrame got{};
  while (node3.receive(got, 20000) == can::Status::kOk) seen.push_back(got.id);
  EXPECT_EQ(seen, (std::vector<std::uint32_t>{0x080u, 0x203u, 0x000u}));
}

TEST(SocketCan, ErrorFramesAndBusOffAreSurfaced) {
  // vcan has no controller: an error frame written by one socket reaches the
  // others through CAN_RAW_ERR_FILTER as a real controller's would.
  can::SocketCanPort a, b;
  REQUIRE_VCAN(a);
  ASSERT_EQ(b.open(ifName()), can::Status::kOk);
  can::CanFrame err{};
  err.id = can::kErrFlag | can::kErrCrtl;
  err.dlc = 8;
  err.data[1] = can::kCrtlTxPassive;
  ASSERT_EQ(a.send(err), can::Status::kOk);
  can::CanFrame got{};
  EXPECT_EQ(b.receive(got, 1000000), can::Status::kErrorFrame);
  EXPECT_EQ(b.busState(), can::BusState::kErrorPassive);
  err.id = can::kErrFlag | can::kErrBusOff;
  ASSERT_EQ(a.send(err), can::Status::kOk);
  EXPECT_EQ(b.receive(got, 1000000), can::Status::kBusOff);
  EXPECT_EQ(b.busState(), can::BusState::kBusOff);
  EXPECT_EQ(b.stats().errorFrames, 2u);
}

TEST(SocketCan, OpenChecksItsArguments) {
  can::SocketCanPort a;
  EXPECT_EQ(a.open(""), can::Status::kBadArgument);
  EXPECT_EQ(a.open("an-interface-name-too-long"), can::Status::kBadArgument);
  EXPECT_EQ(a.open("nocan9"), can::Status::kOsError);  // ENODEV, or EAFNOSUPPORT without CAN
  can::CanFrame f{};
  EXPECT_EQ(a.send(f), can::Status::kWrongState);
}

TEST(VcanRig, MasterAndSevenDrivesOnSeparateSocketsFollowTheAnalyticMotion) {
  VcanRig v;
  if (!v.open()) GTEST_SKIP() << "no " << ifName();
  ASSERT_TRUE(v.start());
  const std::uint64_t ticks = std::getenv("SYNCARM_VCAN_TICKS")
                                  ? std::strtoull(std::getenv("SYNCARM_VCAN_TICKS"), nullptr, 10)
                                  : 100;
  for (std::uint64_t k = 0; k < ticks; ++k) {
    ASSERT_EQ(v.rig->master.collect(1000000), MasterStatus::kOk) << k;
    for (std::size_t i = 0; i < co::kNodes; ++i) {
      ASSERT_TRUE(v.rig->master.joint(i).fresh);
      EXPECT_NEAR(v.rig->master.joint(i).position, analyticQ(kTau[i], k),
                  0.5 / co::kPositionCountsPerRad + 1e-12);
    }
    ASSERT_EQ(v.rig->master.sendTorques(kTau, co::kCwEnable), MasterStatus::kOk);
    ASSERT_EQ(v.rig->master.sendSync(k + 1), MasterStatus::kOk);
  }
  EXPECT_FALSE(v.rig->master.faulted());
  EXPECT_EQ(v.driveErrors.load(), 0);
  EXPECT_EQ(v.rig->master.counters().unknownCob, 0u);
}

TEST(VcanRig, StoppedDriveIsFlaggedWithinTwoTicks) {
  VcanRig v;
  if (!v.open()) GTEST_SKIP() << "no " << ifName();
  ASSERT_TRUE(v.start());
  long first = -1;
  const std::uint64_t stop = 30;
  for (std::uint64_t k = 0; k < 40; ++k) {
    // A healthy node answers within the 1 s wait; the lost one is waited for
    // once per tick (the window ends at the first empty wait).
    if (v.rig->master.collect(k >= stop ? 200000 : 1000000) != MasterStatus::kOk && first < 0) {
      first = static_cast<long>(k);
    }
    ASSERT_EQ(v.rig->master.sendTorques(kTau, co::kCwEnable), MasterStatus::kOk);
    if (k + 1 == stop) v.rig->drives.node(5).inject().silent = true;  // does not answer SYNC(stop)
    ASSERT_EQ(v.rig->master.sendSync(k + 1), MasterStatus::kOk);
  }
  ASSERT_GE(first, 0);
  EXPECT_LE(static_cast<std::uint64_t>(first) - stop + 1, 2u) << "TPDO loss latency, ticks";
  EXPECT_NE(v.rig->master.health(5).faults & co::kFaultTpdoLost, 0);
}

TEST(VcanInterop, CanplayerReplayOfALogIsDecodedByTheMaster) {
  can::SocketCanPort port;
  REQUIRE_VCAN(port);
  co::Master master(port);
  ASSERT_EQ(master.configure(), MasterStatus::kOk);
  ASSERT_EQ(master.sendSync(0), MasterStatus::kOk);
  // -t: no timestamp pacing; -I: the log (its interface name is vcan0).
  ASSERT_EQ(run({"canplayer", "-t", "-I", SYNCARM_CANOPEN_DATA "/drives_one_tick.log"}), 0);
  (void)master.collect(1000000);  // node 6 reports EMCY: kNodeFault, checked below
  expectReplayDecoding(master);
}

TEST(VcanInterop, CansendFramesAreDecodedByTheMaster) {
  can::SocketCanPort port;
  REQUIRE_VCAN(port);
  co::Master master(port);
  ASSERT_EQ(master.configure(), MasterStatus::kOk);
  ASSERT_EQ(master.sendSync(0), MasterStatus::kOk);
  ASSERT_EQ(run({"cansend", ifName(), "184#0000400000000000"}), 0);
  ASSERT_EQ(run({"cansend", ifName(), "704#05"}), 0);
  (void)master.collect(100000);  // the other six nodes do not answer
  EXPECT_DOUBLE_EQ(master.joint(3).position, 3.14159265358979323846 / 2);
  EXPECT_TRUE(master.joint(3).fresh);
  EXPECT_EQ(master.health(4).state, co::NmtState::kOperational);
}

// Decodes a candump -L recording of VcanRig.MasterAndSevenDrives… (the
// harness records it): every tick's SYNC, RPDO1s, TPDO1s and heartbeats, and
// the last positions against the analytic motion.
TEST(VcanInterop, CandumpRecordingOfTheRigDecodes) {
  const char* path = std::getenv("SYNCARM_CANDUMP_LOG");
  if (path == nullptr) GTEST_SKIP() << "SYNCARM_CANDUMP_LOG not set (the harness sets it)";
  const std::uint64_t ticks = std::getenv("SYNCARM_VCAN_TICKS")
                                  ? std::strtoull(std::getenv("SYNCARM_VCAN_TICKS"), nullptr, 10)
                                  : 100;
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path;
  std::string line;
  std::uint64_t sync = 0, rpdo = 0, tpdo = 0, hb = 0, nmt = 0, other = 0;
  std::array<std::int32_t, co::kNodes> lastPos{};
  while (std::getline(in, line)) {
    can::CanFrame f{};
    std::string_view ifn;
    ASSERT_EQ(syncarm::hil::candump::parseLine(line, f, ifn), can::Status::kOk) << line;
    const co::Classified c = co::classify(f);
    switch (c.kind) {
      case co::MessageKind::kSync:
        ++sync;
        break;
      case co::MessageKind::kRpdo1:
        ++rpdo;
        break;
      case co::MessageKind::kHeartbeat:
        ++hb;
        break;
      case co::MessageKind::kNmt:
        ++nmt;
        break;
      case co::MessageKind::kTpdo1: {
        ++tpdo;
        std::uint8_t node = 0;
        co::Tpdo1 t{};
        ASSERT_EQ(co::decodeTpdo1(f, node, t), co::CodecStatus::kOk);
        lastPos[node - 1u] = t.position;
        break;
      }
      default:
        ++other;
    }
  }
  // SYNC(0..ticks), RPDO1 and TPDO1 per node per tick (the TPDO1s answering SYNC(ticks) too).
  EXPECT_EQ(sync, ticks + 1);
  EXPECT_EQ(rpdo, ticks * co::kNodes);
  EXPECT_EQ(tpdo, (ticks + 1) * co::kNodes);
  EXPECT_EQ(nmt, 1u);
  EXPECT_EQ(hb, co::kNodes * (1 + (ticks + 1) / co::kHeartbeatPeriodTicks));  // boot-up + periodic
  EXPECT_EQ(other, 0u);
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    EXPECT_NEAR(co::fromCounts(lastPos[i], co::kPositionCountsPerRad), analyticQ(kTau[i], ticks),
                0.5 / co::kPositionCountsPerRad + 1e-12);
  }
}
