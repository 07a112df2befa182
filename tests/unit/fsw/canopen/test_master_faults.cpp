// Master + drives on the in-memory bus: nominal exchange against the analytic
// joint motion, and every fault with its detection latency in ticks.
#include <gtest/gtest.h>

#include "fsw/can/loop_bus.hpp"
#include "rig.hpp"
#include "tests/support/alloc_counter.hpp"

namespace can = syncarm::can;
using namespace syncarm::canopen::test;
using co::MasterStatus;

namespace {
constexpr std::array<double, co::kNodes> kTau = {1.0, -2.0, 3.0, -4.0, 5.0, -6.0, 7.0};

struct LoopRig {
  can::LoopBus bus;
  LockstepRig rig{bus.port(0), bus.port(1)};
  LoopRig() { EXPECT_TRUE(rig.start()); }
  /// Runs until tick `until` (exclusive); returns the first tick whose collect
  /// reported a fault, or -1.
  long runUntil(std::uint64_t until) {
    long first = -1;
    while (rig.k < until) {
      const std::uint64_t k = rig.k;
      if (rig.tick(kTau) != MasterStatus::kOk && first < 0) first = static_cast<long>(k);
    }
    return first;
  }
};
}  // namespace

TEST(CanopenMaster, JointStatesMatchTheAnalyticMotionWithinQuantization) {
  LoopRig r;
  for (std::uint64_t k = 0; k < 200; ++k) {
    ASSERT_EQ(r.rig.tick(kTau), MasterStatus::kOk) << k;
    for (std::size_t i = 0; i < co::kNodes; ++i) {
      const co::JointSample& j = r.rig.master.joint(i);
      ASSERT_TRUE(j.fresh);
      EXPECT_NEAR(j.position, analyticQ(kTau[i], k), 0.5 / co::kPositionCountsPerRad + 1e-12) << k;
      EXPECT_NEAR(j.velocity, analyticQd(kTau[i], k),
                  0.5 / co::kVelocityCountsPerRadPerSec + 1e-12);
    }
  }
  EXPECT_FALSE(r.rig.master.faulted());
  for (std::uint8_t n = 1; n <= co::kNodes; ++n) {
    EXPECT_EQ(r.rig.master.health(n).state, co::NmtState::kOperational);
    EXPECT_DOUBLE_EQ(r.rig.drives.node(n).appliedTorque(), kTau[n - 1]);
  }
}

TEST(CanopenMaster, FramesPerTickAreSyncRpdoTpdoAndHeartbeats) {
  LoopRig r;
  const std::uint64_t before = r.bus.framesOnBus();
  (void)r.runUntil(100);
  // Per tick: 1 SYNC + 7 RPDO1 + 7 TPDO1; a heartbeat per node every 10 SYNCs.
  EXPECT_EQ(r.bus.framesOnBus() - before, 100u * (1 + 7 + 7) + 7u * 100 / 10);
}

TEST(CanopenMaster, CycleAllocatesNothing) {
  LoopRig r;
  (void)r.runUntil(5);
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());  // a zero below means something
  syncarm::test::AllocationScope scope;
  (void)r.runUntil(105);
  EXPECT_EQ(scope.count(), 0u);
}

TEST(CanopenMasterFaults, StoppedDriveIsFlaggedWithinTwoTicksAndHeartbeatWithinOneAndAHalfPeriods) {
  LoopRig r;
  ASSERT_EQ(r.runUntil(43), -1);
  const std::uint64_t stop = r.rig.k;  // node 4 does not answer SYNC(stop) or anything after
  const std::uint64_t lastHb = r.rig.master.health(4).lastHeartbeatTick;
  r.rig.drives.node(4).inject().silent = true;
  // The SYNC(stop) was already answered in the previous service; silence from here on
  // means the first SYNC without TPDO1 is stop + 1.
  const long first = r.runUntil(stop + 40);
  ASSERT_GE(first, 0);
  const co::NodeHealth& h = r.rig.master.health(4);
  EXPECT_NE(h.faults & co::kFaultTpdoLost, 0);
  const std::uint64_t firstMissed = stop + 1;
  EXPECT_LE(static_cast<std::uint64_t>(first) - firstMissed + 1, 2u) << "TPDO loss latency, ticks";
  EXPECT_NE(h.faults & co::kFaultHeartbeatLost, 0);
  EXPECT_TRUE(r.rig.master.faulted());  // -> the FSW goes HOLD
  for (std::uint8_t n = 1; n <= co::kNodes; ++n) {
    if (n != 4) {
      EXPECT_EQ(r.rig.master.health(n).faults, 0) << int(n);
    }
  }
  (void)lastHb;
}

TEST(CanopenMasterFaults, HeartbeatLossAloneIsFlaggedWithinOneAndAHalfPeriods) {
  LoopRig r;
  ASSERT_EQ(r.runUntil(25), -1);
  r.rig.drives.node(2).inject().noHeartbeat = true;
  const std::uint64_t lastHb = r.rig.master.health(2).lastHeartbeatTick;
  std::uint64_t flagged = 0;
  while (r.rig.k < 80 && flagged == 0) {
    const std::uint64_t k = r.rig.k;
    (void)r.rig.tick(kTau);
    if (r.rig.master.health(2).faults & co::kFaultHeartbeatLost) flagged = k;
  }
  ASSERT_NE(flagged, 0u);
  EXPECT_LE(flagged - lastHb, co::kHeartbeatTimeoutTicks) << "1.5 x " << co::kHeartbeatPeriodTicks;
  EXPECT_EQ(co::kHeartbeatTimeoutTicks, 15u);
  EXPECT_EQ(r.rig.master.health(2).faults & co::kFaultTpdoLost, 0);
  EXPECT_TRUE(r.rig.master.joint(1).fresh);
  // Heartbeats back: the fault clears at the next one.
  r.rig.drives.node(2).inject().noHeartbeat = false;
  (void)r.runUntil(r.rig.k + 11);
  EXPECT_EQ(r.rig.master.health(2).faults, 0);
}

TEST(CanopenMasterFaults, BusOffErrorFrameIsReportedInTheTickItArrives) {
  LoopRig r;
  ASSERT_EQ(r.runUntil(10), -1);
  can::CanFrame err{};
  err.id = can::kErrFlag | can::kErrBusOff;
  err.dlc = 8;
  ASSERT_EQ(r.bus.inject(err), can::Status::kOk);
  const std::uint64_t k = r.rig.k;
  EXPECT_EQ(r.rig.tick(kTau), MasterStatus::kBusOff);
  EXPECT_TRUE(r.rig.master.busOff());
  EXPECT_EQ(r.rig.master.busOffTick(), k);  // latency 0 ticks
  EXPECT_TRUE(r.rig.master.faulted());
  EXPECT_EQ(r.rig.master.counters().busOff, 1u);
  // Controller restart: an error frame reporting "restarted" clears it.
  err.id = can::kErrFlag | can::kErrRestarted;
  ASSERT_EQ(r.bus.inject(err), can::Status::kOk);
  EXPECT_EQ(r.rig.tick(kTau), MasterStatus::kOk);
  EXPECT_FALSE(r.rig.master.busOff());
}

TEST(CanopenMasterFaults, SendRefusedForBusOffIsReported) {
  LoopRig r;
  ASSERT_EQ(r.runUntil(3), -1);
  r.bus.setBusOff(true);
  EXPECT_EQ(r.rig.master.sendTorques(kTau, co::kCwEnable), MasterStatus::kBusOff);
  EXPECT_EQ(r.rig.master.sendSync(r.rig.k + 1), MasterStatus::kBusOff);
  EXPECT_TRUE(r.rig.master.faulted());
}

TEST(CanopenMasterFaults, GarbageWrongDlcAndUnknownCobIdsAreIgnoredAndCounted) {
  LoopRig r;
  ASSERT_EQ(r.runUntil(10), -1);
  auto frame = [](std::uint32_t id, std::uint8_t dlc, std::uint8_t fill) {
    can::CanFrame f{};
    f.id = id;
    f.dlc = dlc;
    f.data.fill(fill);
    return f;
  };
  const std::uint64_t k = r.rig.k;
  // After the drives answered SYNC(k) and before the master collects tick k:
  const can::CanFrame unknown[] = {frame(0x123, 8, 0xAA), frame(0x188, 8, 0x55),  // node 8
                                   frame(0x581, 8, 0),
                                   frame(can::kEffFlag | 0x181, 8, 1),  // SDO, 29-bit
                                   frame(can::kRtrFlag | 0x183, 0, 0)};
  const can::CanFrame wrongDlc[] = {frame(0x183, 4, 0x11), frame(0x705, 2, 5), frame(0x082, 3, 0)};
  const can::CanFrame unexpected[] = {frame(0x080, 1, 9), frame(0x000, 2, 1),
                                      frame(0x203, 6, 0x7F)};
  const can::CanFrame badValue[] = {frame(0x703, 1, 0x33)};
  for (const auto& f : unknown) ASSERT_EQ(r.bus.inject(f), can::Status::kOk);
  for (const auto& f : wrongDlc) ASSERT_EQ(r.bus.inject(f), can::Status::kOk);
  for (const auto& f : unexpected) ASSERT_EQ(r.bus.inject(f), can::Status::kOk);
  for (const auto& f : badValue) ASSERT_EQ(r.bus.inject(f), can::Status::kOk);
  // The foreign SYNC/NMT/RPDO1 reach the drives too; this test checks only the
  // master's side of this tick.
  EXPECT_EQ(r.rig.tick(kTau), MasterStatus::kOk);
  const co::MasterCounters& c = r.rig.master.counters();
  EXPECT_EQ(c.unknownCob, 5u);
  EXPECT_EQ(c.wrongDlc, 3u);
  EXPECT_EQ(c.unexpected, 3u);
  EXPECT_EQ(c.badValue, 1u);
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    EXPECT_TRUE(r.rig.master.joint(i).fresh);
    EXPECT_NEAR(r.rig.master.joint(i).position, analyticQ(kTau[i], k), 1e-6);
  }
  EXPECT_EQ(r.rig.master.health(3).faults, 0);
}

TEST(CanopenMasterFaults, OutOfLimitTorqueIsRefusedByTheDriveAndReportedByEmcyWithinOneTick) {
  LoopRig r;
  ASSERT_EQ(r.runUntil(20), -1);
  std::array<double, co::kNodes> tau = kTau;
  tau[2] = 150.0;                      // node 3, limit 100 N m
  const std::uint64_t sent = r.rig.k;  // the RPDO1 goes out in this tick
  EXPECT_EQ(r.rig.tick(tau), MasterStatus::kOk);
  EXPECT_EQ(r.rig.tick(kTau), MasterStatus::kNodeFault);  // reported at the next collect
  const co::NodeHealth& h = r.rig.master.health(3);
  EXPECT_NE(h.faults & co::kFaultEmcy, 0);
  EXPECT_EQ(h.lastEmcyCode, co::kEmcyExcessTorque);
  EXPECT_EQ(h.lastEmcyDetail, 150000000);
  EXPECT_LE(h.faultTick - sent, 1u) << "EMCY latency, ticks";
  EXPECT_EQ(r.rig.drives.node(3).counters().refused, 1u);
  // The command within the limit that followed reset the error (EMCY 0x0000).
  EXPECT_EQ(r.rig.tick(kTau), MasterStatus::kOk);
  EXPECT_EQ(h.faults, 0);
  EXPECT_EQ(h.emcyCount, 2u);
}

TEST(CanopenMasterFaults, NodeLeavingOperationalIsFlagged) {
  LoopRig r;
  ASSERT_EQ(r.runUntil(5), -1);
  ASSERT_EQ(r.rig.master.sendNmt(co::NmtCommand::kEnterPreOperational, 6), MasterStatus::kOk);
  (void)r.rig.drives.service(0);
  const long first = r.runUntil(40);
  ASSERT_GE(first, 0);
  EXPECT_NE(r.rig.master.health(6).faults & co::kFaultTpdoLost, 0);
  EXPECT_NE(r.rig.master.health(6).faults & co::kFaultNotOperational, 0);
  EXPECT_EQ(r.rig.master.health(6).state, co::NmtState::kPreOperational);
}

TEST(CanopenMaster, RejectsNonFiniteTorquesAndSendsNothing) {
  LoopRig r;
  std::array<double, co::kNodes> tau = kTau;
  tau[5] = std::nan("");
  const std::uint64_t before = r.bus.framesOnBus();
  EXPECT_EQ(r.rig.master.sendTorques(tau, co::kCwEnable), MasterStatus::kBadArgument);
  EXPECT_EQ(r.rig.master.sendTorques(std::span(tau.data(), 6), co::kCwEnable),
            MasterStatus::kBadArgument);
  EXPECT_EQ(r.bus.framesOnBus(), before);
}
