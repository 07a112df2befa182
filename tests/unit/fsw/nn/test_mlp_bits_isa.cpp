// The kernel compiled by the test itself for each x86-64 ISA level
// (mlp_isa_copies.hpp) meets the golden hashes of test_nn_mlp_bits, whatever
// clone the loader would pick; and the old flags (-ffp-contract=fast with
// FMA) do not: the hash tells a fused build apart. Runs on an x86-64 CPU
// with AVX-512 (the build host) and fails, naming what is missing, elsewhere.
#include <gtest/gtest.h>
#include <sodium.h>

#include "tests/unit/fsw/nn/mlp_bits_cases.hpp"
#include "tests/unit/fsw/nn/mlp_isa_copies.hpp"

namespace {

using namespace syncarm;
using Forward = const float* (*)(const nn::MlpModel&, float*, float*) noexcept;

// The case's hash through one copy: normalization as nn::evaluate does it.
std::uint64_t caseHash(const test::bits::Case& c, Forward forward) {
  const auto model = test::bits::loadSpec(test::bits::caseSpec(c));
  if (model == nullptr) return 0;
  nn::MlpData data;
  std::uint64_t hash = test::bits::kFnvBasis;
  for (int n = 0; n < test::bits::kObservations; ++n) {
    const auto obs = test::bits::caseObservation(c, n);
    for (std::size_t i = 0; i < nn::kObsDim; ++i) {
      data.a[i] = (obs[i] - model->obsOffset[i]) * model->obsScale[i];
    }
    hash = test::bits::fnv1a(hash, forward(*model, data.a.data(), data.b.data()), nn::kActionDim);
  }
  return hash;
}

class MlpBitsIsa : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_GE(sodium_init(), 0);
    ASSERT_TRUE(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                __builtin_cpu_supports("avx512f"))
        << "this test runs every copy: it needs an x86-64 CPU with AVX2, FMA and AVX-512";
  }
};

TEST_F(MlpBitsIsa, EveryIsaLevelMeetsTheGolden) {
  const struct {
    const char* isa;
    Forward forward;
  } copies[] = {{"x86-64", test::bits::forwardX8664},
                {"x86-64-v3", test::bits::forwardV3},
                {"x86-64-v4", test::bits::forwardV4}};
  for (const auto& copy : copies) {
    for (const test::bits::Case& c : test::bits::cases()) {
      EXPECT_EQ(caseHash(c, copy.forward), c.golden) << copy.isa << " " << c.name;
    }
  }
}

TEST_F(MlpBitsIsa, TheFusedBuildDoesNot) {
  for (const test::bits::Case& c : test::bits::cases()) {
    EXPECT_NE(caseHash(c, test::bits::forwardV3Fused), c.golden) << c.name;
  }
}

}  // namespace
