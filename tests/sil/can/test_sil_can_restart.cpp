// Processes that die (issue 15, item 4), on the CAN joint path: the bridge
// (syncarm-bridge, the seven drives) SIGKILLed at a seeded random tick, then
// started again. Seed: SYNCARM_RESTART_SEED (default 15), printed.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>

#include "fsw/app/gnc_ports.hpp"
#include "tests/sil/dds/sil_fixture.hpp"

namespace syncarm::test {
namespace {

using Proc = SilPair::Proc;

/// Pumps telemetry (a PING each 50 ms) until a HOLD frame, up to `timeoutS`;
/// returns it, or a frame with seq 0.
syncarm_msg_Telemetry awaitHold(SilPair& p, double timeoutS) {
  const double t0 = nowS();
  while (nowS() - t0 < timeoutS) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    (void)p.ground().command(static_cast<std::uint8_t>(io::TcKind::kPing));
    for (const syncarm_msg_Telemetry& t : p.ground().telemetry())
      if (t.mode == 2) return t;
  }
  return syncarm_msg_Telemetry{};
}

// Above any stall of a loaded host (a stale tick changes the result):
// SilPair::kRestartStaleMs.
constexpr int kStaleMs = SilPair::kRestartStaleMs;
constexpr std::uint32_t kSteps = 20;

/// After a bridge restart (boot-up, then the next episode's NMT start): a
/// first short episode, the FSW still in HOLD (latched), lets the master see
/// the drives answer; then SYNC, and the next episode equals the quantized
/// reference to the bit.
void runAfterBridgeRestart(SilPair& p) {
  std::size_t mark = p.ground().telemetry().size();
  p.ground().startEpisode(9, 0, 1);
  ASSERT_EQ(p.finish().state, 2);
  ASSERT_GT(p.ground().telemetry().size(), mark);
  const syncarm_msg_Telemetry w = p.ground().telemetry().back();
  std::printf("warm-up episode, last frame: tick %u mode %u hold reason %u joint_faults 0x%02x\n",
              w.episode_tick, w.mode, w.hold_reason, w.joint_faults);
  EXPECT_EQ(w.mode, 2) << "the HOLD of the loss lasts until commanded away";
  EXPECT_EQ(w.joint_faults, 0U) << "the new drives answered: no fault left";
  mark = p.ground().telemetry().size();
  p.start(9, sim::Campaign::kNominal, kSteps);
  const syncarm_msg_EpisodeStatus s2 = p.finish();
  ASSERT_EQ(s2.state, 2);
  expectStatusEqualsReference(
      s2, referenceRun(9, sim::Campaign::kNominal, kSteps, {}, canJointQuantization()));
  ASSERT_GT(p.ground().telemetry().size(), mark);
  const syncarm_msg_Telemetry& last = p.ground().telemetry().back();
  EXPECT_EQ(last.mode, 1);
  EXPECT_EQ(last.joint_faults, 0U);
  EXPECT_EQ(last.nav_stale, p.ground().telemetry()[mark].nav_stale) << "a stale tick";
  EXPECT_EQ(last.nav_age, 0U);
  EXPECT_EQ(last.episode_tick, kSteps * 30);
}

TEST(SilCanRestart,
     BridgeKilledAtARandomTickHoldsWithinTheStaleBoundAndARestartedBridgeRunsTheReference) {
  std::mt19937_64 rng = restartRng(11);
  SilPair p("dls", "", ground::JointPath{}, kStaleMs);
  p.start(3, sim::Campaign::kNominal, 200);
  const KillPoint kp = killInEpisode(p, Proc::kBridge, rng);
  const std::uint32_t after = kp.after, seenTick = kp.seenTick;
  const int delayMs = kp.delayMs;
  const double killedAtS = kp.killedAtS;
  ASSERT_GT(seenTick, 0U);
  // In lockstep a dead bridge stops the clock: the sim never gets tick k's
  // joint torques and resends tick k; the FSW answers with BaseWrench(k) but
  // gets no fresh tick, so it sends no SYNC and its drive-lost count (2
  // SYNCs) cannot run. Its stale clock does: HOLD nav-stale at the 4th tick
  // without fresh nav, 4 x --stale-timeout-ms after the last fresh tick.
  // Where the kill lands decides the rest:
  //  - after the drives answered tick k (the bridge waits for SYNC(k+1)):
  //    the FSW's SYNC(k+1) goes unanswered; no further tick is fresh;
  //  - after the bridge published the torques of tick k, before it answered
  //    SYNC(k+1) (it waits for the sim's step: most kills): the sim sends
  //    tick k+1, the FSW holds its nav and collects the drives' answers for
  //    --tpdo-wait-ms (2 s), longer than the stale timeout, so stale ticks
  //    run in that window; then tick k+1 is delivered, every joint missing
  //    (fresh nav: nav_age back to 0), and its SYNC(k+2) goes unanswered
  //    too. Once the master counted two unanswered SYNCs a stale tick names
  //    the bus: HOLD joint-bus, no later than the nav-stale bound.
  // The HOLD frame is the HOLD tick's (a periodic frame due on that tick is
  // this one), so each reason has its nav_age; nav_stale counts the stale
  // ticks since boot, those in the collection window included: counted in
  // executive ticks against the episode's first frame.
  const syncarm_msg_Telemetry hold = awaitHold(p, 30.0);
  const double holdAfterS = nowS() - killedAtS;
  ASSERT_NE(hold.seq, 0U) << "no HOLD frame after the bridge was killed";
  const syncarm_msg_Telemetry start = p.ground().telemetry().front();
  ASSERT_EQ(start.mode, 1);
  ASSERT_EQ(start.episode_tick, 0U);
  EXPECT_EQ(hold.nav_stale - start.nav_stale, staleTicksBetween(start, hold));
  if (hold.hold_reason == static_cast<std::uint8_t>(app::HoldReason::kJointBus)) {
    EXPECT_NE(hold.joint_faults, 0U) << "joint-bus HOLD without a fault bit";
    EXPECT_GE(hold.nav_age, 1U);
    EXPECT_LE(hold.nav_age, 4U);
  } else {
    EXPECT_EQ(hold.hold_reason, static_cast<std::uint8_t>(app::HoldReason::kNavStale));
    EXPECT_EQ(hold.nav_age, 4U);
  }
  EXPECT_GE(hold.episode_tick, seenTick);
  // The sim gives the tick up after SimOptions::abortNs (20 s): aborted.
  const syncarm_msg_EpisodeStatus s = p.finish();
  const double abortAfterS = nowS() - killedAtS;
  EXPECT_EQ(s.state, 3) << "aborted";
  EXPECT_EQ(s.tick, hold.episode_tick) << "the tick whose joint torques never came";
  std::printf(
      "bridge killed %d ms after the status of tick %u (after %u): last fresh tick %u; "
      "HOLD frame (reason %u, nav_age %u, nav_stale %u, joint_faults 0x%02x, joint_missing %u) "
      "%.2f s after the kill (bound 4 x %d ms); sim aborted tick %u after %u resends, "
      "%.1f s after the kill\n",
      delayMs, seenTick, after, hold.episode_tick, hold.hold_reason, hold.nav_age, hold.nav_stale,
      hold.joint_faults, hold.joint_missing, holdAfterS, kStaleMs, s.tick, s.resends, abortAfterS);
  p.restart(Proc::kBridge);
  runAfterBridgeRestart(p);
}

}  // namespace
}  // namespace syncarm::test
