// The run-time assurance guard in the reference runner (full dynamics, the
// shipped scenario and flight table), SPEC §4 nominal episodes:
// - DLS as the primary (a good law) never switches, and the episode with
//   the guard on equals the one with it off to the bit (hash, steps, score);
// - the shipped policy ppo-s1: where the guard never switched, the episode
//   equals the one without it to the bit; where it did, every step flown
//   kept the true clearance (the monitor at the plant's state, target and
//   base pairs) above zero;
// - ppo-s1 with its output's sign flipped (a faulty policy) is caught and
//   flies without contact. The switch counts are printed (figures);
// - the runner's summary of the guard (EpisodeResult::rta, through
//   sim::guardLaw as syncarm mc builds it) is the guard's own report, and
//   its joint-limit truth is an observer's count over every tick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "fsw/gnc/rta_guidance.hpp"
#include "fsw/model/algorithms.hpp"
#include "sim/mc/policy_law.hpp"
#include "tests/unit/sim/mc/mc_fixtures.hpp"

namespace syncarm::sim {
namespace {

/// The guard's setup from the shipped flight table, switched on.
gnc::RtaSetup setupOn() {
  const config::FlightConfig& f = test::scenario().flight;
  gnc::RtaSetup s;
  s.clearance = f.clearance;
  s.params = f.rta;
  s.params.enabled = true;
  s.singularityThreshold = f.singularityThreshold;
  s.rateLimit = f.limits.jointRateCmd;
  return s;
}

/// The least true clearance over an episode (every agent step's end state).
class ClearanceWatch final : public EpisodeObserver {
 public:
  explicit ClearanceWatch(const model::RobotModel& m) : m_model(m), m_data(m) {
    EXPECT_EQ(m_mon.configure(m.n, test::scenario().flight.clearance), gnc::Status::kOk);
  }
  void onStep(const StepRecord&, const PlantState& s) override {
    model::forwardKinematics(m_model, m_data, s.q);
    model::Transform oMt;
    oMt.R = s.target.q.toRotationMatrix();
    gnc::ClearanceResult r;
    EXPECT_EQ(m_mon.check(m_model, m_data, oMt, r, gnc::kGroupTarget | gnc::kGroupBase),
              gnc::Status::kOk);
    least = std::min(least, r.clearance);
  }
  double least = 1e9;

 private:
  const model::RobotModel& m_model;
  model::RobotData m_data;
  gnc::ClearanceMonitor m_mon;
};

void expectSameEpisode(const EpisodeResult& a, const EpisodeResult& b) {
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.rewardSum, b.rewardSum);
  EXPECT_EQ(a.success.firstEntryTime, b.success.firstEntryTime);
}

TEST(RtaEpisode, DlsAsThePrimaryNeverSwitchesAndEqualsTheUnguardedEpisode) {
  const EpisodeConfig ec = test::episodeConfig();
  for (std::uint64_t i = 0; i < 2; ++i) {
    const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kNominal, 8675309, i);
    const auto alone = test::makeDls(ec);
    const auto primary = test::makeDls(ec), recovery = test::makeDls(ec);
    gnc::RtaGuidance rta(*primary, *recovery);
    ASSERT_EQ(rta.configure(ec.model, setupOn()), gnc::Status::kOk);
    EpisodeRunner a(ec), b(ec);
    const EpisodeResult off = a.run(s, *alone);
    const EpisodeResult on = b.run(s, rta);
    EXPECT_EQ(rta.report().toRecovery, 0u) << "episode " << i;
    EXPECT_EQ(rta.mode(), gnc::RtaMode::kPrimary);
    expectSameEpisode(off, on);
  }
}

TEST(RtaEpisode, TheShippedPolicyWithTheGuard) {
  const EpisodeConfig ec = test::episodeConfig();
  const auto net = loadPolicy("policy/images/ppo-s1.img", nullptr);
  for (std::uint64_t i = 0; i < 3; ++i) {
    const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kNominal, 8675309, i);
    const auto alone = makePolicyLaw(net), primary = makePolicyLaw(net);
    const auto recovery = test::makeDls(ec);
    gnc::RtaGuidance rta(*primary, *recovery);
    ASSERT_EQ(rta.configure(ec.model, setupOn()), gnc::Status::kOk);
    EpisodeRunner a(ec), b(ec);
    ClearanceWatch wOff(ec.model), wOn(ec.model);
    const EpisodeResult off = a.run(s, *alone, &wOff);
    const EpisodeResult on = b.run(s, rta, &wOn);
    const gnc::RtaReport& r = rta.report();
    std::printf(
        "ppo-s1 nominal %llu: switches to DLS %u, back %u, hold %u; least clearance "
        "off %.4f m, on %.4f m; success off %d on %d\n",
        static_cast<unsigned long long>(i), r.toRecovery, r.toPrimary, r.toHold, wOff.least,
        wOn.least, off.success.success ? 1 : 0, on.success.success ? 1 : 0);
    if (r.toRecovery == 0) {
      expectSameEpisode(off, on);
    } else {
      EXPECT_GT(wOn.least, 0.0) << "episode " << i;
    }
  }
}

/// The shipped network with its output's sign flipped (a faulty policy).
class Flipped final : public gnc::GuidanceLaw {
 public:
  explicit Flipped(std::unique_ptr<gnc::GuidanceLaw> law) : m_law(std::move(law)) {}
  void reset() override { m_law->reset(); }
  gnc::Status step(const gnc::GuidanceInput& in, gnc::ArmVector& cmd) override {
    const gnc::Status s = m_law->step(in, cmd);
    cmd = -cmd;
    return s;
  }

 private:
  std::unique_ptr<gnc::GuidanceLaw> m_law;
};

TEST(RtaEpisode, ASignFlippedPolicyWithTheGuardKeepsClear) {
  const EpisodeConfig ec = test::episodeConfig();
  const auto net = loadPolicy("policy/images/ppo-s1.img", nullptr);
  for (std::uint64_t i = 0; i < 2; ++i) {
    const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kNominal, 8675309, i);
    Flipped alone(makePolicyLaw(net)), primary(makePolicyLaw(net));
    const auto recovery = test::makeDls(ec);
    gnc::RtaGuidance rta(primary, *recovery);
    ASSERT_EQ(rta.configure(ec.model, setupOn()), gnc::Status::kOk);
    EpisodeRunner a(ec), b(ec);
    ClearanceWatch wOff(ec.model), wOn(ec.model);
    const EpisodeResult off = a.run(s, alone, &wOff);
    const EpisodeResult on = b.run(s, rta, &wOn);
    const gnc::RtaReport& r = rta.report();
    std::printf(
        "flipped nominal %llu: switches to DLS %u, back %u, hold %u; least clearance "
        "off %.4f m, on %.4f m; steps off %d on %d; success off %d on %d\n",
        static_cast<unsigned long long>(i), r.toRecovery, r.toPrimary, r.toHold, wOff.least,
        wOn.least, off.steps, on.steps, off.success.success ? 1 : 0, on.success.success ? 1 : 0);
    EXPECT_GT(wOn.least, 0.0) << "episode " << i;
    EXPECT_GE(r.toRecovery, 1u) << "a flipped policy is caught";
  }
}

TEST(RtaEpisode, TheRunnersSummaryIsTheGuardsReport) {
  EpisodeConfig ec = test::episodeConfig();
  ec.rta.params.enabled = true;
  const auto net = loadPolicy("policy/images/ppo-s1.img", nullptr);
  const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kNominal, 8675309, 0);
  const auto guarded = guardLaw(std::make_unique<Flipped>(makePolicyLaw(net)), ec);
  const auto* guard = dynamic_cast<const GuardedLaw*>(guarded.get());
  ASSERT_NE(guard, nullptr) << "guardLaw with rta on is the guard";
  EpisodeRunner run(ec);
  const EpisodeResult r = run.run(s, *guarded);
  const gnc::RtaReport& g = guard->rtaReport();
  EXPECT_TRUE(r.rta.guarded);
  EXPECT_EQ(r.rta.toRecovery, g.toRecovery);
  EXPECT_EQ(r.rta.toPrimary, g.toPrimary);
  EXPECT_EQ(r.rta.toHold, g.toHold);
  ASSERT_GE(r.rta.toRecovery, 1u);
  EXPECT_GE(r.rta.firstSwitchStep, 0);
  EXPECT_NE(r.rta.fired, 0u);
  // Each return to the policy came after at least the dwell on the recovery.
  EXPECT_GE(r.rta.recoverySteps, ec.rta.params.dwellSteps * r.rta.toPrimary);
  EXPECT_LE(r.rta.recoverySteps, static_cast<std::uint32_t>(r.steps));
  // Off: the policy alone, nothing counted.
  ec.rta.params.enabled = false;
  const auto alone = guardLaw(makePolicyLaw(net), ec);
  EXPECT_EQ(dynamic_cast<const GuardedLaw*>(alone.get()), nullptr);
  EpisodeRunner plain(ec);
  const EpisodeResult off = plain.run(s, *alone);
  EXPECT_FALSE(off.rta.guarded);
  EXPECT_EQ(off.rta.toRecovery + off.rta.recoverySteps + off.rta.fired, 0u);
}

/// Every tick's joint angles against the model's limits, counted apart.
class JointWatch final : public EpisodeObserver {
 public:
  explicit JointWatch(const model::RobotModel& m) : m_model(m) {}
  void onStep(const StepRecord&, const PlantState&) override {}
  void onTick(std::int64_t, const PlantState& s) override {
    bool out = false;
    for (int i = 0; i < m_model.n; ++i) {
      const model::JointLimits& l = m_model.limits[static_cast<std::size_t>(i) + 1];
      const double q = s.q.qm(i);
      out = out || q < l.lower || q > l.upper;
      least = std::min({least, q - l.lower, l.upper - q});
    }
    outside += out ? 1U : 0U;
  }
  std::uint32_t outside = 0;
  double least = 1e300;

 private:
  const model::RobotModel& m_model;
};

TEST(JointLimitTruth, CountsEveryTickBeyondALimitAsAnObserverDoes) {
  const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kNominal, 8675309, 1);
  for (const bool tight : {false, true}) {
    EpisodeConfig ec = test::episodeConfig();
    ec.stepsPerEpisode = 200;
    if (tight) {  // limits 0.02 rad either side of the initial angles: DLS leaves them
      const PlantState x0 = initialState(s, ec.model.n);
      for (int i = 0; i < ec.model.n; ++i) {
        ec.model.limits[static_cast<std::size_t>(i) + 1].lower = x0.q.qm(i) - 0.02;
        ec.model.limits[static_cast<std::size_t>(i) + 1].upper = x0.q.qm(i) + 0.02;
      }
    }
    const auto dls = test::makeDls(ec);
    EpisodeRunner run(ec);
    JointWatch w(ec.model);
    const EpisodeResult r = run.run(s, *dls, &w);
    EXPECT_EQ(r.jointLimits.ticksOutside, w.outside) << tight;
    EXPECT_EQ(r.jointLimits.minMargin, w.least) << tight;
    if (tight) {
      EXPECT_GT(r.jointLimits.ticksOutside, 0u);
      EXPECT_LT(r.jointLimits.minMargin, 0.0);
    } else {
      EXPECT_EQ(r.jointLimits.ticksOutside, 0u) << "the shipped limits are +-2 pi";
      EXPECT_GT(r.jointLimits.minMargin, 0.0);
    }
  }
}

}  // namespace
}  // namespace syncarm::sim
