// The output-noise fault of the RTA campaigns (sim/mc/output_noise.hpp):
// its draws are standard normal (moments and a tail frequency over 200,000
// observations, against N(0, 1)'s), a pure function of (observation,
// joint), independent across joints, and the faulty law's command is the
// inner law's plus sigma L n, clipped to L.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/mc/output_noise.hpp"

namespace syncarm::sim {
namespace {

gnc::Observation randomObservation(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  gnc::Observation o;
  for (int i = 0; i < o.size(); ++i) o(i) = u(g);
  return o;
}

TEST(OutputNoise, DrawsAreStandardNormalAndIndependentAcrossJoints) {
  std::mt19937_64 g(28);
  constexpr int kN = 200'000;
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0, cross = 0.0;
  int beyond2 = 0;
  for (int k = 0; k < kN; ++k) {
    const gnc::Observation o = randomObservation(g);
    const double a = outputNoise(o, 0), b = outputNoise(o, 1);
    sum += a;
    sum2 += a * a;
    sum4 += a * a * a * a;
    cross += a * b;
    beyond2 += std::abs(a) > 2.0 ? 1 : 0;
  }
  const double n = kN;
  // N(0,1): mean 0 (sd 1/sqrt n), variance 1 (sd sqrt(2/n)), 4th moment 3
  // (sd sqrt(96/n)), P(|z| > 2) = 0.0455 (sd sqrt(p(1-p)/n)); 5 sd bounds.
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  EXPECT_NEAR(cross / n, 0.0, 5.0 / std::sqrt(n)) << "joints 0 and 1 correlated";
  const double p = 0.0455003;
  EXPECT_NEAR(beyond2 / n, p, 5.0 * std::sqrt(p * (1 - p) / n));
}

TEST(OutputNoise, APureFunctionOfTheObservationsBitsAndTheJoint) {
  std::mt19937_64 g(5);
  const gnc::Observation o = randomObservation(g);
  gnc::Observation next = o;
  next(3) = std::nextafter(o(3), 10.0);  // one ulp in one entry
  EXPECT_EQ(outputNoise(o, 2), outputNoise(o, 2));
  EXPECT_NE(outputNoise(o, 2), outputNoise(next, 2));
  EXPECT_NE(outputNoise(o, 2), outputNoise(o, 3));
}

/// A law that commands a fixed rate.
class Constant final : public gnc::GuidanceLaw {
 public:
  explicit Constant(double v) : m_v(v) {}
  gnc::Status step(const gnc::GuidanceInput&, gnc::ArmVector& cmd) override {
    cmd.setConstant(m_v);
    return gnc::Status::kOk;
  }

 private:
  double m_v;
};

TEST(OutputNoise, TheCommandIsTheLawsPlusSigmaLNClippedToL) {
  constexpr double kLimit = 0.05, kSigma = 0.5;
  std::mt19937_64 g(9);
  const gnc::Observation o = randomObservation(g);
  const gnc::RobotState x;
  const gnc::EeState ee;
  const gnc::GuidanceInput in{o, x, ee, ee, 0.0};
  auto law = withOutputNoise(std::make_unique<Constant>(0.01), kSigma, kLimit);
  gnc::ArmVector cmd;
  ASSERT_EQ(law->step(in, cmd), gnc::Status::kOk);
  for (int j = 0; j < gnc::kArmJoints; ++j) {
    const double want = std::clamp(0.01 + kSigma * kLimit * outputNoise(o, j), -kLimit, kLimit);
    EXPECT_EQ(cmd(j), want) << j;
  }
  auto quiet = withOutputNoise(std::make_unique<Constant>(0.01), 0.0, kLimit);
  ASSERT_EQ(quiet->step(in, cmd), gnc::Status::kOk);
  EXPECT_TRUE((cmd.array() == 0.01).all()) << "sigma 0: the law's command";
  EXPECT_THROW(withOutputNoise(std::make_unique<Constant>(0.0), -0.1, kLimit), std::invalid_argument);
  EXPECT_THROW(withOutputNoise(std::make_unique<Constant>(0.0), NAN, kLimit), std::invalid_argument);
  EXPECT_THROW(withOutputNoise(std::make_unique<Constant>(0.0), 0.1, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace syncarm::sim
