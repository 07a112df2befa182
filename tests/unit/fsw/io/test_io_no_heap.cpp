// No heap in the flight process's steady state (SPEC §7, STYLE §4): after
// start(), the DDS-less flight rig allocates nothing over hundreds of ticks
// with the DLS law or the network as guidance, telecommands of every kind
// (accepted, rejected, resent, pings, a full upload + commit + swap), stale
// nav with its HOLD, and a new episode. The counter is shown to be live: a
// deliberate allocation in this binary is counted.
#include <gtest/gtest.h>

#include <memory>

#include "tests/support/alloc_counter.hpp"
#include "tests/unit/fsw/io/flight_rig.hpp"

namespace syncarm::io::test {
namespace {

using exec::Mode;
using exec::Status;
using syncarm::test::AllocationScope;
using Bytes = std::vector<std::uint8_t>;

TEST(IoNoHeap, TheCounterSeesADeliberateAllocation) {
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());
  AllocationScope scope;
  auto p = std::make_unique<std::array<char, 64>>();
  EXPECT_GE(scope.count(), 1u);
  EXPECT_NE(p, nullptr);
}

/// Drives the rig like the I/O thread through a busy mission segment.
class SteadyState {
 public:
  explicit SteadyState(FlightRig& rig) : m_rig(rig), m_x(gnc::test::nominalState(0.0)) {
    m_eeGoal = Eigen::Vector3d(0.3, 0.1, -2.0);  // somewhere for DLS to aim at
  }
  /// Sends every kind of telecommand, runs ~600 ticks. Allocates nothing itself.
  void run(const Bytes& image) {
    send(TcKind::kMode, 1);
    ticks(1, 0, 100);
    resendLast();  // the ground did not see the ack of seq 1
    send(TcKind::kPing, 0);
    m_tc.kind = 99;
    m_tc.seq = ++m_seq;
    (void)m_rig.send(m_tc);  // bad-kind
    send(TcKind::kMode, 7);  // bad-argument
    upload(image);
    send(TcKind::kCommit, 0);
    ticks(1, 100, 200);  // the swap at tick 120
    for (int i = 0; i < 5; ++i) ASSERT_EQ(m_rig.tick(nullptr), Status::kOk);  // stale: HOLD
    ticks(1, 200, 300);
    send(TcKind::kMode, 1);
    ticks(2, 0, 200);            // a new episode in SYNC
    send(TcKind::kRollback, 0);  // table-rejected or ok: either way no heap
    ticks(2, 200, 300);
  }

 private:
  void send(TcKind k, std::uint32_t arg0) {
    makeTc(m_tc, kRunId, ++m_seq, k, arg0);
    (void)m_rig.send(m_tc);  // the status is the telecommand tests' business
  }
  void resendLast() {  // of the MODE SYNC just sent
    makeTc(m_tc, kRunId, m_seq, TcKind::kMode, 1);
    (void)m_rig.send(m_tc);
  }
  void upload(const Bytes& img) {
    send(TcKind::kBeginUpload, static_cast<std::uint32_t>(img.size()));
    for (std::size_t at = 0; at < img.size(); at += 4096) {
      makeChunk(m_tc, kRunId, ++m_seq, img, at, std::min<std::size_t>(4096, img.size() - at));
      (void)m_rig.send(m_tc);
    }
  }
  void ticks(std::uint32_t episode, std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = from; k < to; ++k) {
      const NavFrame f = navFrame(m_x, episode, k, m_eeGoal);
      ASSERT_EQ(m_rig.tick(&f), Status::kOk);
    }
  }

  FlightRig& m_rig;
  gnc::RobotState m_x;
  Eigen::Vector3d m_eeGoal;
  syncarm_msg_Telecommand m_tc{};
  std::uint32_t m_seq = 0;
};

void steadyStateAllocatesNothing(Law law) {
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());
  auto rig = std::make_unique<FlightRig>();
  FlightRigConfig c;
  c.law = law;
  ASSERT_TRUE(rig->start(c));
  const Bytes image = syncarm::test::signedImage(syncarm::test::defaultSpec(11, 1));
  auto driver = std::make_unique<SteadyState>(*rig);
  std::uint64_t allocations = 0;
  {
    AllocationScope scope;
    driver->run(image);
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0u);
  // The segment did what it says (checked after the scope).
  EXPECT_EQ(rig->execTick(), 605u);
  EXPECT_EQ(rig->tables.activeVersion(), 1u);
  EXPECT_EQ(rig->status().episode, 2u);
  EXPECT_EQ(rig->ex.mode(), Mode::kSync);
  EXPECT_GE(rig->handler.accepted(), 6u);
  EXPECT_EQ(rig->handler.rejected(), 3u);  // bad-kind, bad-argument, rollback: no previous
  EXPECT_GT(rig->status().navStaleTicks, 0u);
}

TEST(IoNoHeap, FlightSteadyStateWithDlsGuidance) {
  steadyStateAllocatesNothing(Law::kDls);
}

TEST(IoNoHeap, FlightSteadyStateWithPolicyGuidance) {
  steadyStateAllocatesNothing(Law::kPolicy);
}

}  // namespace
}  // namespace syncarm::io::test
