#include "tests/unit/fsw/nn/policy_fixtures.hpp"

#include <cmath>
#include <string>

namespace syncarm::test {
namespace {

std::string keyPath(const char* name) {
  return std::string(SYNCARM_TEST_KEYS_DIR) + "/" + name;
}

}  // namespace

const image::KeyPair& testKey() {
  static const image::KeyPair k = image::readSecretKey(keyPath("policy_test.sec"));
  return k;
}

const image::KeyPair& untrustedKey() {
  static const image::KeyPair k = image::readSecretKey(keyPath("untrusted_test.sec"));
  return k;
}

nn::TrustedKeys trustedKeys() {
  nn::TrustedKeys keys;
  keys.keys[0] = image::readPublicKey(keyPath("policy_test.pub"));
  keys.count = 1;
  return keys;
}

image::PolicySpec randomSpec(const std::vector<std::uint16_t>& dims, std::uint32_t seed,
                             std::uint32_t version) {
  std::mt19937 rng(seed);
  image::PolicySpec s;
  s.modelId = "test-" + std::to_string(seed);
  s.imageVersion = version;
  s.dims = dims;
  s.actionScale = nn::kMaxActionScale;
  std::uniform_real_distribution<float> off(-0.5f, 0.5f), scale(0.5f, 2.0f), bias(-0.1f, 0.1f);
  for (std::size_t i = 0; i < dims[0]; ++i) {
    s.obsOffset.push_back(off(rng));
    s.obsScale.push_back(scale(rng));
  }
  for (std::size_t l = 0; l + 1 < dims.size(); ++l) {
    const bool last = l + 2 == dims.size();
    s.activations.push_back(last ? nn::Activation::kIdentity : nn::Activation::kTanh);
    const float a = std::sqrt(6.0f / static_cast<float>(dims[l] + dims[l + 1]));
    std::uniform_real_distribution<float> w(-a, a);
    for (std::size_t i = 0; i < std::size_t{dims[l]} * dims[l + 1]; ++i) s.params.push_back(w(rng));
    for (std::size_t i = 0; i < dims[l + 1]; ++i) s.params.push_back(bias(rng));
  }
  return s;
}

image::PolicySpec defaultSpec(std::uint32_t seed, std::uint32_t version) {
  return randomSpec({32, 300, 300, 300, 14}, seed, version);
}

image::PolicySpec smallSpec(std::uint32_t seed, std::uint32_t version) {
  return randomSpec({32, 4, 7}, seed, version);
}

std::vector<std::uint8_t> signedImage(const image::PolicySpec& spec, const image::KeyPair& key) {
  std::vector<std::uint8_t> img = image::packImage(spec);
  image::signImage(img, key);
  return img;
}

std::array<float, nn::kObsDim> randomObservation(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::array<float, nn::kObsDim> o{};
  for (float& v : o) v = u(rng);
  return o;
}

}  // namespace syncarm::test
