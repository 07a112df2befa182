// The flight MLP against an independent double-precision reference written
// here from the SPEC §6 formulas and the PolicySpec (row-major, unpacked)
// weights; plus the engine's properties: only the mean head is used, output
// is deterministic, nothing allocates, bad inputs give their statuses.
#include "fsw/nn/mlp.hpp"

#include <gtest/gtest.h>
#include <sodium.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "fsw/nn/fast_tanh.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace {

using namespace syncarm;
using Obs = std::array<float, nn::kObsDim>;
using Action = std::array<float, nn::kActionDim>;

// Reference: x = (o - off) * scale; h = act(W h + b) per layer; mean = h[0..7).
std::array<double, nn::kActionDim> referenceMean(const image::PolicySpec& s, const Obs& obs) {
  std::vector<double> h(s.dims[0]);
  for (std::size_t i = 0; i < h.size(); ++i) {
    h[i] = (double{obs[i]} - s.obsOffset[i]) * double{s.obsScale[i]};
  }
  std::size_t at = 0;
  for (std::size_t l = 0; l + 1 < s.dims.size(); ++l) {
    const std::size_t in = s.dims[l], out = s.dims[l + 1];
    std::vector<double> y(out);
    for (std::size_t r = 0; r < out; ++r) {
      double acc = s.params[at + out * in + r];
      for (std::size_t j = 0; j < in; ++j) acc += double{s.params[at + r * in + j]} * h[j];
      y[r] = s.activations[l] == nn::Activation::kTanh ? std::tanh(acc) : acc;
    }
    at += out * in + out;
    h = y;
  }
  std::array<double, nn::kActionDim> m{};
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = h[i];
  return m;
}

class Mlp : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_GE(sodium_init(), 0); }
  // Verifies, then packs; the model lives on the heap only because the test
  // makes several (flight code keeps one per table slot in static storage).
  std::unique_ptr<nn::MlpModel> load(const image::PolicySpec& spec) {
    const std::vector<std::uint8_t> img = test::signedImage(spec);
    nn::ImageLayout l;
    EXPECT_EQ(nn::verifyImage(img.data(), img.size(), test::trustedKeys(), l),
              nn::ImageStatus::kOk);
    auto m = std::make_unique<nn::MlpModel>();
    nn::loadModel(img.data(), l, *m);
    return m;
  }
  nn::MlpData m_data;
};

TEST(FastTanh, MatchesDoubleTanh) {
  double worst = 0.0;
  for (int i = -200000; i <= 200000; ++i) {
    const float x = static_cast<float>(i) * 5e-5f;
    worst = std::max(worst, std::abs(double{nn::fastTanh(x)} - std::tanh(double{x})));
  }
  EXPECT_LT(worst, 5e-7);
  EXPECT_EQ(nn::fastTanh(100.0f), 1.0f);
  EXPECT_EQ(nn::fastTanh(-100.0f), -1.0f);
  EXPECT_EQ(nn::fastTanh(0.0f), 0.0f);
}

TEST_F(Mlp, GoldenAgainstDoubleReference) {
  const image::PolicySpec spec = test::defaultSpec(42);
  const auto model = load(spec);
  std::mt19937 rng(1234);
  double worst = 0.0;
  int clipped = 0;
  for (int n = 0; n < 1000; ++n) {
    const Obs obs = test::randomObservation(rng);
    Action a{};
    ASSERT_EQ(nn::evaluate(*model, m_data, obs, a), nn::EvalStatus::kOk);
    const auto ref = referenceMean(spec, obs);
    for (std::size_t i = 0; i < nn::kActionDim; ++i) {
      worst = std::max(worst, std::abs(double{m_data.mean[i]} - ref[i]));
      const double refAction = std::clamp(ref[i], -1.0, 1.0) * double{spec.actionScale};
      ASSERT_NEAR(a[i], refAction, 1e-5 * spec.actionScale) << n << "," << i;
      clipped += std::abs(ref[i]) > 1.0 ? 1 : 0;
    }
  }
  EXPECT_LE(worst, 1e-5);
  // The test exercises both the linear and the clipped range.
  EXPECT_GT(clipped, 100);
  EXPECT_LT(clipped, 6000);
  std::printf("golden: max |mean - ref| = %.3g over 1000 observations, %d clipped\n", worst,
              clipped);
}

TEST_F(Mlp, OnlyTheMeanHeadIsComputed) {
  image::PolicySpec a = test::defaultSpec(5);
  image::PolicySpec b = a;
  // Rewrite the std rows (7..13) of the last layer, weights and biases.
  const std::size_t last = b.params.size() - (300 * 14 + 14);
  for (std::size_t r = 7; r < 14; ++r) {
    for (std::size_t j = 0; j < 300; ++j) b.params[last + r * 300 + j] = 9.0f;
    b.params[last + 14 * 300 + r] = -9.0f;
  }
  const auto ma = load(a), mb = load(b);
  std::mt19937 rng(9);
  const Obs obs = test::randomObservation(rng);
  Action x{}, y{};
  ASSERT_EQ(nn::evaluate(*ma, m_data, obs, x), nn::EvalStatus::kOk);
  ASSERT_EQ(nn::evaluate(*mb, m_data, obs, y), nn::EvalStatus::kOk);
  EXPECT_EQ(std::memcmp(x.data(), y.data(), sizeof(x)), 0);
}

TEST_F(Mlp, DeterministicWhateverTheWorkspaceHeld) {
  const auto model = load(test::defaultSpec(6));
  std::mt19937 rng(10);
  const Obs obs = test::randomObservation(rng);
  Action first{}, again{};
  ASSERT_EQ(nn::evaluate(*model, m_data, obs, first), nn::EvalStatus::kOk);
  nn::MlpData dirty;
  dirty.a.fill(std::nanf(""));
  dirty.b.fill(1e30f);
  ASSERT_EQ(nn::evaluate(*model, dirty, obs, again), nn::EvalStatus::kOk);
  EXPECT_EQ(std::memcmp(first.data(), again.data(), sizeof(first)), 0);
}

TEST_F(Mlp, EvaluationAllocatesNothing) {
  const auto model = load(test::defaultSpec(7));
  std::mt19937 rng(11);
  const Obs obs = test::randomObservation(rng);
  Action a{};
  ASSERT_TRUE(test::allocCounterIsLive());  // a zero below means something
  const test::AllocationScope scope;
  for (int i = 0; i < 200; ++i)
    ASSERT_EQ(nn::evaluate(*model, m_data, obs, a), nn::EvalStatus::kOk);
  EXPECT_EQ(scope.count(), 0u);
}

TEST_F(Mlp, BadInputsGiveTheirStatusAndAZeroCommand) {
  std::mt19937 rng(12);
  Obs obs = test::randomObservation(rng);
  Action a{};
  a.fill(1.0f);
  const nn::MlpModel empty{};
  EXPECT_EQ(nn::evaluate(empty, m_data, obs, a), nn::EvalStatus::kNoModel);
  EXPECT_EQ(a, Action{});

  const auto model = load(test::defaultSpec(8));
  obs[17] = std::nanf("");
  a.fill(1.0f);
  EXPECT_EQ(nn::evaluate(*model, m_data, obs, a), nn::EvalStatus::kNonFiniteInput);
  EXPECT_EQ(a, Action{});

  // A finite observation whose normalization overflows: a linear-only
  // network passes inf through, which the engine must not command.
  image::PolicySpec lin = test::randomSpec({32, 7}, 13);
  const auto linear = load(lin);
  obs.fill(std::numeric_limits<float>::max());
  a.fill(1.0f);
  EXPECT_EQ(nn::evaluate(*linear, m_data, obs, a), nn::EvalStatus::kNonFiniteOutput);
  EXPECT_EQ(a, Action{});
}

TEST_F(Mlp, ActionIsClippedAndScaled) {
  const image::PolicySpec spec = test::defaultSpec(14);
  const auto model = load(spec);
  std::mt19937 rng(15);
  for (int n = 0; n < 50; ++n) {
    const Obs obs = test::randomObservation(rng);
    Action a{};
    ASSERT_EQ(nn::evaluate(*model, m_data, obs, a), nn::EvalStatus::kOk);
    for (std::size_t i = 0; i < nn::kActionDim; ++i) {
      EXPECT_LE(std::abs(a[i]), spec.actionScale);
      EXPECT_EQ(a[i], std::clamp(m_data.mean[i], -1.0f, 1.0f) * spec.actionScale);
    }
  }
}

}  // namespace
