// Integration-step convergence: halving the RK4 step (2 substeps per 10 ms
// tick, torque still held per tick) moves the EE at 420 s by < 1 mm.

#include <gtest/gtest.h>

#include "tests/unit/sim/mc/mc_fixtures.hpp"

namespace syncarm::sim {
namespace {

/// Records the EE position (in I) after every agent step.
class EeTrace final : public EpisodeObserver {
 public:
  explicit EeTrace(const EpisodeRunner& r) : m_runner(r) {}
  void onStep(const StepRecord&, const PlantState&) override {
    p.push_back(m_runner.measuredEe().p);
  }
  std::vector<Eigen::Vector3d> p;

 private:
  const EpisodeRunner& m_runner;
};

TEST(StepConvergence, HalvingTheStepMovesTheEeByLessThanAMillimetre) {
  EpisodeConfig coarse = test::episodeConfig(Campaign::kSpinError);
  EpisodeConfig fine = coarse;
  fine.plantSubsteps = 2;
  const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kSpinError, 11, 0);
  EpisodeRunner a(coarse), b(fine);
  EeTrace ta(a), tb(b);
  auto ga = test::makeDls(coarse), gb = test::makeDls(fine);
  const EpisodeResult ra = a.run(s, *ga, &ta);
  const EpisodeResult rb = b.run(s, *gb, &tb);
  ASSERT_EQ(ra.steps, 1400);
  ASSERT_EQ(rb.steps, 1400);
  double worst = 0.0;
  for (std::size_t k = 0; k < ta.p.size(); ++k) worst = std::max(worst, (ta.p[k] - tb.p[k]).norm());
  EXPECT_LT((ta.p.back() - tb.p.back()).norm(), 1e-3);  // at 420 s
  EXPECT_LT(worst, 1e-3);                               // and all along the way
  RecordProperty("ee_diff_420s_m", std::to_string((ta.p.back() - tb.p.back()).norm()));
  RecordProperty("ee_diff_max_m", std::to_string(worst));
  std::printf("EE difference, 1 vs 2 RK4 substeps: %.3e m at 420 s, %.3e m max\n",
              (ta.p.back() - tb.p.back()).norm(), worst);
}

TEST(StepConvergence, OpenLoopTumblingFor420s) {
  // No controller: the robot tumbles with its initial velocities for 420 s.
  const EpisodeConfig ec = test::episodeConfig();
  Plant coarse, fine;
  coarse.configure(ec.model, ec.targetInertia, 1);
  fine.configure(ec.model, ec.targetInertia, 2);
  PlantState s;
  s.q = model::Configuration::zero(ec.model);
  s.q.qm << 0.0, 4.97, 0.0, 3.67, 0.0, 1.31, 0.0;
  s.u = model::VectorU::Zero(ec.model.dof());
  s.u << 0.05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.01, -0.02, 0.01, 0.02, -0.01, 0.01, 0.03;
  coarse.reset(s);
  fine.reset(s);
  const model::VectorU zero = model::VectorU::Zero(ec.model.dof());
  for (int k = 0; k < 42000; ++k) {
    coarse.step(zero, ec.controlPeriod);
    fine.step(zero, ec.controlPeriod);
  }
  model::RobotData d(ec.model);
  const Eigen::Vector3d pa = model::forwardKinematics(ec.model, d, coarse.state().q).p;
  const Eigen::Vector3d pb = model::forwardKinematics(ec.model, d, fine.state().q).p;
  std::printf("open-loop EE difference at 420 s: %.3e m\n", (pa - pb).norm());
  EXPECT_LT((pa - pb).norm(), 1e-3);
}

}  // namespace
}  // namespace syncarm::sim
