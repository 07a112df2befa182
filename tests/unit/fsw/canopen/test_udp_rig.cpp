// The same lockstep exchange over CAN-over-UDP on loopback, drives in their
// own thread (a separate endpoint, as the bridge process is): the master's
// samples are bit-identical to the in-memory bus, under a PD law that feeds
// the samples back into the torques.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "fsw/can/loop_bus.hpp"
#include "fsw/can/udp_port.hpp"
#include "rig.hpp"

namespace can = syncarm::can;
using namespace syncarm::canopen::test;
using co::MasterStatus;

namespace {
std::array<double, co::kNodes> pd(const co::Master& m, std::uint64_t k) {
  std::array<double, co::kNodes> tau{};
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    const double target = 0.1 * static_cast<double>(i + 1) * (k < 100 ? 1.0 : -1.0);
    tau[i] = 40.0 * (target - m.joint(i).position) - 12.0 * m.joint(i).velocity;
  }
  return tau;
}
using Trace = std::vector<std::array<double, 2 * co::kNodes>>;
void record(const co::Master& m, Trace& t) {
  std::array<double, 2 * co::kNodes> row{};
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    row[i] = m.joint(i).position;
    row[co::kNodes + i] = m.joint(i).velocity;
  }
  t.push_back(row);
}
constexpr std::uint64_t kTicks = 300;
}  // namespace

TEST(CanopenOverUdp, LockstepExchangeMatchesTheInMemoryBusBitForBit) {
  Trace loopTrace;
  {
    can::LoopBus bus;
    LockstepRig rig(bus.port(0), bus.port(1));
    ASSERT_TRUE(rig.start());
    while (rig.k < kTicks) {
      ASSERT_EQ(rig.master.collect(0), MasterStatus::kOk);
      record(rig.master, loopTrace);
      ASSERT_EQ(rig.master.sendTorques(pd(rig.master, rig.k), co::kCwEnable), MasterStatus::kOk);
      ASSERT_EQ(rig.master.sendSync(rig.k + 1), MasterStatus::kOk);
      ASSERT_EQ(rig.drives.service(0), can::Status::kOk);
      ++rig.k;
    }
  }
  Trace udpTrace;
  can::UdpCanPort fswPort, drivePort;
  ASSERT_EQ(fswPort.open("127.0.0.1", 0, 0), can::Status::kOk);
  ASSERT_EQ(drivePort.open("127.0.0.1", 0, fswPort.localPort()), can::Status::kOk);
  ASSERT_EQ(fswPort.setRemotePort(drivePort.localPort()), can::Status::kOk);
  br::RigidJoints joints(kInertia, kDt);
  br::DriveSet drives(joints, kLimit);
  drives.attachShared(drivePort);
  ASSERT_EQ(drives.configure(), can::Status::kOk);
  std::atomic<bool> stop{false};
  std::atomic<int> driveErrors{0};
  ASSERT_EQ(drives.boot(), can::Status::kOk);
  std::thread bridge([&] {
    while (!stop.load()) {
      if (drives.service(20000) != can::Status::kOk) driveErrors.fetch_add(1);
    }
  });
  co::Master master(fswPort);
  ASSERT_EQ(master.configure(), MasterStatus::kOk);
  ASSERT_EQ(master.sendNmt(co::NmtCommand::kStart, 0), MasterStatus::kOk);
  ASSERT_EQ(master.sendSync(0), MasterStatus::kOk);
  for (std::uint64_t k = 0; k < kTicks; ++k) {
    // 2 s per wait: generous for a loaded CI machine; the test never asserts time.
    ASSERT_EQ(master.collect(2000000), MasterStatus::kOk) << k;
    record(master, udpTrace);
    ASSERT_EQ(master.sendTorques(pd(master, k), co::kCwEnable), MasterStatus::kOk);
    ASSERT_EQ(master.sendSync(k + 1), MasterStatus::kOk);
  }
  stop.store(true);
  bridge.join();
  EXPECT_EQ(driveErrors.load(), 0);
  ASSERT_EQ(udpTrace.size(), loopTrace.size());
  for (std::size_t k = 0; k < udpTrace.size(); ++k) {
    ASSERT_EQ(udpTrace[k], loopTrace[k]) << "tick " << k;
  }
  // The PD law moved the joints: the data is not trivially zero.
  EXPECT_GT(std::abs(udpTrace[99][6]), 0.3);
  EXPECT_EQ(master.counters().unknownCob + master.counters().wrongDlc + master.counters().malformed,
            0u);
  EXPECT_FALSE(master.faulted());
}
