// The telemetry component (fsw/app/telemetry_task.*): fillTelemetry maps
// every GNC and executive field to its Telemetry field (docs/icd/dds.md) and
// leaves the I/O side's fields alone; holdReason's precedence (a command,
// then control's request, then guidance's, then the executive's watchdog,
// deadline miss, overrun); the task frames what it latched at its release
// (LET: control's status of the tick before). The run-time assurance
// fields: tests/unit/fsw/app/test_guidance_rta.cpp.
#include <gtest/gtest.h>

#include <cstring>

#include "tests/unit/fsw/app/core_rig.hpp"

namespace syncarm::app::test {
namespace {

ControlStatus distinctControl() {
  ControlStatus c;
  c.episode = 11;
  c.episodeTick = 12;
  c.navAge = 13;
  c.navStaleTicks = 14;
  c.holdRequest = 15;
  c.satBaseTorque = 16;
  c.satBaseForce = 17;
  c.satJointTorque = 18;
  c.satComponents = 19;
  return c;
}

GuidanceStatus distinctGuidance() {
  GuidanceStatus g;
  g.episode = 21;
  g.guidanceFaults = 22;
  g.imageVersion = 23;
  g.imageSwitchTick = 24;
  g.holdRequest = 25;
  g.inside = 26;
  g.guidance = 27;
  g.rAx = 0.28;
  g.rTx = 0.29;
  g.theta = 0.30;
  g.sigmaMin = 0.31;
  g.firstEntry = 0.32;
  g.longestInside = 0.33;
  g.totalInside = 0.34;
  g.rta = {1, 2, 35, 36, 37, 38, 39, 0.40, 0.41, 0.42, 0.43};
  return g;
}

exec::ExecTelemetry distinctExec(std::uint32_t groups) {
  exec::ExecTelemetry e{};
  e.tick = 41;
  e.mode = static_cast<std::uint32_t>(exec::Mode::kHold);
  e.groupCount = groups;
  e.eventsStored = 43;
  e.eventsSuppressed = 44;
  for (std::size_t i = 0; i < e.groups.size(); ++i) {
    const auto b = static_cast<std::uint32_t>(100 * (i + 1));
    e.groups[i] = {b + 1,
                   b + 2,
                   b + 3,
                   b + 4,
                   b + 5,
                   b + 6,
                   static_cast<std::int32_t>(b + 7),
                   static_cast<std::int32_t>(b + 8),
                   static_cast<std::int32_t>(b + 9)};
  }
  return e;
}

/// A frame whose every byte is 0xA5, so an untouched field shows.
syncarm_msg_Telemetry marked() {
  syncarm_msg_Telemetry t;
  std::memset(&t, 0xA5, sizeof(t));
  return t;
}

TEST(FillTelemetry, MapsEveryGncAndExecutiveField) {
  const syncarm_msg_Telemetry m = marked();
  syncarm_msg_Telemetry t = m;
  fillTelemetry(distinctControl(), distinctGuidance(), distinctExec(4), t);
  EXPECT_EQ(t.exec_tick, 41u);
  EXPECT_EQ(t.mode, 2u);
  EXPECT_EQ(t.episode, 11u);  // control's episode: the one commanded now
  EXPECT_EQ(t.episode_tick, 12u);
  EXPECT_EQ(t.nav_age, 13u);
  EXPECT_EQ(t.nav_stale, 14u);
  EXPECT_EQ(t.sat_base_torque, 16u);
  EXPECT_EQ(t.sat_base_force, 17u);
  EXPECT_EQ(t.sat_joint_torque, 18u);
  EXPECT_EQ(t.sat_components, 19u);
  EXPECT_EQ(t.guidance_faults, 22u);
  EXPECT_EQ(t.image_version, 23u);
  EXPECT_EQ(t.image_switch_tick, 24u);
  EXPECT_EQ(t.inside, 26u);
  EXPECT_EQ(t.guidance, 27u);
  EXPECT_EQ(t.r_ax, 0.28);
  EXPECT_EQ(t.r_tx, 0.29);
  EXPECT_EQ(t.theta, 0.30);
  EXPECT_EQ(t.sigma_min, 0.31);
  EXPECT_EQ(t.first_entry, 0.32);
  EXPECT_EQ(t.longest_inside, 0.33);
  EXPECT_EQ(t.total_inside, 0.34);
  EXPECT_EQ(t.rta_enabled, 1u);
  EXPECT_EQ(t.rta_mode, 2u);
  EXPECT_EQ(t.rta_fired, 35u);
  EXPECT_EQ(t.rta_to_recovery, 36u);
  EXPECT_EQ(t.rta_to_primary, 37u);
  EXPECT_EQ(t.rta_to_hold, 38u);
  EXPECT_EQ(t.rta_pair, 39u);
  EXPECT_EQ(t.rta_clearance_margin_m, 0.40);
  EXPECT_EQ(t.rta_sigma_margin, 0.41);
  EXPECT_EQ(t.rta_joint_margin_rad, 0.42);
  EXPECT_EQ(t.rta_rate_margin_rad_s, 0.43);
  EXPECT_EQ(t.events_stored, 43u);
  EXPECT_EQ(t.events_suppressed, 44u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto b = static_cast<std::int32_t>(100 * (i + 1));
    EXPECT_EQ(t.exec_mean_us[i], b + 7) << i;
    EXPECT_EQ(t.exec_max_us[i], b + 8) << i;
    EXPECT_EQ(t.overruns[i], static_cast<std::uint32_t>(b + 3)) << i;
    EXPECT_EQ(t.deadline_misses[i], static_cast<std::uint32_t>(b + 4)) << i;
  }
  // The I/O side's fields (TelemetryOutput::publish) are left as they were.
  EXPECT_EQ(t.run_id, m.run_id);
  EXPECT_EQ(t.seq, m.seq);
  EXPECT_EQ(t.hold_reason, m.hold_reason);
  EXPECT_EQ(t.nav_rejected, m.nav_rejected);
  EXPECT_EQ(t.joint_rejected, m.joint_rejected);
  EXPECT_EQ(t.joint_missing, m.joint_missing);
  EXPECT_EQ(t.joint_faults, m.joint_faults);
  EXPECT_EQ(t.tc_accepted, m.tc_accepted);
  EXPECT_EQ(t.tc_rejected, m.tc_rejected);
}

TEST(FillTelemetry, GroupsBeyondTheExecutivesCountAreZero) {
  syncarm_msg_Telemetry t = marked();
  fillTelemetry(distinctControl(), distinctGuidance(), distinctExec(2), t);
  for (std::size_t i = 0; i < 4; ++i) {
    const bool have = i < 2;
    const auto b = static_cast<std::int32_t>(100 * (i + 1));
    EXPECT_EQ(t.exec_mean_us[i], have ? b + 7 : 0) << i;
    EXPECT_EQ(t.exec_max_us[i], have ? b + 8 : 0) << i;
    EXPECT_EQ(t.overruns[i], have ? static_cast<std::uint32_t>(b + 3) : 0u) << i;
    EXPECT_EQ(t.deadline_misses[i], have ? static_cast<std::uint32_t>(b + 4) : 0u) << i;
  }
}

struct HoldRow {
  exec::Mode mode;
  bool commanded;
  HoldReason control, guidance;
  std::uint64_t watchdogTrips, deadlineMisses;
  HoldReason want;
};

TEST(HoldReasonTable, FollowsThePrecedenceTable) {
  using exec::Mode;
  using R = HoldReason;
  constexpr HoldRow kRows[] = {
      {Mode::kSync, true, R::kNavStale, R::kNoPolicy, 1, 1, R::kNone},  // not holding: none
      {Mode::kStandby, true, R::kNavStale, R::kNoPolicy, 1, 1, R::kNone},
      {Mode::kHold, true, R::kNavStale, R::kNoPolicy, 1, 1, R::kCommand},    // a command first
      {Mode::kHold, false, R::kNavStale, R::kNoPolicy, 1, 1, R::kNavStale},  // then control
      {Mode::kHold, false, R::kJointBus, R::kNone, 0, 0, R::kJointBus},
      {Mode::kHold, false, R::kNone, R::kNoPolicy, 1, 1, R::kNoPolicy},  // then guidance
      {Mode::kHold, false, R::kNone, R::kGuidanceFault, 0, 0, R::kGuidanceFault},
      {Mode::kHold, false, R::kNone, R::kNone, 1, 1, R::kWatchdog},  // then the executive
      {Mode::kHold, false, R::kNone, R::kNone, 0, 1, R::kDeadlineMiss},
      {Mode::kHold, false, R::kNone, R::kNone, 0, 0, R::kOverrun},
  };
  for (const HoldRow& r : kRows) {
    exec::GroupHealth h;
    h.watchdogTrips = r.watchdogTrips;
    h.deadlineMisses = r.deadlineMisses;
    const HoldReason got = holdReason(r.mode, r.commanded, static_cast<std::uint8_t>(r.control),
                                      static_cast<std::uint8_t>(r.guidance), h);
    EXPECT_EQ(got, r.want) << "mode " << exec::toString(r.mode) << " commanded " << r.commanded
                           << " control " << int(r.control) << " guidance " << int(r.guidance)
                           << " watchdog " << r.watchdogTrips << " misses " << r.deadlineMisses;
  }
}

TEST(TelemetryTask, FramesTheStatusLatchedAtItsRelease) {
  auto rig = std::make_unique<CoreRig>();
  ASSERT_TRUE(rig->start(RigConfig{}));
  const gnc::RobotState x = gnc::test::nominalState(0.0);
  const std::uint64_t release = 107;  // SPEC §7 telemetry group: every 100 ticks, offset 7
  for (std::uint32_t k = 0; k <= release; ++k) ASSERT_EQ(rig->tick(x, 1, k), exec::Status::kOk);
  ASSERT_EQ(rig->core.executive.waitForJob(exec::kTelemetry, 1'000'000'000), exec::Status::kOk);
  const syncarm_msg_Telemetry& t = rig->core.telemetry.pending();
  EXPECT_EQ(t.exec_tick, release);
  EXPECT_EQ(t.episode, 1u);
  EXPECT_EQ(t.episode_tick, release - 1);  // control's output of tick 106, visible at 107
  EXPECT_EQ(t.image_switch_tick, 0xFFFFFFFFu);
  syncarm_msg_Telemetry want = t;
  fillTelemetry(rig->core.controlStatus.published(), rig->core.guidanceStatus.published(),
                rig->core.executive.telemetryPort().published(), want);
  EXPECT_EQ(std::memcmp(&want, &t, sizeof(t)), 0) << "not what the ports held at the release";
}

}  // namespace
}  // namespace syncarm::app::test
