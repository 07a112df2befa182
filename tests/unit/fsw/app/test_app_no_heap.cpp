// No heap in the flight core's steady state (SPEC §7, STYLE §4): after
// start() and a 100-tick warm-up, a FlightCore driven as the I/O thread
// drives it — with the telecommand handler on its executive and table service
// (as the topology connects TelecommandInput) and the telemetry bookkeeping of
// each tick —
// allocates nothing over ~600 ticks with the DLS law or the network as
// guidance, and with the run-time assurance guard over the network or over
// a stub it switches out (its report into telemetry, its events):
// telecommands of every kind (accepted, rejected, resent, pings,
// a full upload + commit + swap, rollback), stale nav with its HOLD, an
// episode's end with idle ticks, and a new episode. The counter is shown to
// be live first: a deliberate allocation in this binary is counted.
#include <gtest/gtest.h>

#include <memory>

#include "fsw/app/app_events.hpp"
#include "fsw/io/telecommand.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/unit/fsw/app/core_rig.hpp"
#include "tests/unit/fsw/io/io_test_support.hpp"

namespace syncarm::app::test {
namespace {

using exec::Status;
using io::TcKind;
using io::test::kRunId;
using syncarm::test::AllocationScope;
using Bytes = std::vector<std::uint8_t>;
/// ns: a job not done in 1 s is hung (written without digit separators,
/// which toolchain/checks/check_sizes.py reads as a char literal).
constexpr std::int64_t kJobWaitNs = 1000000000;

TEST(AppNoHeap, TheCounterSeesADeliberateAllocation) {
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());
  AllocationScope scope;
  auto p = std::make_unique<std::array<char, 64>>();
  EXPECT_GE(scope.count(), 1u);
  EXPECT_NE(p, nullptr);
}

/// Plays the I/O thread through a busy mission segment. Allocates nothing itself.
class SteadyState {
 public:
  explicit SteadyState(CoreRig& rig)
      : m_rig(rig),
        m_handler(kRunId, rig.core.executive, rig.core.tableService, rig.core.eventLog) {
    m_x = gnc::test::nominalState(1.0 * gnc::test::kRadPerDeg);
  }
  /// 100 ticks of episode 1 in STANDBY: before the allocation scope.
  void warmUp() { ticks(1, 0, 100); }
  /// Every kind of telecommand, stale nav, an episode's end, a new one.
  void run(const Bytes& image) {
    send(TcKind::kMode, 1);
    ticks(2, 0, 100);
    send(TcKind::kMode, 1, m_seq);  // a resend: the ground did not see the ack
    send(TcKind::kPing, 0);
    send(static_cast<TcKind>(99), 0);  // bad-kind
    send(TcKind::kMode, 7);            // bad-argument
    upload(image);
    send(TcKind::kCommit, 0);
    ticks(2, 100, 200);  // the swap at the guidance release of executive tick 210
    for (int i = 0; i < 5; ++i) tick(nullptr);  // stale: HOLD
    ticks(2, 200, 299);
    ticks(2, 299, 300, kNavLastTick);
    for (int i = 0; i < 10; ++i) ASSERT_EQ(m_rig.idle(), Status::kOk);
    send(TcKind::kMode, 1);
    ticks(3, 0, 200);            // a new episode in SYNC
    send(TcKind::kRollback, 0);  // no previous image: table-rejected
    ticks(3, 200, 300);
  }
  const io::TelecommandHandler& handler() const { return m_handler; }
  const syncarm_msg_Telemetry& lastFrame() const { return m_tm; }

 private:
  void send(TcKind k, std::uint32_t arg0, std::uint32_t seq = 0) {
    io::test::makeTc(m_tc, kRunId, seq != 0 ? seq : ++m_seq, k, arg0);
    (void)m_handler.handle(m_tc, m_ack);  // the statuses are tests/unit/fsw/io's business
  }
  void upload(const Bytes& img) {
    send(TcKind::kBeginUpload, static_cast<std::uint32_t>(img.size()));
    for (std::size_t at = 0; at < img.size(); at += 4096) {
      io::test::makeChunk(m_tc, kRunId, ++m_seq, img, at,
                          std::min<std::size_t>(4096, img.size() - at));
      (void)m_handler.handle(m_tc, m_ack);
    }
  }
  void ticks(std::uint32_t episode, std::uint32_t from, std::uint32_t to, std::uint32_t flags = 0) {
    for (std::uint32_t k = from; k < to; ++k) {
      NavFrame f = navFrame(m_x, episode, k);
      f.flags = flags;
      f.eeP = {0.3, 0.1, -2.0};  // somewhere for DLS to aim at
      tick(&f);
    }
  }
  /// One tick and the telemetry bookkeeping after it (CoreLink::telemetry's calls).
  void tick(const NavFrame* f) {
    ASSERT_EQ(m_rig.tick(f), Status::kOk);
    FlightCore& c = m_rig.core;
    const HoldReason why =
        holdReason(c.executive.mode(), false, c.controlStatus.pending().holdRequest,
                   c.guidanceStatus.pending().holdRequest, c.executive.health(exec::kControl));
    if (exec::isReleaseTick(c.rateGroups[exec::kTelemetry], m_rig.execTick() - 1)) {
      ASSERT_EQ(c.executive.waitForJob(exec::kTelemetry, kJobWaitNs), Status::kOk);
      m_tm = c.telemetry.pending();
    }
    fillTelemetry(c.controlStatus.pending(), c.guidanceStatus.pending(),
                  c.executive.telemetryPort().published(), m_tm);
    stampTelemetry(c.executive.mode(), why, EdgeCounters{}, m_tm);
  }

  CoreRig& m_rig;
  io::TelecommandHandler m_handler;
  gnc::RobotState m_x;
  syncarm_msg_Telecommand m_tc{};
  syncarm_msg_TelecommandAck m_ack{};
  syncarm_msg_Telemetry m_tm{};
  std::uint32_t m_seq = 0;
};

/// The guard's part of the segment (checked after the scope).
void expectTheGuard(const CoreRig& rig, const syncarm_msg_Telemetry& last, Law law, bool rta) {
  EXPECT_EQ(rig.guidance().rta.enabled, rta ? 1u : 0u);
  EXPECT_EQ(last.rta_enabled, rta ? 1u : 0u);
  if (rta && law == Law::kStub) {  // the switch ran inside the scope, with its event
    EXPECT_EQ(rig.guidance().rta.toRecovery, 1u);
    EXPECT_EQ(last.rta_to_recovery, 1u);
    EXPECT_EQ(rig.eventsWithId(events::kRtaToRecovery).size(), 2u);  // episodes 2 and 3
  }
}

/// `rta`: the flight table's rta_enabled (with Law::kStub: a stub whose
/// command breaks the rate limit in the network's place inside the guard).
void steadyStateAllocatesNothing(Law law, bool rta = false) {
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());
  auto rig = std::make_unique<CoreRig>();
  ASSERT_TRUE(rig->start({law, 1, 3, rta}));
  rig->stub.useFixed = true;
  rig->stub.fixed = gnc::ArmVector::Zero();
  rig->stub.fixed(2) = 1.0;  // rad/s: out of range, the guard switches to DLS
  const Bytes image = syncarm::test::signedImage(syncarm::test::defaultSpec(11, 1));
  auto driver = std::make_unique<SteadyState>(*rig);
  driver->warmUp();
  std::uint64_t allocations = 0;
  {
    AllocationScope scope;
    driver->run(image);
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0u);
  // The segment did what it says (checked after the scope).
  EXPECT_EQ(rig->execTick(), 715u);
  EXPECT_EQ(rig->core.tableService.activeVersion(), 1u);
  EXPECT_EQ(rig->control().episode, 3u);
  EXPECT_EQ(rig->control().navStaleTicks, 5u);
  EXPECT_EQ(rig->mode(), Mode::kSync);
  EXPECT_GE(driver->handler().accepted(), 6u);
  EXPECT_EQ(driver->handler().rejected(), 3u);  // bad-kind, bad-argument, rollback
  EXPECT_EQ(rig->guidance().guidance, law == Law::kPolicy || rta ? 1u : 0u);
  EXPECT_EQ(rig->guidance().guidanceFaults, 0u);
  EXPECT_EQ(driver->lastFrame().episode, 3u);
  expectTheGuard(*rig, driver->lastFrame(), law, rta);
}

TEST(AppNoHeap, FlightCoreSteadyStateWithDlsGuidance) {
  steadyStateAllocatesNothing(Law::kDls);
}

TEST(AppNoHeap, FlightCoreSteadyStateWithPolicyGuidance) {
  steadyStateAllocatesNothing(Law::kPolicy);
}

TEST(AppNoHeap, FlightCoreSteadyStateWithTheGuardOverThePolicy) {
  steadyStateAllocatesNothing(Law::kPolicy, true);
}

TEST(AppNoHeap, FlightCoreSteadyStateWithTheGuardSwitchingToDls) {
  steadyStateAllocatesNothing(Law::kStub, true);
}

}  // namespace
}  // namespace syncarm::app::test
