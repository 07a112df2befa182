// The SIL with the joint path over CAN (CAN-over-UDP through syncarm-bridge).
// The CAN path rounds the joint state and torque to the bus's counts
// (docs/icd/can.md § Scalings): the episode equals, bit for bit, the reference
// runner given the same rounding in its joint path, and it is close to the
// DDS SIL (= the exact reference) by what that rounding moves; against
// itself it is bit-identical (lockstep, same seed).
// Faults: each with its detection latency asserted in ticks.
#include <gtest/gtest.h>

#include <optional>
#include <thread>

#include "fsw/app/gnc_ports.hpp"
#include "tests/sil/dds/sil_fixture.hpp"
#include "tests/support/test_names.hpp"

namespace syncarm::test {
namespace {

ground::JointPath udpJoints(std::vector<std::string> extra = {}) {
  ground::JointPath p;
  p.bridgeExtra = std::move(extra);
  return p;
}

/// The first telemetry frame in HOLD (a copy: the ground appends to `tm` on
/// every later command, which moves its frames), or none.
std::optional<syncarm_msg_Telemetry> firstHold(const std::vector<syncarm_msg_Telemetry>& tm) {
  for (const syncarm_msg_Telemetry& t : tm)
    if (t.mode == 2) return t;
  return std::nullopt;
}

constexpr std::uint32_t kSteps = 300;  // 90 s of mission time, 9000 ticks

TEST(SilCan, UdpJointPathEqualsTheQuantizedReferenceToTheBit) {
  syncarm_msg_EpisodeStatus dds{}, can{};
  std::vector<syncarm_msg_Telemetry> tmCan;
  {
    SilPair p("dls", "#dds");
    p.start(1, sim::Campaign::kNominal, kSteps);
    dds = p.finish();
  }
  {
    SilPair p("dls", "#can", udpJoints());
    p.start(1, sim::Campaign::kNominal, kSteps);
    can = p.finish();
    tmCan = p.ground().telemetry();
    p.stop();
    EXPECT_NE(p.bridgeLog().find(" 0 unanswered SYNCs"), std::string::npos) << p.bridgeLog();
  }
  ASSERT_EQ(dds.state, 2);
  ASSERT_EQ(can.state, 2);
  // The reference runner with the bus's rounding in its joint path: the CAN
  // SIL (three processes, the lockstep over SYNC) is that, bit for bit.
  expectStatusEqualsReference(
      can, referenceRun(1, sim::Campaign::kNominal, kSteps, {}, canJointQuantization()));
  // And the exact reference is the DDS SIL.
  expectStatusEqualsReference(dds, referenceRun(1, sim::Campaign::kNominal, kSteps));
  std::printf("CAN - DDS: final r_ax %.3g m, r_tx %.3g m, theta %.3g rad, min sigma %.3g, "
              "reward %.3g, first entry %.3g s, total inside %.3g s\n",
              can.final_r_ax - dds.final_r_ax, can.final_r_tx - dds.final_r_tx,
              can.final_theta - dds.final_theta, can.min_sigma - dds.min_sigma,
              can.reward_sum - dds.reward_sum, can.first_entry - dds.first_entry,
              can.total_inside - dds.total_inside);
  EXPECT_EQ(can.steps, dds.steps);
  EXPECT_EQ(can.success, dds.success);
  EXPECT_EQ(can.entered, dds.entered);
  EXPECT_EQ(can.singular, dds.singular);
  EXPECT_NE(can.hash, dds.hash) << "the CAN path quantizes: bit equality would mean it was bypassed";
  // Quantization: 2^24 counts/rev (3.7e-7 rad, 3.7e-7 rad/s), 1e-6 N m. Over
  // 9000 closed-loop ticks it moves the metrics by far less than these bounds
  // (measured figures in docs/hil.md).
  EXPECT_NEAR(can.final_r_ax, dds.final_r_ax, 1e-4);
  EXPECT_NEAR(can.final_r_tx, dds.final_r_tx, 1e-4);
  EXPECT_NEAR(can.final_theta, dds.final_theta, 1e-4);
  EXPECT_NEAR(can.min_sigma, dds.min_sigma, 1e-4);
  EXPECT_NEAR(can.reward_sum, dds.reward_sum, 1e-3 * std::abs(dds.reward_sum) + 1e-6);
  EXPECT_NEAR(can.first_entry, dds.first_entry, 0.30 + 1e-9);  // at most one agent step
  EXPECT_NEAR(can.total_inside, dds.total_inside, 0.60 + 1e-9);
  ASSERT_FALSE(tmCan.empty());
  EXPECT_EQ(tmCan.back().mode, 1);  // SYNC throughout: no drive fault, no stale nav
  EXPECT_EQ(tmCan.back().nav_stale, 0U);
  EXPECT_EQ(tmCan.back().nav_rejected, 0U);
  EXPECT_EQ(tmCan.back().joint_rejected, 0U);
  EXPECT_EQ(tmCan.back().joint_missing, 0U);
  EXPECT_EQ(tmCan.back().joint_faults, 0U);
  EXPECT_EQ(tmCan.back().episode_tick, kSteps * 30);
}

TEST(SilCan, WholeStepDeadlineAndPolicyEqualTheQuantizedReference) {
  // The flight table variant D = 30 with DLS, and the policy under D = 1 and
  // D = 30, over the CAN joint path: each equals the runner with the bus's
  // rounding and the same D, bit for bit.
  constexpr std::uint32_t kD = 30;
  {
    SilPair p("dls", "#d30", udpJoints(), SilPair::kLockstepStaleMs, kD);
    p.start(2, sim::Campaign::kNominal, 200);
    const syncarm_msg_EpisodeStatus s = p.finish();
    ASSERT_EQ(s.state, 2);
    expectStatusEqualsReference(
        s, referenceRun(2, sim::Campaign::kNominal, 200, {}, canJointQuantization(), kD));
  }
  const std::vector<std::uint8_t> img = gentlePolicy(1);
  for (const std::uint32_t d : {exec::kDefaultGuidanceDeadline, kD}) {
    SilPair p("policy", "#policy-d" + std::to_string(d), udpJoints(), SilPair::kLockstepStaleMs, d);
    const syncarm_msg_TelecommandAck a = p.ground().upload(img);
    ASSERT_EQ(a.accepted, 1) << a.reason;
    p.start(3, sim::Campaign::kNominal, 200);
    const syncarm_msg_EpisodeStatus s = p.finish();
    ASSERT_EQ(s.state, 2);
    expectStatusEqualsReference(
        s, referenceRun(3, sim::Campaign::kNominal, 200, img, canJointQuantization(), d));
  }
}

TEST(SilCan, SameSeedTwiceOverUdpIsBitIdenticalAndASecondEpisodeRuns) {
  std::uint64_t state[2] = {0, 0}, tm[2] = {0, 0};
  for (int run = 0; run < 2; ++run) {
    SilPair p("dls", syncarm::test::prefixed("#", std::to_string(run)), udpJoints());
    p.start(11, sim::Campaign::kNominal, 100);
    const syncarm_msg_EpisodeStatus s = p.finish();
    ASSERT_EQ(s.state, 2);
    state[run] = s.hash;
    tm[run] = p.telemetryHash();
    if (run == 1) {
      // A second episode on the same bus: NMT start + SYNC open it again.
      p.ground().startEpisode(12, static_cast<std::uint8_t>(sim::Campaign::kSpinError), 50);
      const syncarm_msg_EpisodeStatus s2 = p.finish();
      ASSERT_EQ(s2.state, 2);
      EXPECT_EQ(s2.episode, 2U);
      EXPECT_EQ(p.ground().telemetry().back().mode, 1);
      EXPECT_EQ(p.ground().telemetry().back().episode_tick, 50U * 30);
    }
  }
  EXPECT_EQ(state[0], state[1]);
  EXPECT_EQ(tm[0], tm[1]);
}

std::uint8_t g_lastFaultBits = 0;  ///< joint_faults of the last holdTickWith's HOLD frame

/// Runs `steps` agent steps with a bridge fault; returns the first HOLD frame's
/// episode tick (or -1) and checks the reason.
long holdTickWith(const std::vector<std::string>& bridgeExtra, std::uint32_t steps,
                  std::string* bridgeLog = nullptr) {
  SilPair p("dls", "", udpJoints(bridgeExtra));
  p.start(3, sim::Campaign::kNominal, steps);
  const syncarm_msg_EpisodeStatus s = p.finish();
  EXPECT_EQ(s.state, 2) << "the FSW keeps answering in HOLD: the episode runs to its end";
  // Copied before stop(): its SHUTDOWN telecommand takes the telemetry still
  // in flight into the same vector (a frame that came after the episode's
  // status, as the last tick's can on a loaded host), and a reallocation
  // there left a pointer into the old storage dangling.
  const std::optional<syncarm_msg_Telemetry> h = firstHold(p.ground().telemetry());
  p.stop();
  if (bridgeLog != nullptr) *bridgeLog = p.bridgeLog();
  if (!h) return -1;
  EXPECT_EQ(h->hold_reason, static_cast<std::uint8_t>(app::HoldReason::kJointBus));
  EXPECT_NE(h->joint_faults, 0) << "the HOLD frame names the faulty drive or bus-off";
  g_lastFaultBits = h->joint_faults;
  std::printf("first HOLD frame: episode tick %u, hold reason %u\n", h->episode_tick,
              h->hold_reason);
  return static_cast<long>(h->episode_tick);
}

TEST(SilCanFaults, ADriveThatStopsPutsTheFswInHoldWithinTwoTicks) {
  // Node 3 answers nothing (no TPDO1, no heartbeat) from the SYNC of tick 150 on.
  const long hold = holdTickWith({"--fault", "silent", "--fault-node", "3", "--fault-tick", "150"}, 20);
  // TPDO1 missing at ticks 150 and 151: flagged in the 2nd, HOLD in force
  // from the next tick boundary (measured: the HOLD frame is tick 152).
  ASSERT_GE(hold, 151);
  EXPECT_LE(hold - 150, 2) << "first HOLD frame at tick " << hold;
  EXPECT_EQ(g_lastFaultBits, 1U << 2) << "drive 3";
}

TEST(SilCanFaults, AMutedHeartbeatPutsTheFswInHoldWithinOneAndAHalfPeriods) {
  // TPDO1s continue; the heartbeat (every 10 SYNCs) stops: consumer time 15 ticks.
  const long hold =
      holdTickWith({"--fault", "no-heartbeat", "--fault-node", "5", "--fault-tick", "150"}, 20);
  // The last heartbeat came at tick <= 150: lost 15 ticks after it, HOLD at
  // the next boundary (measured: tick 165).
  ASSERT_GE(hold, 150 + 6);  // not before the consumer time could run out
  EXPECT_LE(hold - 150, 15 + 1) << "first HOLD frame at tick " << hold;
  EXPECT_EQ(g_lastFaultBits, 1U << 4) << "drive 5";
}

TEST(SilCanFaults, TorqueBeyondTheDriveLimitIsRefusedByEmcyAndHolds) {
  // Drives limited to 0.05 N m: the DLS command of the first ticks exceeds it.
  std::string log;
  const long hold = holdTickWith({"--torque-limit", "0.05"}, 5, &log);
  // The first torque above the limit is that of tick D (= 1), the first tick
  // with guidance's command (ticks before it hold the initial pose). Its
  // RPDO1 is refused, its EMCY taken before SYNC(D + 1): flagged in tick
  // D + 1, HOLD from tick D + 2.
  ASSERT_GE(hold, 0) << "no HOLD";
  EXPECT_LE(hold, static_cast<long>(exec::kDefaultGuidanceDeadline) + 2);
  const auto at = log.find("torque commands refused");
  ASSERT_NE(at, std::string::npos) << log;
  EXPECT_EQ(log.find(" 0 torque commands refused"), std::string::npos) << log;
}

}  // namespace
}  // namespace syncarm::test

namespace syncarm::test {
namespace {

TEST(SilCanFaults, ABusOffTunneledFromTheBridgeHoldsInTheTickItArrives) {
  // An error frame with CAN_ERR_BUSOFF ahead of tick 150's TPDO1s: taken in
  // tick 150's collection, flagged there, HOLD from the next boundary.
  const long hold = holdTickWith({"--fault", "bus-off", "--fault-tick", "150"}, 20);
  ASSERT_GE(hold, 150);
  EXPECT_LE(hold - 150, 1) << "first HOLD frame at tick " << hold;
  EXPECT_EQ(g_lastFaultBits & 0x80, 0x80) << "bus-off";
}

TEST(SilCanFaults, AHoldOnATelemetryTickIsOneFrameFilledFromThatTick) {
  // Bus-off ahead of tick 106's TPDO1s: HOLD from tick 107, a telemetry
  // release (a first episode starts at executive tick 0). That tick sends one
  // frame, the HOLD tick's own: not the periodic frame of its release (tick
  // 106's status) stamped HOLD and then a second one.
  constexpr std::uint32_t kHoldTick = 107;
  ASSERT_TRUE(exec::isReleaseTick(exec::kFlightRateGroups[exec::kTelemetry], kHoldTick));
  SilPair p("dls", "", udpJoints({"--fault", "bus-off", "--fault-tick", "106"}));
  p.start(3, sim::Campaign::kNominal, 5);
  ASSERT_EQ(p.finish().state, 2);
  const std::vector<syncarm_msg_Telemetry> tm = p.ground().telemetry();
  ASSERT_FALSE(tm.empty());
  ASSERT_EQ(tm.front().exec_tick, 0U);
  const std::optional<syncarm_msg_Telemetry> h = firstHold(tm);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->exec_tick, kHoldTick);
  EXPECT_EQ(h->episode_tick, kHoldTick) << "the status of the tick before, stamped HOLD";
  EXPECT_EQ(h->hold_reason, static_cast<std::uint8_t>(app::HoldReason::kJointBus));
  std::size_t frames = 0;
  for (const syncarm_msg_Telemetry& t : tm) frames += t.exec_tick == kHoldTick ? 1 : 0;
  EXPECT_EQ(frames, 1U) << "frames of executive tick " << kHoldTick;
}

TEST(SilCanFaults, ABusGoneSilentWithoutErrorFramesHoldsWithinTwoTicks) {
  // Every drive silent from the SYNC of tick 150, no error frame: what a
  // bus-off behind real cannelloni looks like. Unanswered at 150 and 151:
  // declared silent in 151 (kBusSilentLimit = 2), HOLD from the next boundary.
  const long hold = holdTickWith({"--fault", "bus-silent", "--fault-tick", "150"}, 20);
  ASSERT_GE(hold, 151);
  EXPECT_LE(hold - 150, 2) << "first HOLD frame at tick " << hold;
  EXPECT_EQ(g_lastFaultBits, 0xFF) << "every drive and the bus bit: the bus, not one drive";
}

TEST(SilCanFaults, GarbageFramesAreIgnoredCountedAndChangeNothing) {
  // Every tick, three frames outside the subset (unknown COB-ID, a TPDO1 with
  // DLC 3, a 29-bit id) ahead of the drives' TPDO1s: same bits as a clean bus.
  constexpr std::uint32_t kGarbageSteps = 20;
  std::uint64_t hash[2] = {0, 0};
  std::uint32_t rejected[2] = {0, 0};
  for (int run = 0; run < 2; ++run) {
    SilPair p("dls", run == 0 ? "#clean" : "#garbage",
              udpJoints(run == 0 ? std::vector<std::string>{}
                                 : std::vector<std::string>{"--fault", "garbage"}));
    p.start(4, sim::Campaign::kNominal, kGarbageSteps);
    const syncarm_msg_EpisodeStatus s = p.finish();
    ASSERT_EQ(s.state, 2);
    hash[run] = s.hash;
    ASSERT_FALSE(p.ground().telemetry().empty());
    const syncarm_msg_Telemetry& t = p.ground().telemetry().back();
    EXPECT_EQ(t.mode, 1) << "garbage must not cause a HOLD";
    EXPECT_EQ(t.nav_rejected, 0U);
    EXPECT_EQ(t.joint_faults, 0U);
    rejected[run] = t.joint_rejected;
  }
  EXPECT_EQ(hash[0], hash[1]);
  EXPECT_EQ(rejected[0], 0U);
  EXPECT_EQ(rejected[1], 3U * (kGarbageSteps * 30 + 1)) << "3 per tick, ticks 0..600";
}

}  // namespace
}  // namespace syncarm::test
