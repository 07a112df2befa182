// The guidance component (fsw/app/guidance_task.*, with the network law of
// fsw/gnc/policy_guidance.*) in a FlightCore, against SPEC §6-§9 and the
// flight table's LET rule (fsw/exec/rate_group_table.hpp): it runs at
// executive ticks 0 mod 30 exactly and its RateCommand (and mode request)
// becomes visible exactly D ticks later; a committed policy takes over at
// a guidance release, not before, and the network then computes the command
// (the flight engine on that image); the network with no image -> HOLD
// no-policy; the RTA guard's kHold -> HOLD rta; a failing law -> zero
// command, fault counter, event; the score
// in GuidanceStatus equals a gnc::EpisodeScorer fed the same errors.
#include <gtest/gtest.h>

#include "fsw/app/app_events.hpp"
#include "fsw/gnc/episode_scorer.hpp"
#include "fsw/gnc/observation.hpp"
#include "fsw/gnc/singularity.hpp"
#include "fsw/nn/mlp.hpp"
#include "tests/unit/fsw/app/core_rig.hpp"
#include "tests/support/test_names.hpp"

namespace syncarm::app::test {
namespace {

using exec::Status;
using Bytes = std::vector<std::uint8_t>;

class GuidanceTest : public ::testing::Test {
 protected:
  void start(RigConfig c = {}) {
    m_rig = std::make_unique<CoreRig>();
    ASSERT_TRUE(m_rig->start(c));
    m_x = gnc::test::nominalState(0.0);
  }
  /// Fresh ticks [from, to) of `episode` at the state m_x.
  void run(std::uint32_t episode, std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = from; k < to; ++k) ASSERT_EQ(m_rig->tick(m_x, episode, k), Status::kOk);
  }
  template <typename T>
  std::vector<T> firstCalls(const std::array<T, CountingGuidance::kMaxCalls>& a) const {
    return {a.begin(), a.begin() + static_cast<long>(m_rig->stub.calls)};
  }

  std::unique_ptr<CoreRig> m_rig;
  gnc::RobotState m_x;
};

TEST_F(GuidanceTest, RunsAtExecutiveTicksZeroModThirtyOnly) {
  start();
  m_rig->command(Mode::kSync);
  for (int i = 0; i < 7; ++i) ASSERT_EQ(m_rig->idle(), Status::kOk);  // no call on idle frames
  run(1, 0, 100);                                                     // executive ticks 7..106
  EXPECT_EQ(firstCalls(m_rig->stub.execTicks), (std::vector<std::uint64_t>{30, 60, 90}));
  EXPECT_EQ(firstCalls(m_rig->stub.episodeTicks), (std::vector<std::uint32_t>{23, 53, 83}));
  EXPECT_EQ(m_rig->stub.resets, 1u);  // the episode's first release reset the law
}

class GuidanceLet : public GuidanceTest, public ::testing::WithParamInterface<std::uint32_t> {};

TEST_P(GuidanceLet, TheCommandOfRelease30nIsVisibleFromTick30nPlusDExactly) {
  const std::uint32_t d = GetParam();
  start({Law::kStub, d});
  m_rig->command(Mode::kSync);
  for (std::uint32_t k = 0; k < 130; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    const RateCommand& r = m_rig->core.rates.published();  // what a reader latches at k
    if (k < d) {
      ASSERT_EQ(r.valid, 0u) << "tick " << k;
      continue;
    }
    const std::uint32_t n = (k - d) / 30;  // the latest release with 30n + D <= k
    ASSERT_EQ(r.valid, 1u) << "tick " << k;
    ASSERT_EQ(r.episode, 1u);
    ASSERT_EQ(r.tick, 30 * n) << "tick " << k << ", D = " << d;
    const gnc::ArmVector want = CountingGuidance::commandOfCall(n);
    for (int i = 0; i < gnc::kArmJoints; ++i) {
      ASSERT_EQ(r.qmdot[static_cast<std::size_t>(i)], want(i)) << "tick " << k << " joint " << i;
    }
  }
}

TEST_P(GuidanceLet, ThePolicyWithNoImageHoldsWithReasonNoPolicyAtTickD) {
  const std::uint32_t d = GetParam();
  start({Law::kPolicy, d});
  ASSERT_EQ(m_rig->core.tableService.activeModel(), nullptr);  // booted with no image
  m_rig->command(Mode::kSync);
  for (std::uint32_t k = 0; k <= d; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    ASSERT_EQ(m_rig->mode(), k < d ? Mode::kSync : Mode::kHold) << "tick " << k;
  }
  EXPECT_EQ(m_rig->guidance().holdRequest, static_cast<std::uint8_t>(HoldReason::kNoPolicy));
  EXPECT_EQ(m_rig->guidance().guidanceFaults, 0u);  // not a guidance fault
  EXPECT_TRUE(m_rig->eventsWithId(events::kGuidanceFault).empty());
  const RateCommand& r = m_rig->core.rates.published();
  EXPECT_EQ(r.valid, 1u);
  for (double v : r.qmdot) EXPECT_EQ(v, 0.0);
}

INSTANTIATE_TEST_SUITE_P(GuidanceDeadlines, GuidanceLet, ::testing::Values(1u, 7u, 30u),
                         [](const auto& p) { return syncarm::test::prefixed("D", std::to_string(p.param)); });

TEST_F(GuidanceTest, AFailingLawIsAZeroCommandACountAndAnEvent) {
  start();
  m_rig->stub.failCall = 1;  // the release at tick 30
  m_rig->command(Mode::kSync);
  run(1, 0, 32);
  const RateCommand& r = m_rig->core.rates.published();  // release 30's, visible at 31
  ASSERT_EQ(r.tick, 30u);
  EXPECT_EQ(r.valid, 1u);
  for (double v : r.qmdot) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(m_rig->guidance().guidanceFaults, 1u);
  const std::vector<exec::Event> ev = m_rig->eventsWithId(events::kGuidanceFault);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].tick, 30u);
  EXPECT_EQ(ev[0].a0, static_cast<int>(gnc::Status::kSingular));
  EXPECT_EQ(ev[0].a1, 30);
  run(1, 32, 62);
  EXPECT_EQ(m_rig->mode(), Mode::kSync);  // a fault is not a HOLD
  EXPECT_EQ(m_rig->core.rates.published().qmdot[0], CountingGuidance::commandOfCall(2)(0));
}

// The run-time assurance guard's kHold (gnc::RtaGuidance: neither the
// policy's nor the recovery's command stays in the envelope): HOLD, reason
// rta, from the release's deadline; a zero command; not a guidance fault.
TEST_F(GuidanceTest, TheGuardsHoldStatusHoldsWithReasonRta) {
  start();
  m_rig->stub.failCall = 1;  // the release at tick 30
  m_rig->stub.failStatus = gnc::Status::kHold;
  m_rig->command(Mode::kSync);
  run(1, 0, 31);
  EXPECT_EQ(m_rig->mode(), Mode::kSync);
  run(1, 31, 32);  // D = 1: the request takes effect with the release's outputs
  EXPECT_EQ(m_rig->mode(), Mode::kHold);
  EXPECT_EQ(m_rig->guidance().holdRequest, static_cast<std::uint8_t>(HoldReason::kRta));
  EXPECT_EQ(m_rig->guidance().guidanceFaults, 0u);
  EXPECT_TRUE(m_rig->eventsWithId(events::kGuidanceFault).empty());
  const RateCommand& r = m_rig->core.rates.published();
  ASSERT_EQ(r.tick, 30u);
  for (double v : r.qmdot) EXPECT_EQ(v, 0.0);
}

/// The flight engine's action on state `x` with image `img` (the reference:
/// the image loaded apart from the table service, the SPEC §6 observation
/// rounded to float32), in rad/s.
gnc::ArmVector networkCommand(const Bytes& img, const model::RobotModel& m,
                              const gnc::RobotState& x, const NavFrame& f) {
  nn::ImageLayout layout;
  EXPECT_EQ(nn::parseLayout(img.data(), img.size(), layout), nn::ImageStatus::kOk);
  auto net = std::make_unique<nn::MlpModel>();
  nn::loadModel(img.data(), layout, *net);
  model::RobotData data(m);
  const gnc::EeState desired = readDesired(f);
  const gnc::Observation obs = gnc::buildObservation(x, gnc::measureEe(m, data, x), desired);
  std::array<float, nn::kObsDim> in{};
  for (std::size_t i = 0; i < nn::kObsDim; ++i)
    in[i] = static_cast<float>(obs(static_cast<Eigen::Index>(i)));
  nn::MlpData work;
  std::array<float, nn::kActionDim> out{};
  EXPECT_EQ(nn::evaluate(*net, work, in, out), nn::EvalStatus::kOk);
  gnc::ArmVector c;
  for (int i = 0; i < gnc::kArmJoints; ++i)
    c(i) = static_cast<double>(out[static_cast<std::size_t>(i)]);
  return c;
}

::testing::AssertionResult commands(const RateCommand& r, const gnc::ArmVector& c) {
  for (int i = 0; i < gnc::kArmJoints; ++i) {
    if (r.qmdot[static_cast<std::size_t>(i)] != c(i)) {
      return ::testing::AssertionFailure()
             << "joint " << i << ": " << r.qmdot[static_cast<std::size_t>(i)] << ", network "
             << c(i);
    }
  }
  return ::testing::AssertionSuccess();
}

TEST_F(GuidanceTest, ACommittedPolicyTakesOverAtAGuidanceReleaseAndNotBefore) {
  start({Law::kPolicy, 1});
  const Bytes a = syncarm::test::signedImage(syncarm::test::smallSpec(5, 2));
  const Bytes b = syncarm::test::signedImage(syncarm::test::smallSpec(6, 3));
  commitImage(m_rig->core.tableService, a);
  m_rig->command(Mode::kSync);
  run(1, 0, 31);  // the swap at release 0 precedes its law step: no HOLD
  ASSERT_EQ(m_rig->mode(), Mode::kSync);
  ASSERT_EQ(m_rig->guidance().imageSwitchTick, 0u);
  const NavFrame f = navFrame(m_x, 1, 30);
  EXPECT_TRUE(commands(m_rig->core.rates.published(), networkCommand(a, m_rig->model, m_x, f)));
  commitImage(m_rig->core.tableService, b);
  for (std::uint32_t k = 31; k < 60; ++k) {
    ASSERT_EQ(m_rig->tick(m_x, 1, k), Status::kOk);
    ASSERT_EQ(m_rig->core.tableService.activeVersion(), 2u)
        << "swapped before the release, tick " << k;
  }
  EXPECT_EQ(m_rig->guidance().imageVersion, 2u);
  ASSERT_EQ(m_rig->tick(m_x, 1, 60), Status::kOk);
  EXPECT_EQ(m_rig->core.tableService.activeVersion(), 3u);
  EXPECT_EQ(m_rig->guidance().imageVersion, 3u);
  EXPECT_EQ(m_rig->guidance().imageSwitchTick, 60u);
  EXPECT_EQ(m_rig->guidance().guidance, 1u);
  ASSERT_EQ(m_rig->tick(m_x, 1, 61), Status::kOk);  // release 60's command, D = 1
  const gnc::ArmVector byB = networkCommand(b, m_rig->model, m_x, f);
  EXPECT_FALSE(commands(m_rig->core.rates.published(), networkCommand(a, m_rig->model, m_x, f)));
  EXPECT_TRUE(commands(m_rig->core.rates.published(), byB));
}

/// A desired EE state `offset` m along x_B from the measured EE (same
/// attitude, same twist): r~_ax = offset, r~_tx = 0, theta~ = 0.
gnc::EeState desiredAt(const gnc::EeState& measured, const gnc::RobotState& x, double offset) {
  gnc::EeState d = measured;
  d.p += offset * (x.q.q0 * Eigen::Vector3d::UnitX());
  return d;
}

TEST_F(GuidanceTest, TheScoreIsAnEpisodeScorerFedTheErrorsAtEachRelease) {
  start();
  model::RobotData data(m_rig->model);
  const gnc::EeState measured = gnc::measureEe(m_rig->model, data, m_x);
  const double sigma = gnc::sigmaMin(gnc::armJacobian(data.Jee));
  gnc::ScorerConfig sc;  // SPEC §6 thresholds (5 cm, 5 deg), 30 ticks of 10 ms per step
  sc.stepsPerEpisode = 0x7FFFFFFF;
  gnc::EpisodeScorer ref;
  ASSERT_EQ(ref.configure(sc), gnc::Status::kOk);
  for (std::uint32_t k = 0; k < 600; ++k) {
    const std::uint32_t step = k / 30;
    const double offset = step >= 5 && step < 15 ? 0.01 : 0.20;  // inside for steps 5..14
    const gnc::EeState desired = desiredAt(measured, m_x, offset);
    NavFrame f = navFrame(m_x, 1, k);
    setDesired(f, desired);
    ASSERT_EQ(m_rig->tick(&f), Status::kOk);
    if (k % 30 != 0) continue;
    const gnc::EeErrors e = gnc::eeErrors(m_x.q.q0, measured, desired);
    bool inside = false;
    if (k == 0)
      ref.reset(e);
    else
      inside = ref.step(e, sigma).inside;
    const GuidanceStatus& g = m_rig->guidance();
    ASSERT_EQ(g.rAx, e.rAx) << "tick " << k;
    ASSERT_EQ(g.rTx, e.rTx);
    ASSERT_EQ(g.theta, e.theta);
    ASSERT_EQ(g.sigmaMin, sigma);
    ASSERT_EQ(g.inside, inside ? 1u : 0u) << "tick " << k;
    ASSERT_EQ(g.inside, k > 0 && offset < 0.05 ? 1u : 0u) << "tick " << k;  // SPEC §6
    ASSERT_EQ(g.firstEntry, ref.report().firstEntryTime);
    ASSERT_EQ(g.longestInside, ref.report().longestInside);
    ASSERT_EQ(g.totalInside, ref.report().totalInside);
  }
  EXPECT_NEAR(m_rig->guidance().longestInside, 10 * 0.3, 1e-12);  // steps 5..14
  EXPECT_NEAR(m_rig->guidance().firstEntry, 5 * 0.3, 1e-12);
}

}  // namespace
}  // namespace syncarm::app::test
