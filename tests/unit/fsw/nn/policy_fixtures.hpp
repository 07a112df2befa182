#pragma once
// Test fixtures for policy images: the test key pairs (tests/data/keys),
// random networks and signed images. Shared by the nn, tables, fuzz and
// bench targets (library syncarm_policy_fixtures).

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "fsw/nn/nn_config.hpp"
#include "fsw/nn/policy_image.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace syncarm::test {

/// The trusted test key pair, tests/data/keys/policy_test.{sec,pub}.
const image::KeyPair& testKey();
/// A second pair the FSW does not trust, tests/data/keys/untrusted_test.*.
const image::KeyPair& untrustedKey();
/// A trusted-key set holding testKey() only.
nn::TrustedKeys trustedKeys();

/// Random network with these dims: tanh hidden layers, identity output,
/// Xavier-uniform weights, small biases, random normalization, action scale
/// 3 deg/s. Same seed, same spec.
image::PolicySpec randomSpec(const std::vector<std::uint16_t>& dims, std::uint32_t seed,
                             std::uint32_t version = 1);
/// The default network 32-300-300-300-14.
image::PolicySpec defaultSpec(std::uint32_t seed, std::uint32_t version = 1);
/// A small image (32-4-7, 1120 bytes) for exhaustive corruption.
image::PolicySpec smallSpec(std::uint32_t seed, std::uint32_t version = 1);

/// Packed and signed with `key`.
std::vector<std::uint8_t> signedImage(const image::PolicySpec& spec,
                                      const image::KeyPair& key = testKey());

/// Observation with elements uniform in [-2, 2].
std::array<float, nn::kObsDim> randomObservation(std::mt19937& rng);

}  // namespace syncarm::test
