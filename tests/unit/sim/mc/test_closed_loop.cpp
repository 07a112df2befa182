// Closed loop with plant == model: the joint step response follows the
// continuous PD's analytic response, and the base stays synchronized while
// the arm moves.

#include <gtest/gtest.h>

#include <cmath>

#include "fsw/core/units.hpp"
#include "tests/unit/sim/mc/mc_fixtures.hpp"

namespace syncarm::sim {
namespace {

using core::kDegPerRad;
using core::kRadPerDeg;

/// e(t) of e'' + kd e' + kp e = 0, e(0) = e0, e'(0) = 0 (underdamped).
double pdResponse(double kp, double kd, double e0, double t) {
  const double wn = std::sqrt(kp), z = kd / (2.0 * wn), wd = wn * std::sqrt(1.0 - z * z);
  return e0 * std::exp(-z * wn * t) * (std::cos(wd * t) + z * wn / wd * std::sin(wd * t));
}

TEST(ClosedLoop, JointStepFollowsTheContinuousPdWithinOnePercent) {
  const EpisodeConfig ec = test::episodeConfig();
  const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kNominal, 5, 0);
  const double step = 2.0 * kRadPerDeg;
  for (int j = 0; j < 7; ++j) {
    Plant plant;
    plant.configure(ec.model, ec.targetInertia);
    PlantState x0;
    x0.q.r0 = Eigen::Vector3d(0, 0, -s.distance);
    x0.q.q0 = ScenarioSample::baseAttitude0();
    x0.q.qm = s.qm0;
    x0.u = model::VectorU::Zero(13);
    x0.u(0) = s.spinRate;  // spinning: C u is not zero
    x0.target.w = Eigen::Vector3d(0, 0, s.spinRate);
    plant.reset(x0);
    gnc::FeedbackLinearizationController ctrl;
    ASSERT_EQ(ctrl.configure(ec.model, ec.gains, ec.limits), gnc::Status::kOk);
    gnc::BaseTrajectory traj;
    traj.configure(x0.q.r0, x0.q.q0, x0.u.head<3>());
    gnc::ArmVector qmStar = s.qm0;
    qmStar(j) += step;
    gnc::ControlOutput out;
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {  // 20 s
      const gnc::RobotState x{plant.state().q, plant.state().u};
      ASSERT_EQ(ctrl.step(x, traj.at(0.01 * k), qmStar, gnc::ArmVector::Zero(), out),
                gnc::Status::kOk);
      plant.step(out.tau, ec.controlPeriod);
      const double t = 0.01 * (k + 1);
      const double expected = qmStar(j) - pdResponse(ec.gains.armKp, ec.gains.armKd, step, t);
      worst = std::max(worst, std::abs(plant.state().q.qm(j) - expected));
      for (int i = 0; i < 7; ++i) {
        if (i != j) worst = std::max(worst, std::abs(plant.state().q.qm(i) - s.qm0(i)));
      }
    }
    EXPECT_EQ(ctrl.counters().clampedComponents, 0U) << "joint " << j + 1 << " saturated";
    EXPECT_LT(worst, 0.01 * step) << "joint " << j + 1;
    std::printf("joint %d: worst deviation from the continuous PD %.3f %% of the step\n", j + 1,
                100.0 * worst / step);
  }
}

/// Tracks the base attitude error against q0* after every agent step.
class BaseSync final : public EpisodeObserver {
 public:
  explicit BaseSync(const EpisodeRunner& r) : m_runner(r) {}
  void onStep(const StepRecord& rec, const PlantState& s) override {
    worst = std::max(worst, gnc::attitudeError(s.q.q0, m_runner.baseReference().q0).norm());
    armTravel += rec.command.norm() * 0.3;
    positionDrift = std::max(positionDrift, (s.q.r0 - m_runner.baseReference().r0).norm());
  }
  double worst = 0.0, armTravel = 0.0, positionDrift = 0.0;

 private:
  const EpisodeRunner& m_runner;
};

TEST(ClosedLoop, BaseStaysSynchronizedWhileTheArmMoves) {
  const EpisodeConfig ec = test::episodeConfig();
  EpisodeRunner runner(ec);
  auto dls = test::makeDls(ec);
  for (std::uint64_t i = 0; i < 2; ++i) {
    BaseSync sync(runner);
    const EpisodeResult r =
        runner.run(sampleEpisode(test::scenario(), Campaign::kNominal, 1, i), *dls, &sync);
    EXPECT_GT(sync.armTravel, 0.5);  // rad of joint motion: the arm really moved
    EXPECT_LT(sync.worst, 0.01 * kRadPerDeg);
    EXPECT_EQ(r.saturation.baseTorqueTicks, 0U);
    std::printf(
        "episode %d: max base attitude error %.2e deg, position drift %.2e m, arm travel %.2f "
        "rad\n",
        static_cast<int>(i), sync.worst * kDegPerRad, sync.positionDrift, sync.armTravel);
  }
}

}  // namespace
}  // namespace syncarm::sim
