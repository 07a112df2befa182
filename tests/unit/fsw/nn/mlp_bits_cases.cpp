#include "tests/unit/fsw/nn/mlp_bits_cases.hpp"

#include <cmath>
#include <cstring>

#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace syncarm::test::bits {

const std::vector<Case>& cases() {
  // Golden hashes computed once on the AVX-512 build host and checked under
  // qemu-x86_64 -cpu Nehalem / Haswell and qemu-aarch64 (docs/determinism.md).
  static const std::vector<Case> all = {
      {"flight_32_300x3_14", {32, 300, 300, 300, 14}, 42, 0xba0008245823c3b6ull},
      {"narrow_32_16_9_7", {32, 16, 9, 7}, 7, 0x09b74aeb2561e3c5ull},
      {"widest_32_81_512_7", {32, 81, 512, 7}, 3, 0x2c7681b6fc5fd7cbull},
  };
  return all;
}

std::uint64_t nextU64(std::uint64_t& state) {
  state += 0x9e3779b97f4a7c15ull;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

float uniformPm1(std::uint64_t& state) {
  const auto i = static_cast<std::int32_t>(nextU64(state) >> 40) - (1 << 23);
  return static_cast<float>(i) * 0x1p-23f;
}

image::PolicySpec caseSpec(const Case& c) {
  std::uint64_t s = c.seed;
  image::PolicySpec spec;
  spec.modelId = c.name;
  spec.dims = c.dims;
  spec.actionScale = nn::kMaxActionScale;
  for (std::size_t i = 0; i < c.dims[0]; ++i) {
    spec.obsOffset.push_back(0.5f * uniformPm1(s));
    spec.obsScale.push_back(1.25f + 0.75f * uniformPm1(s));
  }
  for (std::size_t l = 0; l + 1 < c.dims.size(); ++l) {
    const bool last = l + 2 == c.dims.size();
    spec.activations.push_back(last ? nn::Activation::kIdentity : nn::Activation::kTanh);
    const float a = std::sqrt(6.0f / static_cast<float>(c.dims[l] + c.dims[l + 1]));
    for (std::size_t i = 0; i < std::size_t{c.dims[l]} * c.dims[l + 1]; ++i) {
      spec.params.push_back(a * uniformPm1(s));
    }
    for (std::size_t i = 0; i < c.dims[l + 1]; ++i) spec.params.push_back(0.1f * uniformPm1(s));
  }
  return spec;
}

std::array<float, nn::kObsDim> caseObservation(const Case& c, int n) {
  static constexpr float kAmplitude[] = {1e-3f, 1.0f, 8.0f, 100.0f};
  std::uint64_t s = (std::uint64_t{c.seed} << 32) ^ static_cast<std::uint64_t>(n);
  std::array<float, nn::kObsDim> o{};
  for (float& v : o) v = kAmplitude[n % 4] * uniformPm1(s);
  return o;
}

std::unique_ptr<nn::MlpModel> loadSpec(const image::PolicySpec& spec) {
  const std::vector<std::uint8_t> img = signedImage(spec);
  nn::ImageLayout l;
  if (nn::verifyImage(img.data(), img.size(), trustedKeys(), l) != nn::ImageStatus::kOk) {
    return nullptr;
  }
  auto m = std::make_unique<nn::MlpModel>();
  nn::loadModel(img.data(), l, *m);
  return m;
}

std::uint64_t fnv1a(std::uint64_t h, const float* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t u = 0;
    std::memcpy(&u, &v[i], sizeof u);
    h = core::fnv1aLe(h, u, 4);
  }
  return h;
}

}  // namespace syncarm::test::bits
