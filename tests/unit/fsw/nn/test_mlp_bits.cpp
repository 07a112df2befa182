// The engine gives the same bits on every CPU and build (docs/determinism.md,
// "NN engine bits"). For real-size networks and many observations, bit for
// bit: (a) nn::evaluate, whichever run-time clone the loader picked; (b) a
// plain scalar float reference written here from the SPEC §6 formulas in
// the engine's documented order (acc = bias; acc = acc + w * x for j in
// input order; nn::fastTanh), on the unpacked PolicySpec weights; (c) the
// golden hash of the outputs, computed once on the build host and met under
// qemu-x86_64 -cpu Nehalem (SSE2 only, no FMA), -cpu Haswell (AVX2 + FMA)
// and qemu-aarch64 (NEON). Needs -ffp-contract=off for the reference too.
#include <gtest/gtest.h>
#include <sodium.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "fsw/nn/fast_tanh.hpp"
#include "fsw/nn/mlp.hpp"
#include "tests/unit/fsw/nn/mlp_bits_cases.hpp"

namespace {

using namespace syncarm;
using Obs = std::array<float, nn::kObsDim>;
using Mean = std::array<float, nn::kActionDim>;

// How often each branch of fastTanh was taken by the reference.
struct TanhBranches {
  long small = 0, rational = 0, clamped = 0;
};

Mean referenceMean(const image::PolicySpec& s, const Obs& obs, TanhBranches& br) {
  std::vector<float> h(s.dims[0]);
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = (obs[i] - s.obsOffset[i]) * s.obsScale[i];
  std::size_t at = 0;
  for (std::size_t l = 0; l + 1 < s.dims.size(); ++l) {
    const std::size_t in = s.dims[l], out = s.dims[l + 1];
    const std::size_t rows = l + 2 == s.dims.size() ? nn::kActionDim : out;
    std::vector<float> y(rows);
    for (std::size_t r = 0; r < rows; ++r) {
      float acc = s.params[at + out * in + r];
      for (std::size_t j = 0; j < in; ++j) acc = acc + s.params[at + r * in + j] * h[j];
      if (s.activations[l] == nn::Activation::kTanh) {
        const float m = std::fabs(acc);
        (m < 0.0004f ? br.small : (m > 7.90531110763549805f ? br.clamped : br.rational)) += 1;
        acc = nn::fastTanh(acc);
      }
      y[r] = acc;
    }
    at += out * in + out;
    h = y;
  }
  Mean m{};
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = h[i];
  return m;
}

const char* cloneTheLoaderPicks() {
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx512f")) return "avx512f";
  if (__builtin_cpu_supports("avx2")) return "avx2";
  return "default (x86-64 baseline, SSE2)";
#elif defined(__ARM_NEON)
  return "NEON";
#else
  return "portable";
#endif
}

TEST(MlpBits, EngineEqualsScalarReferenceAndGolden) {
  ASSERT_GE(sodium_init(), 0);
  std::printf("kernel: %s\n", cloneTheLoaderPicks());
  TanhBranches br;
  nn::MlpData data;
  for (const test::bits::Case& c : test::bits::cases()) {
    SCOPED_TRACE(c.name);
    const image::PolicySpec spec = test::bits::caseSpec(c);
    const auto model = test::bits::loadSpec(spec);
    ASSERT_NE(model, nullptr) << "image refused";
    std::uint64_t hash = test::bits::kFnvBasis;
    int mismatches = 0;
    for (int n = 0; n < test::bits::kObservations; ++n) {
      const Obs obs = test::bits::caseObservation(c, n);
      std::array<float, nn::kActionDim> action{};
      ASSERT_EQ(nn::evaluate(*model, data, obs, action), nn::EvalStatus::kOk) << n;
      const Mean ref = referenceMean(spec, obs, br);
      for (std::size_t i = 0; i < nn::kActionDim; ++i) {
        const float c1 = ref[i] > 1.0f ? 1.0f : (ref[i] < -1.0f ? -1.0f : ref[i]);
        const float refAction = c1 * spec.actionScale;
        if (std::memcmp(&data.mean[i], &ref[i], sizeof(float)) != 0 ||
            std::memcmp(&action[i], &refAction, sizeof(float)) != 0) {
          if (++mismatches <= 5) {
            ADD_FAILURE() << "obs " << n << " output " << i << ": engine " << std::hexfloat
                          << data.mean[i] << " reference " << ref[i];
          }
        }
      }
      hash = test::bits::fnv1a(hash, data.mean.data(), nn::kActionDim);
    }
    EXPECT_EQ(mismatches, 0);
    std::printf("%-22s hash 0x%016llx\n", c.name, static_cast<unsigned long long>(hash));
    EXPECT_EQ(hash, c.golden) << std::hex << "got 0x" << hash;
  }
  // The observations reach every branch of tanh.
  std::printf("tanh branches: small %ld, rational %ld, clamped %ld\n", br.small, br.rational,
              br.clamped);
  EXPECT_GT(br.small, 0);
  EXPECT_GT(br.rational, 0);
  EXPECT_GT(br.clamped, 0);
}

// Reference and engine differ on purpose when the reference fuses: the test
// can tell a fused multiply-add from a multiply then an add.
TEST(MlpBits, AFusedReferenceWouldDiffer) {
  const test::bits::Case& c = test::bits::cases().front();
  const image::PolicySpec spec = test::bits::caseSpec(c);
  const Obs obs = test::bits::caseObservation(c, 1);
  std::vector<float> h(spec.dims[0]);
  for (std::size_t i = 0; i < h.size(); ++i) {
    h[i] = (obs[i] - spec.obsOffset[i]) * spec.obsScale[i];
  }
  const std::size_t in = spec.dims[0], out = spec.dims[1];
  int differ = 0;
  for (std::size_t r = 0; r < out; ++r) {
    float plain = spec.params[out * in + r], fused = plain;
    for (std::size_t j = 0; j < in; ++j) {
      plain = plain + spec.params[r * in + j] * h[j];
      fused = std::fma(spec.params[r * in + j], h[j], fused);
    }
    differ += plain != fused ? 1 : 0;
  }
  EXPECT_GT(differ, 10) << "of " << out << " first-layer outputs";
}

}  // namespace
