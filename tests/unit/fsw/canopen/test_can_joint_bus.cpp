// fsw/io's JointBus over CAN: stamps, one collect per SYNC, fault -> HOLD flag.
#include <gtest/gtest.h>

#include "fsw/can/loop_bus.hpp"
#include "fsw/canopen/can_joint_bus.hpp"
#include "rig.hpp"

namespace can = syncarm::can;
namespace io = syncarm::io;
using namespace syncarm::canopen::test;

namespace {
struct BusRig {
  can::LoopBus bus;
  br::RigidJoints joints{kInertia, kDt};
  br::DriveSet drives{joints, kLimit};
  co::Master master{bus.port(0)};
  co::CanJointBus jb;
  explicit BusRig(std::int64_t tpdoWaitUs = 0) : jb(master, tpdoWaitUs) {
    drives.attachShared(bus.port(1));
    EXPECT_EQ(drives.configure(), can::Status::kOk);
    EXPECT_EQ(drives.boot(), can::Status::kOk);
    (void)drives.service(0);
    EXPECT_EQ(jb.start(4), io::IoStatus::kOk);
    (void)drives.service(0);
  }
};
constexpr std::array<double, 7> kTau = {2, 2, 2, 2, 2, 2, 2};
}  // namespace

TEST(CanJointBus, MeasurementsCarryTheTickTheirSyncOpened) {
  BusRig r;
  for (std::uint32_t k = 0; k < 30; ++k) {
    io::JointMeasurement m;
    ASSERT_EQ(r.jb.pollStates(m), io::IoStatus::kOk) << k;
    EXPECT_EQ(m.episode, 4u);
    EXPECT_EQ(m.tick, k);
    EXPECT_NEAR(m.qm[0], analyticQ(2.0, k), 1e-6);
    EXPECT_EQ(r.jb.pollStates(m), io::IoStatus::kTimeout);  // nothing new until the next SYNC
    io::JointCommand c;
    c.episode = 4;
    c.tick = k;
    c.tau = kTau;
    ASSERT_EQ(r.jb.sendTorques(c), io::IoStatus::kOk);
    (void)r.drives.service(0);
  }
  EXPECT_FALSE(r.jb.faulted());
  EXPECT_EQ(r.jb.rejected(), 0u);
}

TEST(CanJointBus, AnAnswerStillOnItsWayLeavesTheCallerFreeAndArrivesWhole) {
  BusRig r(10'000'000);  // a 10 s window: it closes on the answers, not on time
  io::JointMeasurement m;
  ASSERT_EQ(r.jb.pollStates(m), io::IoStatus::kOk);  // tick 0, answered at start
  io::JointCommand c;
  c.episode = 4;
  c.tick = 0;
  c.tau = kTau;
  ASSERT_EQ(r.jb.sendTorques(c), io::IoStatus::kOk);  // SYNC 1; the drives not yet served
  for (int call = 0; call < 5; ++call) {
    // Each call returns after one slice: the FSW answers the sim's resends meanwhile.
    EXPECT_EQ(r.jb.pollStates(m), io::IoStatus::kTimeout) << call;
    EXPECT_TRUE(r.jb.awaitingStates());
  }
  (void)r.drives.service(0);  // the drives answer SYNC 1 late
  ASSERT_EQ(r.jb.pollStates(m), io::IoStatus::kOk);
  EXPECT_FALSE(r.jb.awaitingStates());
  EXPECT_EQ(m.tick, 1u);
  EXPECT_EQ(m.missing, 0u) << "a late answer is not a missing joint";
  EXPECT_NEAR(m.qm[0], analyticQ(2.0, 1), 1e-6);
  EXPECT_FALSE(r.jb.faulted());
}

TEST(CanJointBus, AStoppedDriveRaisesTheHoldFlagWithinTwoTicksEvenWhenPolledOften) {
  BusRig r;
  std::uint32_t k = 0;
  auto tick = [&](bool expectMeasurement) {
    io::JointMeasurement m;
    const io::IoStatus s = r.jb.pollStates(m);
    // Every tick is delivered, a silent joint flagged (the bus keeps cycling).
    EXPECT_EQ(s, io::IoStatus::kOk) << k;
    EXPECT_EQ(m.missing, expectMeasurement ? 0u : 1u << 6) << k;
    for (int extra = 0; extra < 5; ++extra) (void)r.jb.pollStates(m);  // FSW wakes up often
    io::JointCommand c;
    c.episode = 4;
    c.tick = k++;
    c.tau = kTau;
    ASSERT_EQ(r.jb.sendTorques(c), io::IoStatus::kOk);
    (void)r.drives.service(0);
  };
  for (int i = 0; i < 20; ++i) tick(true);
  r.drives.node(7).inject().silent = true;  // from SYNC(21) on
  tick(true);                               // tick 20 still had node 7's TPDO1
  const std::uint32_t firstMissed = k;
  std::uint32_t flagged = 0;
  while (k < firstMissed + 10 && flagged == 0) {
    const std::uint32_t now = k;
    tick(false);
    if (r.jb.faulted()) flagged = now;
  }
  ASSERT_NE(flagged, 0u);
  EXPECT_EQ(flagged - firstMissed + 1, 2u) << "latency in ticks";
}

TEST(CanJointBus, EpisodesRestartTheStampAndTheLastTickExpectsNoAnswer) {
  BusRig r;
  io::JointMeasurement m;
  ASSERT_EQ(r.jb.pollStates(m), io::IoStatus::kOk);
  io::JointCommand c;
  c.episode = 4;
  c.tick = 0;
  c.last = true;  // a one-tick episode
  c.tau = kTau;
  ASSERT_EQ(r.jb.sendTorques(c), io::IoStatus::kOk);
  EXPECT_EQ(r.jb.pollStates(m), io::IoStatus::kTimeout) << "no tick follows the last";
  (void)r.drives.service(0);
  EXPECT_EQ(r.jb.resendTorques(c), io::IoStatus::kOk);  // a resend sends no second SYNC
  const std::uint64_t syncs = r.drives.counters().syncs;
  ASSERT_EQ(r.jb.beginEpisode(5, 0), io::IoStatus::kOk);
  (void)r.drives.service(0);
  EXPECT_EQ(r.drives.counters().syncs, syncs + 1);
  ASSERT_EQ(r.jb.pollStates(m), io::IoStatus::kOk);
  EXPECT_EQ(m.episode, 5u);
  EXPECT_EQ(m.tick, 0u);
  EXPECT_EQ(m.missing, 0u);
  // The SYNC counter ran on: the master's tick is 2 (SYNCs 0, 1, 2), not restarted.
  EXPECT_EQ(r.master.tick(), 2u);
  EXPECT_FALSE(r.jb.faulted());
}
