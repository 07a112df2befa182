// The in-process episode: success of the DLS baseline on a nominal episode,
// bit-identical trajectories across runs, runners and job counts, the
// reset/step form equal to run(), and the singular termination.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/rng.hpp"
#include "tests/unit/sim/mc/mc_fixtures.hpp"

namespace syncarm::sim {
namespace {

TEST(Episode, DlsBaselineSucceedsOnANominalEpisode) {
  const EpisodeConfig ec = test::episodeConfig();
  EpisodeRunner runner(ec);
  auto dls = test::makeDls(ec);
  const EpisodeResult r =
      runner.run(sampleEpisode(test::scenario(), Campaign::kNominal, 1, 3), *dls);
  EXPECT_EQ(r.steps, 1400);
  EXPECT_FALSE(r.terminatedSingular);
  EXPECT_TRUE(r.success.success);
  EXPECT_GT(r.success.firstEntryTime, 0.0);
  EXPECT_LT(r.success.firstEntryTime, 219.0);  // the paper's worst first entry
  EXPECT_GE(r.success.longestInside, 30.0);
  EXPECT_LT(r.success.final.rAx, 1e-3);
  EXPECT_LT(r.success.final.rTx, 1e-3);
  EXPECT_LT(r.success.final.theta, 1e-3);
  ASSERT_EQ(r.posErr.size(), 1400U);
  EXPECT_LE(tightestPosition(r, 100, ec.thresholds.angle), 1e-3);
}

TEST(Episode, TrajectoryHashIsIdenticalAcrossRunsAndRunners) {
  const EpisodeConfig ec = test::episodeConfig(Campaign::kMismatch);
  const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kMismatch, 9, 2);
  EpisodeRunner a(ec), b(ec);
  auto ga = test::makeDls(ec), gb = test::makeDls(ec);
  const EpisodeResult r1 = a.run(s, *ga);
  const EpisodeResult r2 = a.run(s, *ga);  // the same runner, reused
  const EpisodeResult r3 = b.run(s, *gb);  // a fresh one
  EXPECT_EQ(r1.hash, r2.hash);
  EXPECT_EQ(r1.hash, r3.hash);
  EXPECT_EQ(r1.success.firstEntryTime, r3.success.firstEntryTime);
  const ScenarioSample other = sampleEpisode(test::scenario(), Campaign::kMismatch, 9, 3);
  EXPECT_NE(a.run(other, *ga).hash, r1.hash);
}

TEST(Episode, ResetStepFormReproducesRun) {
  const EpisodeConfig ec = test::episodeConfig(Campaign::kSpinError);
  const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kSpinError, 4, 0);
  EpisodeRunner a(ec), b(ec);
  auto ga = test::makeDls(ec), gb = test::makeDls(ec);
  const EpisodeResult whole = a.run(s, *ga);
  const StepRecord* rec = &b.reset(s);
  gb->reset();
  double rewardSum = 0.0;
  while (!rec->done) {
    const gnc::GuidanceInput in{rec->observation, b.measuredState(), b.desiredEe(), b.measuredEe(),
                                rec->t};
    gnc::ArmVector cmd;
    ASSERT_EQ(gb->step(in, cmd), gnc::Status::kOk);
    rec = &b.step(cmd);
    rewardSum += rec->reward;
  }
  EXPECT_EQ(b.hash(), whole.hash);
  EXPECT_EQ(rewardSum, whole.rewardSum);
  EXPECT_EQ(rec->step, whole.steps);
}

TEST(Episode, HashesDoNotDependOnTheJobCount) {
  EpisodeConfig ec = test::episodeConfig(Campaign::kSpinError);
  ec.stepsPerEpisode = 150;  // 45 s episodes keep the test fast
  CampaignSpec one{Campaign::kSpinError, 77, 6, 1, 2, 1};
  CampaignSpec three = one;
  three.jobs = 3;
  const CampaignResult r1 = runCampaign(test::scenario(), ec, one, test::makeDls);
  const CampaignResult r3 = runCampaign(test::scenario(), ec, three, test::makeDls);
  ASSERT_EQ(r1.episodes.size(), 6U);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(r1.episodes[i].hash, r3.episodes[i].hash) << i;
    EXPECT_EQ(r1.episodes[i].sample.seed, episodeSeed(77, i));
  }
  EXPECT_EQ(campaignHash(r1), campaignHash(r3));
  ASSERT_EQ(r3.series.size(), 2U);
  EXPECT_EQ(r3.series[1].size(), 150U);
  EXPECT_EQ(r1.series[1].back().errors.rAx, r3.series[1].back().errors.rAx);
}

TEST(TightestThresholds, HandComputedWindows) {
  EpisodeResult r;
  // position error per step (m) and angle error per step (rad)
  r.posErr = {0.5, 0.04, 0.02, 0.03, 0.01, 0.2, 0.005, 0.006};
  r.angErr = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  // 2-step windows with angle < 0.5: [0.04 0.02] 0.04, [0.02 0.03] 0.03, [0.03 0.01] 0.03,
  // [0.01 0.2] 0.2, ...; the windows with step 6 (angle 1.0) do not qualify.
  EXPECT_EQ(tightestPosition(r, 2, 0.5), 0.03);
  EXPECT_EQ(tightestPosition(r, 1, 0.5), 0.006);
  EXPECT_EQ(tightestPosition(r, 1, 2.0), 0.005);
  EXPECT_EQ(tightestPosition(r, 3, 0.5), 0.03);
  EXPECT_TRUE(std::isinf(tightestPosition(r, 9, 0.5)));
  // Angle with the position gate 0.1: steps 0 and 5 break the windows.
  r.angErr = {0.3, 0.2, 0.1, 0.05, 0.07, 0.0, 0.01, 0.02};
  EXPECT_EQ(tightestAngle(r, 2, 0.1), 0.02);
  EXPECT_EQ(tightestAngle(r, 4, 0.1), 0.2);
}

TEST(Episode, TerminatesEarlyOnASingularArm) {
  EpisodeConfig ec = test::episodeConfig();
  ec.singularityThreshold = 1e6;  // every configuration counts as singular
  EpisodeRunner runner(ec);
  auto dls = test::makeDls(ec);
  const EpisodeResult r =
      runner.run(sampleEpisode(test::scenario(), Campaign::kNominal, 1, 0), *dls);
  EXPECT_TRUE(r.terminatedSingular);
  EXPECT_EQ(r.steps, 1);
}

}  // namespace
}  // namespace syncarm::sim
