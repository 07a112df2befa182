// The full in-process mission through the executive (controller, DLS
// guidance, plant in lockstep):
//   - its trajectory hash, step count and success report equal, bit for bit,
//     those of sim/mc's EpisodeRunner driven on the same LET schedule, for
//     the same seed, in one thread and one thread per group;
//   - the same with the flight NN engine as the guidance law;
//   - HOLD freezes the arm while the base keeps synchronizing;
//   - zero heap allocations over >= 10,000 ticks after start().
// Runs from the repository root (ctest sets the working directory).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fsw/app/let_reference.hpp"
#include "fsw/app/lockstep_mission.hpp"
#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"
#include "sim/mc/policy_guidance.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace syncarm::test {
namespace {

using exec::Threading;

const sim::ScenarioConfig& scenario() {
  static const sim::ScenarioConfig cfg = sim::loadScenarioConfig("sim/models/scenario.json");
  return cfg;
}

const sim::EpisodeConfig& episodeConfig() {
  static const sim::EpisodeConfig ec = [] {
    model::RobotModel m;
    const model::LoadResult r = model::loadUrdfFile(scenario().urdfPath.c_str(), m);
    EXPECT_TRUE(r.ok()) << r.message.data();
    return sim::makeEpisodeConfig(scenario(), m, sim::Campaign::kNominal);
  }();
  return ec;
}

std::unique_ptr<gnc::DlsGuidance> makeDls() {
  auto g = std::make_unique<gnc::DlsGuidance>();
  gnc::DlsParams p;
  p.rateLimit = episodeConfig().limits.jointRateCmd;
  EXPECT_EQ(g->configure(episodeConfig().model, p), gnc::Status::kOk);
  return g;
}

std::string threadingName(const ::testing::TestParamInfo<Threading>& info) {
  return info.param == Threading::kSingle ? "Single" : "PerGroup";
}

class MissionVsReference : public ::testing::TestWithParam<Threading> {};

TEST_P(MissionVsReference, FullEpisodeIsBitIdentical) {
  const sim::ScenarioSample sample = sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 7, 0);
  const int steps = episodeConfig().stepsPerEpisode;  // 1400 steps = 420 s = 42,000 ticks
  auto dlsRef = makeDls();
  const app::ReferenceResult ref = app::runLetReference(episodeConfig(), *dlsRef, sample, steps);

  auto dls = makeDls();
  auto mission = std::make_unique<app::LockstepMission>(episodeConfig(), *dls);
  ASSERT_EQ(mission->configure(GetParam()), exec::Status::kOk);
  ASSERT_EQ(mission->start(sample), exec::Status::kOk);
  mission->runSteps(steps);
  const app::MissionResult r = mission->finish();

  EXPECT_EQ(r.steps, ref.steps);
  EXPECT_EQ(r.hash, ref.hash);
  EXPECT_EQ(r.terminatedSingular, ref.terminatedSingular);
  EXPECT_EQ(r.success.success, ref.success.success);
  EXPECT_EQ(r.success.firstEntryTime, ref.success.firstEntryTime);
  EXPECT_EQ(r.success.longestInside, ref.success.longestInside);
  EXPECT_EQ(r.success.final.rAx, ref.success.final.rAx);
  EXPECT_EQ(r.success.final.theta, ref.success.final.theta);
  EXPECT_EQ(r.ticks, static_cast<std::uint64_t>(r.steps) * 30u);
  EXPECT_EQ(r.finalMode, exec::Mode::kSync);
  // Not vacuous: DLS synchronizes (SPEC §4.1: inside 5 cm / 5 deg for >= 30 s),
  // and it enters early: the 500-episode nominal campaign's latest first entry
  // is 33.3 s (docs/results/dls), so 40 s leaves room for the LET delay.
  EXPECT_TRUE(r.success.success);
  EXPECT_GT(r.success.firstEntryTime, 0.0);
  EXPECT_LT(r.success.firstEntryTime, 40.0);
  EXPECT_GE(r.success.longestInside, 30.0);
  std::printf(
      "[ info ] mission: %d steps, success %d, first entry %.1f s, longest %.1f s, "
      "final r_ax %.4f r_tx %.4f m theta %.3f rad, hash %016llx\n",
      r.steps, r.success.success, r.success.firstEntryTime, r.success.longestInside,
      r.success.final.rAx, r.success.final.rTx, r.success.final.theta,
      static_cast<unsigned long long>(r.hash));
}

INSTANTIATE_TEST_SUITE_P(Threading, MissionVsReference,
                         ::testing::Values(Threading::kSingle, Threading::kPerGroup),
                         threadingName);

TEST(LetSchedule, MattersToTheBits) {
  // The comparison is not vacuous: the runner's own zero-delay run() (guidance
  // command applied in the step it was computed for) gives a different
  // trajectory from the LET schedule the executive imposes.
  const sim::ScenarioSample sample = sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 7, 0);
  auto dls = makeDls();
  const app::ReferenceResult let = app::runLetReference(episodeConfig(), *dls, sample, 100);
  sim::EpisodeConfig shortEc = episodeConfig();
  shortEc.stepsPerEpisode = 100;
  sim::EpisodeRunner runner(shortEc);
  const sim::EpisodeResult zeroDelay = runner.run(sample, *dls);
  EXPECT_EQ(zeroDelay.steps, let.steps);
  EXPECT_NE(zeroDelay.hash, let.hash);
}

TEST(MissionModes, HoldFreezesTheArmWhileTheBaseKeepsSynchronizing) {
  const sim::ScenarioSample sample = sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 7, 0);
  auto dls = makeDls();
  auto mission = std::make_unique<app::LockstepMission>(episodeConfig(), *dls);
  ASSERT_EQ(mission->configure(Threading::kPerGroup), exec::Status::kOk);
  ASSERT_EQ(mission->start(sample), exec::Status::kOk);
  const model::VectorJ qm0 = mission->plantState().q.qm;
  mission->runSteps(40);  // 12 s of SYNC: the arm moves toward the goal
  const model::VectorJ qmSync = mission->plantState().q.qm;
  ASSERT_EQ(mission->commandMode(exec::Mode::kHold), exec::Status::kOk);
  mission->runSteps(30);  // 9 s: the PD (wn 1.6 rad/s, zeta 0.4) settles onto the frozen qm*
  const model::VectorJ qmHold = mission->plantState().q.qm;
  mission->runSteps(50);  // 15 s of HOLD
  const sim::PlantState& s = mission->plantState();
  const app::MissionResult r = mission->finish();
  EXPECT_EQ(r.finalMode, exec::Mode::kHold);
  const double moved = (qmSync - qm0).norm(), drift = (s.q.qm - qmHold).norm();
  std::printf("[ info ] SYNC moved the arm %.4f rad; 15 s of HOLD moved it %.2e rad\n", moved,
              drift);
  EXPECT_GT(moved, 1e-3);
  EXPECT_LT(drift, 0.01 * moved);
  // The base keeps synchronizing: w0 stays at [wT + w_err, 0, 0] (Eq. 14/16).
  EXPECT_NEAR(s.u(0), sample.spinRate + sample.spinError, 1e-3);
  EXPECT_NEAR(s.u(1), 0.0, 1e-3);
  EXPECT_NEAR(s.u(2), 0.0, 1e-3);
}

TEST(MissionPolicy, NetworkGuidanceIsBitIdenticalAndAllocatesNothing) {
  // The flight NN engine selected as the guidance law, with a random
  // 32-300-300-300-14 network in a signed image: the bits, not the skill, are
  // under test here (the shipped policy's skill: docs/results/policy).
  const auto bytes = signedImage(defaultSpec(5));
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("syncarm_app_policy-" + std::to_string(getpid()) + ".img"))
          .string();  // per process: ctest -j runs the tests side by side
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  const auto net = sim::loadPolicy(path, nullptr);
  const sim::ScenarioSample sample = sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 11, 0);
  sim::PolicyGuidance refLaw(net), law(net);
  const app::ReferenceResult ref = app::runLetReference(episodeConfig(), refLaw, sample, 400);
  auto mission = std::make_unique<app::LockstepMission>(episodeConfig(), law);
  ASSERT_EQ(mission->configure(Threading::kPerGroup), exec::Status::kOk);
  ASSERT_EQ(mission->start(sample), exec::Status::kOk);
  // Every thread has started before the scope opens (a sanitizer runtime
  // allocates at a thread's start): 4 steps cover every group's first release.
  mission->runSteps(4);
  std::uint64_t allocations = 0;
  {
    AllocationScope scope;
    mission->runSteps(396);  // 11,880 ticks
    allocations = scope.count();
  }
  const app::MissionResult r = mission->finish();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(r.steps, ref.steps);
  EXPECT_EQ(r.hash, ref.hash);
}

TEST(MissionZeroHeap, TenThousandTicksAllocateNothing) {
  ASSERT_TRUE(allocCounterIsLive());
  const sim::ScenarioSample sample = sim::sampleEpisode(scenario(), sim::Campaign::kNominal, 3, 0);
  auto dls = makeDls();
  auto mission = std::make_unique<app::LockstepMission>(episodeConfig(), *dls);
  ASSERT_EQ(mission->configure(Threading::kPerGroup), exec::Status::kOk);
  ASSERT_EQ(mission->start(sample), exec::Status::kOk);
  mission->runSteps(4);  // every thread started (see above)
  std::uint64_t allocations = 0;
  {
    AllocationScope scope;
    mission->runSteps(334);  // 10,020 ticks
    allocations = scope.count();
  }
  const app::MissionResult r = mission->finish();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(r.ticks, 10'140u);  // 4 + 334 steps
}

}  // namespace
}  // namespace syncarm::test
