// Every layer agrees to the bit with run-time assurance on (issue 28): the
// flight table with rta_enabled 1 (a copy of fsw/config/flight.cfg), the
// shipped policy ppo-s1 (signed with the test key) inside the guard with
// DLS its recovery, SPEC §4 nominal seed 3 episode 0, where the guard
// switches (fsw/gnc/README.md § Run-time assurance). The reference runner
// (sim/mc), the in-process lockstep mission (toolchain/cli/lockstep: the
// flight GNC components on the executive), the DDS SIL and the CAN SIL
// (against the runner with the bus's rounding) give the same state hash;
// the runner's guard switched at least once in the compared steps, and the
// FSW's telemetry shows the guard's switch counts, mode, fired bits and
// margins as the runner's guard has them after the same law steps.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/gnc/rta_guidance.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"
#include "sim/mc/policy_law.hpp"
#include "tests/sil/dds/sil_fixture.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"
#include "toolchain/cli/lockstep/lockstep_run.hpp"

namespace syncarm::test {
namespace {

constexpr std::uint64_t kSeed = 3;
constexpr sim::Campaign kCampaign = sim::Campaign::kNominal;
/// Agent steps compared: the first 60 (18 s), where the guard switches to
/// DLS at step 20 (the policy's error grew 20 steps in a row) and back after
/// the dwell (printed by the runner below). Seeds 1-40 searched for an
/// early switch: the others switch after step 1000, or not at all; 60
/// steps keep the test short in the sanitizer presets.
constexpr std::uint32_t kSteps = 60;
const char* const kImage = SYNCARM_SOURCE_DIR "/policy/images/ppo-s1.img";

const sim::ScenarioConfig& scenario() {
  static const sim::ScenarioConfig cfg =
      sim::loadScenarioConfig(SYNCARM_SOURCE_DIR "/sim/models/scenario.json");
  return cfg;
}

const model::RobotModel& robot() {
  static const model::RobotModel m = [] {
    model::RobotModel r;
    EXPECT_TRUE(model::loadUrdfFile(scenario().urdfPath.c_str(), r).ok());
    return r;
  }();
  return m;
}

/// The runner's config of the flight table with rta_enabled 1 (what the
/// FSW's table copy says), `steps` agent steps, joint path `joints`.
sim::EpisodeConfig rtaConfig(int steps, const sim::JointPathModel& joints) {
  sim::EpisodeConfig ec = sim::makeEpisodeConfig(
      scenario(), robot(), kCampaign, exec::flightRateGroups(exec::kDefaultGuidanceDeadline));
  ec.stepsPerEpisode = steps;
  ec.jointPath = joints;
  ec.rta.params.enabled = true;
  return ec;
}

/// ppo-s1 inside the guard, DLS the recovery, as syncarm-fsw builds it
/// (FlightCore::configureGnc; sim::guardLaw in the ground tools), with the
/// guard in reach so its report can be read.
class GuardedPolicy {
 public:
  explicit GuardedPolicy(const sim::EpisodeConfig& ec)
      : m_primary(sim::makePolicyLaw(net())), m_guard(*m_primary, m_dls) {
    gnc::DlsParams p;
    p.rateLimit = ec.limits.jointRateCmd;
    EXPECT_EQ(m_dls.configure(ec.model, p), gnc::Status::kOk);
    EXPECT_EQ(m_guard.configure(ec.model, ec.rta), gnc::Status::kOk);
  }
  gnc::RtaGuidance& law() { return m_guard; }
  static std::shared_ptr<const nn::MlpModel> net() {
    static const nn::TrustedKeys keys = trustedKeys();
    static const auto n = sim::loadPolicy(kImage, &keys);
    return n;
  }

 private:
  std::unique_ptr<gnc::GuidanceLaw> m_primary;
  gnc::DlsGuidance m_dls;
  gnc::RtaGuidance m_guard;
};

struct GuardedRun {
  sim::EpisodeResult result;
  gnc::RtaReport report;  ///< the guard's after the last law step
  int firstSwitch = -1;   ///< the agent step (1-based) of the first switch to DLS
  int firstReturn = -1;   ///< the agent step of the first return to the policy
};

/// Records the step of the guard's first switch and first return.
class SwitchWatch final : public sim::EpisodeObserver {
 public:
  SwitchWatch(const gnc::RtaGuidance& g, GuardedRun& r) : m_guard(g), m_run(r) {}
  void onStep(const sim::StepRecord&, const sim::PlantState&) override {
    ++m_step;
    const gnc::RtaReport& rep = m_guard.report();
    if (m_run.firstSwitch < 0 && rep.toRecovery > 0) m_run.firstSwitch = m_step;
    if (m_run.firstReturn < 0 && rep.toPrimary > 0) m_run.firstReturn = m_step;
  }

 private:
  const gnc::RtaGuidance& m_guard;
  GuardedRun& m_run;
  int m_step = 0;
};

/// The reference runner over `steps` agent steps.
GuardedRun runnerRun(int steps, const sim::JointPathModel& joints = {}) {
  const sim::EpisodeConfig ec = rtaConfig(steps, joints);
  GuardedPolicy g(ec);
  sim::EpisodeRunner runner(ec);
  GuardedRun r;
  SwitchWatch watch(g.law(), r);
  r.result = runner.run(sim::sampleEpisode(scenario(), kCampaign, kSeed, 0), g.law(), &watch);
  r.report = g.law().report();
  return r;
}

std::vector<std::uint8_t> imageBytes() {
  std::ifstream f(kImage, std::ios::binary);
  EXPECT_TRUE(f.good()) << kImage;
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// The FSW's last telemetry frame (the episode's end, filled from that
/// tick's jobs) shows the guard as the runner's after the same law steps:
/// the FSW's guidance also runs at the end tick 30 N, one law step more than
/// the N the runner's episode steps, so `after` is the runner's of N + 1.
void expectTelemetryShowsTheGuard(const syncarm_msg_Telemetry& t, const gnc::RtaReport& after) {
  EXPECT_EQ(t.episode_tick, kSteps * 30);
  EXPECT_EQ(t.rta_enabled, 1u);
  EXPECT_EQ(t.guidance, 1u);
  EXPECT_EQ(t.rta_mode, static_cast<std::uint8_t>(after.mode));
  EXPECT_EQ(t.rta_fired, after.primaryFired);
  EXPECT_EQ(t.rta_to_recovery, after.toRecovery);
  EXPECT_EQ(t.rta_to_primary, after.toPrimary);
  EXPECT_EQ(t.rta_to_hold, after.toHold);
  EXPECT_EQ(t.rta_clearance_margin_m, after.primary.clearance);
  EXPECT_EQ(t.rta_sigma_margin, after.primary.sigma);
  EXPECT_EQ(t.rta_joint_margin_rad, after.primary.joint);
  EXPECT_EQ(t.rta_rate_margin_rad_s, after.primary.rate);
  EXPECT_EQ(t.rta_pair, after.primary.pair);
  EXPECT_EQ(t.mode, 1u);  // SYNC throughout: the guard switched, it did not hold
}

/// One SIL episode of the policy with rta_enabled 1 on `joints`.
struct SilRun {
  syncarm_msg_EpisodeStatus status{};
  std::vector<syncarm_msg_Telemetry> telemetry;
};

SilRun silRun(const std::string& tag, const ground::JointPath& joints) {
  SilPair p("policy", tag, joints, SilPair::kLockstepStaleMs, exec::kDefaultGuidanceDeadline, true);
  const syncarm_msg_TelecommandAck a = p.ground().upload(imageBytes());
  EXPECT_EQ(a.accepted, 1) << a.reason;
  p.start(kSeed, kCampaign, kSteps);
  SilRun r;
  r.status = p.finish();
  r.telemetry = p.ground().telemetry();
  return r;
}

TEST(SilRta, RunnerLockstepAndDdsSilAgreeToTheBitWithTheGuardSwitching) {
  const GuardedRun ref = runnerRun(kSteps);
  const GuardedRun next = runnerRun(kSteps + 1);
  std::printf(
      "runner, rta on, ppo-s1 nominal %llu/0, %u steps: hash %016llx; switches to DLS "
      "%u (first at step %d), back %u (first at step %d), hold %u (after step %u: %u, "
      "%u, %u)\n",
      static_cast<unsigned long long>(kSeed), kSteps,
      static_cast<unsigned long long>(ref.result.hash), ref.report.toRecovery, ref.firstSwitch,
      ref.report.toPrimary, ref.firstReturn, ref.report.toHold, kSteps + 1, next.report.toRecovery,
      next.report.toPrimary, next.report.toHold);
  ASSERT_EQ(ref.result.steps, static_cast<int>(kSteps));
  ASSERT_GE(ref.report.toRecovery, 1u) << "the guard never switched: the comparison tests nothing";
  EXPECT_NE(ref.result.hash, [] {  // the guard changed the bits
    sim::EpisodeConfig ec = rtaConfig(kSteps, {});
    const auto alone = sim::makePolicyLaw(GuardedPolicy::net());
    sim::EpisodeRunner runner(ec);
    return runner.run(sim::sampleEpisode(scenario(), kCampaign, kSeed, 0), *alone).hash;
  }());

  // The in-process lockstep mission: the flight control and guidance tasks
  // on the executive with the same guard.
  {
    const sim::EpisodeConfig ec = rtaConfig(kSteps, {});
    GuardedPolicy g(ec);
    auto run = std::make_unique<lockstep::LockstepRun>(ec, g.law());
    ASSERT_EQ(run->configure(exec::Threading::kSingle), exec::Status::kOk);
    ASSERT_EQ(run->start(sim::sampleEpisode(scenario(), kCampaign, kSeed, 0)), exec::Status::kOk);
    run->runSteps(static_cast<int>(kSteps));
    const lockstep::LockstepResult r = run->finish();
    EXPECT_EQ(r.steps, ref.result.steps);
    EXPECT_EQ(r.hash, ref.result.hash) << "lockstep mission vs runner";
    EXPECT_EQ(r.success.firstEntryTime, ref.result.success.firstEntryTime);
    EXPECT_EQ(r.minSigma, ref.result.minSigma);
    EXPECT_EQ(r.finalMode, exec::Mode::kSync);
  }

  // The DDS SIL: syncarm-fsw with the table copy, the image uploaded.
  const SilRun dds = silRun("#dds", SilPair::ddsJoints());
  ASSERT_EQ(dds.status.state, 2) << "episode aborted";
  expectStatusEqualsReference(dds.status, ref.result);
  ASSERT_FALSE(dds.telemetry.empty());
  expectTelemetryShowsTheGuard(dds.telemetry.back(), next.report);
}

TEST(SilRta, CanSilEqualsTheQuantizedRunnerToTheBitWithTheGuardSwitching) {
  const sim::JointPathModel can = canJointQuantization();
  const GuardedRun ref = runnerRun(kSteps, can);
  const GuardedRun next = runnerRun(kSteps + 1, can);
  std::printf("runner (CAN rounding), rta on: hash %016llx; switches to DLS %u, back %u, hold %u\n",
              static_cast<unsigned long long>(ref.result.hash), ref.report.toRecovery,
              ref.report.toPrimary, ref.report.toHold);
  ASSERT_GE(ref.report.toRecovery, 1u) << "the guard never switched: the comparison tests nothing";
  ground::JointPath joints;  // CAN-over-UDP through syncarm-bridge
  const SilRun r = silRun("#can", joints);
  ASSERT_EQ(r.status.state, 2) << "episode aborted";
  expectStatusEqualsReference(r.status, ref.result);
  ASSERT_FALSE(r.telemetry.empty());
  expectTelemetryShowsTheGuard(r.telemetry.back(), next.report);
  EXPECT_EQ(r.telemetry.back().joint_faults, 0u);
}

}  // namespace
}  // namespace syncarm::test
