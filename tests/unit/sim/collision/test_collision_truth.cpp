// The collision truth (sim/collision, sim/mc/clearance_tracker) against
// hand-computed cases: Eq. 15's tent with the target's face a known distance
// beyond the tool, a panel on a link (touching: ~0; overlapping: contact);
// the branch and bound (ordered by the flight monitor's bounds) gives FCL on
// every pair's minimum, place and per-step minima, to the bit, over short
// episodes; the contract's allowed self pair is not a contact; a contact ends the episode as
// `collision` in EpisodeRunner and in EpisodeTruth (the SIL's sim) alike;
// the collision truth leaves the state hash unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "fsw/model/algorithms.hpp"
#include "sim/collision/collision_truth.hpp"
#include "sim/mc/episode_truth.hpp"
#include "tests/unit/fsw/gnc/gnc_fixtures.hpp"
#include "tests/unit/sim/mc/mc_fixtures.hpp"

namespace syncarm::sim::test {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

using gnc::test::frameAlong;

std::size_t pairIndex(const CollisionTruth& t, int part, gnc::Obstacle o) {
  for (std::size_t k = 0; k < t.monitor().pairCount(); ++k) {
    const gnc::ClearancePair& p = t.monitor().pairs()[k];
    if (p.part == part && p.obstacle == o) return k;
  }
  ADD_FAILURE() << "no pair";
  return 0;
}

struct Tent {
  EpisodeConfig ec = episodeConfig();
  model::RobotData data{ec.model};
  CollisionTruth truth;
  Tent() {
    truth.configure(ec.model, ec.target, ec.clearance);
    model::Configuration q = model::Configuration::zero(ec.model);
    for (int i = 0; i < ec.model.n; ++i) q.qm[i] = scenario().nominalQm[static_cast<std::size_t>(i)];
    model::forwardKinematics(ec.model, data, q);
  }
};

TEST(CollisionTruth, ShippedGeometryIsTheMonitorsContractSoTheSearchIsBounded) {
  Tent t;
  EXPECT_TRUE(t.truth.bounded());
  EXPECT_EQ(t.truth.monitor().pairCount(), 50u);
  EXPECT_EQ(t.truth.partName(2), "link3");
  EXPECT_EQ(t.truth.partName(7), "tool");
  // Eq. 15's tent folds link 5 back over link 3 at 30 deg around the 0.2 m
  // link 4, so their 0.06 m cylinders overlap at the elbow: the contract's
  // allowed pair (fsw/gnc/README.md), not in the table. Every self pair
  // left is clear, by FCL.
  model::Transform far;
  far.p = Eigen::Vector3d(0, 0, 100);
  const TruthClearance c = t.truth.check(t.ec.model, t.data, far);
  EXPECT_FALSE(c.contact);
  for (std::size_t k = 0; k < t.truth.monitor().pairCount(); ++k) {
    const gnc::ClearancePair& p = t.truth.monitor().pairs()[k];
    EXPECT_FALSE(p.obstacle == gnc::Obstacle::kLink && p.part == 2 && p.other == 4);
    EXPECT_GT(t.truth.pairDistance(k), 0.0) << k;
  }
  // With the pair put back (no allowed pairs), FCL finds the overlap.
  gnc::ClearanceGeometry all = t.ec.clearance;
  all.allowedSelfCount = 0;
  CollisionTruth every;
  every.configure(t.ec.model, t.ec.target, all);
  const TruthClearance e = every.check(t.ec.model, t.data, far);
  EXPECT_TRUE(e.contact);
  EXPECT_EQ(e.pair.part, 2);
  EXPECT_EQ(e.pair.other, 4);
}

TEST(CollisionTruth, TentWithTheTargetFaceAtAKnownDistanceBeyondTheTool) {
  Tent t;
  const Vector3d tip = t.data.oMee.p, x = t.data.oMee.R.col(0);
  const std::size_t toolBody = pairIndex(t.truth, t.ec.model.n, gnc::Obstacle::kTargetBody);
  for (double d : {0.03, 0.10, 0.20, 0.40, 1.0}) {
    // z_T along x_EE: the tool's flat end is parallel to the -z_T face, d
    // away; the panels (y_T) along Z_B, out of the tent's plane (X_B-Y_B).
    model::Transform oMt;
    const Vector3d y = (Vector3d::UnitZ() - Vector3d::UnitZ().dot(x) * x).normalized();
    oMt.R.col(0) = y.cross(x);
    oMt.R.col(1) = y;
    oMt.R.col(2) = x;
    oMt.p = tip + (d + 0.5 * t.ec.target.height) * x;
    const TruthClearance c = t.truth.check(t.ec.model, t.data, oMt);
    EXPECT_NEAR(t.truth.pairDistance(toolBody), d, 1e-5) << d;
    // Every target pair is at least d away (the tool and link 7 end at the
    // tip, both flat over the face); the group's nearest is FCL's, and a pair
    // FCL did not run on keeps a bound above it.
    double targetMin = 1e300;
    std::size_t nearest = 0;
    for (std::size_t k = 0; k < t.truth.monitor().pairCount(); ++k) {
      if (gnc::ClearanceMonitor::groupOf(t.truth.monitor().pairs()[k]) == gnc::kGroupTarget &&
          t.truth.pairDistance(k) < targetMin)
        targetMin = t.truth.pairDistance(k), nearest = k;
    }
    EXPECT_NEAR(targetMin, d, 1e-5) << d;
    EXPECT_TRUE(t.truth.pairRefined(nearest)) << d;
    EXPECT_LE(c.distance, t.truth.pairDistance(toolBody));
  }
}

/// The target placed so that the +y_T panel's face lies `gap` from link 3's
/// axis midpoint along a normal of the axis (gap < radius: overlap).
model::Transform panelOnLink3(const Tent& t, double gap) {
  const Vector3d a = t.data.oMi[3].p, b = t.data.oMi[4].p, mid = 0.5 * (a + b);
  const Vector3d axis = (b - a).normalized();
  const Vector3d n = frameAlong(axis).col(0);  // perpendicular to the link
  model::Transform oMt;
  oMt.R = frameAlong(n);  // the panel's thin axis z_T along n
  const PanelGeometry& p = t.ec.target.panels[0].yFrom > 0 ? t.ec.target.panels[0] : t.ec.target.panels[1];
  const Vector3d centreT(0.0, 0.5 * (p.yFrom + p.yTo), 0.0);
  oMt.p = mid + (gap + 0.5 * p.thickness) * n - oMt.R * centreT;
  return oMt;
}

TEST(CollisionTruth, LinkCylinderTouchingAPanelIsAtZeroAndOverlapIsContact) {
  Tent t;
  const std::size_t k = pairIndex(t.truth, 2, gnc::Obstacle::kPanelPlus);
  const double r = t.ec.clearance.linkRadius;
  (void)t.truth.check(t.ec.model, t.data, panelOnLink3(t, r + 0.05));
  EXPECT_NEAR(t.truth.pairDistance(k), 0.05, 1e-5);
  (void)t.truth.check(t.ec.model, t.data, panelOnLink3(t, r));  // touching
  EXPECT_NEAR(t.truth.pairDistance(k), 0.0, 1e-5);
  const TruthClearance c = t.truth.check(t.ec.model, t.data, panelOnLink3(t, r - 0.01));
  EXPECT_EQ(t.truth.pairDistance(k), 0.0);
  EXPECT_TRUE(c.contact);
  EXPECT_EQ(c.distance, 0.0);
}

/// Feeds a runner's ticks and steps to an EpisodeTruth, as the SIL's sim does.
class TruthFeed final : public EpisodeObserver {
 public:
  TruthFeed(const EpisodeConfig& ec, EpisodeTruth& truth) : m_ec(ec), m_truth(truth) {}
  void onTick(std::int64_t tick, const PlantState& s) override {
    if (tick > 0) m_truth.tick(s, static_cast<double>(tick) * m_ec.controlPeriod);
  }
  void onStep(const StepRecord& r, const PlantState& s) override { done = m_truth.endOfStep(s), last = r; }
  bool done = false;
  StepRecord last;

 private:
  const EpisodeConfig& m_ec;
  EpisodeTruth& m_truth;
};

TEST(CollisionTruth, ContactEndsTheEpisodeAsCollisionInTheRunnerAndTheSimTruth) {
  EpisodeConfig ec = episodeConfig();
  ec.target.height = 9.6;  // the body reaches z_T = -4.8: through the arm and the base
  const ScenarioSample sample = sampleEpisode(scenario(), Campaign::kNominal, 1, 0);
  auto dls = makeDls(ec);
  EpisodeRunner runner(ec);
  EpisodeTruth truth(ec);
  (void)runner.reset(sample);  // run() resets again: the same initial state
  truth.reset(sample, runner.plantState());
  TruthFeed feed(ec, truth);
  const EpisodeResult r = runner.run(sample, *dls, &feed);
  EXPECT_TRUE(r.terminatedCollision);
  EXPECT_FALSE(r.terminatedSingular);
  EXPECT_FALSE(r.success.success);
  EXPECT_EQ(r.steps, 1);  // contact at t = 0: the episode ends with its first step
  EXPECT_TRUE(r.clearance.contact);
  EXPECT_EQ(r.clearance.contactT, 0.0);
  EXPECT_EQ(r.clearance.minClearance, 0.0);
  EXPECT_TRUE(feed.done);
  EXPECT_TRUE(feed.last.collision);
  const EpisodeResult& s = truth.result();
  EXPECT_TRUE(s.terminatedCollision);
  EXPECT_FALSE(s.success.success);
  EXPECT_EQ(s.clearance.minClearance, r.clearance.minClearance);
  EXPECT_STREQ(s.clearance.part.data(), r.clearance.part.data());
  EXPECT_STREQ(s.clearance.body.data(), r.clearance.body.data());
  EXPECT_EQ(s.hash, r.hash);
}

TEST(CollisionTruth, ASelfContactEndsTheEpisodeAndAnAllowedPairDoesNot) {
  EpisodeConfig ec = episodeConfig();
  ec.stepsPerEpisode = 5;
  EpisodeConfig strict = ec;
  strict.clearance.allowedSelfCount = 0;  // links 3 and 5 in the table
  // Episode 1 of seed 7 starts with links 3 and 5 overlapping at the J4 fold.
  const ScenarioSample sample = sampleEpisode(scenario(), Campaign::kNominal, 7, 1);
  auto g1 = makeDls(ec), g2 = makeDls(strict);
  EpisodeRunner r1(ec), r2(strict);
  const EpisodeResult a = r1.run(sample, *g1), b = r2.run(sample, *g2);
  EXPECT_FALSE(a.clearance.contact);
  EXPECT_FALSE(a.terminatedCollision);
  EXPECT_EQ(a.steps, 5);
  EXPECT_GT(a.clearance.groupMin[2], 0.0);
  EXPECT_TRUE(b.terminatedCollision);
  EXPECT_TRUE(b.clearance.selfContact);
  EXPECT_EQ(b.steps, 1);
  EXPECT_EQ(b.clearance.contactT, 0.0);
  EXPECT_EQ(b.clearance.groupMin[2], 0.0);
  EXPECT_STREQ(b.clearance.part.data(), "link3");
  EXPECT_STREQ(b.clearance.body.data(), "link5");
}

TEST(CollisionTruth, BranchAndBoundEqualsFclOnEveryPairToTheBit) {
  EpisodeConfig bounded = episodeConfig();
  bounded.stepsPerEpisode = 20;  // 600 ticks
  EpisodeConfig every = bounded;
  every.truthSearch = TruthSearch::kEveryPair;  // FCL on all 50 pairs, every tick
  EpisodeConfig off = bounded;
  off.collisionTruth = false;
  for (std::uint64_t i = 0; i < 2; ++i) {
    const ScenarioSample sample = sampleEpisode(scenario(), Campaign::kNominal, 7, i);
    struct Steps final : EpisodeObserver {
      std::vector<double> min;
      void onStep(const StepRecord& r, const PlantState&) override { min.push_back(r.minClearance); }
    } a, b;
    auto g1 = makeDls(bounded), g2 = makeDls(every), g3 = makeDls(off);
    EpisodeRunner r1(bounded), r2(every), r3(off);
    const EpisodeResult x = r1.run(sample, *g1, &a), y = r2.run(sample, *g2, &b), z = r3.run(sample, *g3);
    EXPECT_EQ(x.clearance.minClearance, y.clearance.minClearance) << i;
    EXPECT_EQ(x.clearance.t, y.clearance.t) << i;
    EXPECT_STREQ(x.clearance.part.data(), y.clearance.part.data());
    EXPECT_STREQ(x.clearance.body.data(), y.clearance.body.data());
    EXPECT_EQ(x.clearance.groupMin, y.clearance.groupMin);
    EXPECT_EQ(a.min, b.min);  // every step's minimum
    EXPECT_LT(x.clearance.fclCalls * 5, y.clearance.fclCalls) << "the bounds save FCL calls";
    std::printf("episode %llu: min %.6f m (%s vs %s), FCL calls bounded %llu, every pair %llu\n",
                static_cast<unsigned long long>(i), x.clearance.minClearance, x.clearance.part.data(),
                x.clearance.body.data(), static_cast<unsigned long long>(x.clearance.fclCalls),
                static_cast<unsigned long long>(y.clearance.fclCalls));
    // The collision truth reads the state only: the same bits with it off.
    EXPECT_EQ(x.hash, z.hash);
    EXPECT_EQ(y.hash, z.hash);
    EXPECT_FALSE(z.terminatedCollision);
  }
}

}  // namespace
}  // namespace syncarm::sim::test
