#pragma once
// Cases of the engine bit-exactness tests (test_nn_mlp_bits*,
// docs/determinism.md "NN engine bits"): networks and observations made only
// from an integer generator and exact or correctly rounded float operations
// (no <random> distributions), so the same cases come out on every compiler,
// library and CPU; and the golden hash of the engine's outputs for each.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "fsw/core/fnv1a.hpp"
#include "fsw/nn/mlp.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace syncarm::test::bits {

struct Case {
  const char* name;
  std::vector<std::uint16_t> dims;  ///< tanh hidden layers, identity output
  std::uint32_t seed;
  std::uint64_t golden;  ///< fnv1a64 over the mean bits of every observation
};

/// Wide panels (32-300-300-300-14, the flight network), narrow panels only,
/// and the widest layer the engine takes (512, padding in both panel kinds).
const std::vector<Case>& cases();

/// Observations per case. Their amplitude cycles through 1e-3, 1, 8 and 100
/// so tanh's small-argument, rational and clamped branches are all taken.
inline constexpr int kObservations = 600;

/// SplitMix64 step.
std::uint64_t nextU64(std::uint64_t& state);
/// Uniform in [-1, 1): a 24-bit integer times 2^-23, exact.
float uniformPm1(std::uint64_t& state);

/// The network of a case: Xavier-uniform weights, biases in [-0.1, 0.1),
/// offsets in [-0.5, 0.5), scales in [0.5, 2).
image::PolicySpec caseSpec(const Case& c);
/// The n-th observation of a case.
std::array<float, nn::kObsDim> caseObservation(const Case& c, int n);

/// Signs, verifies and packs (nullptr if the image is refused).
std::unique_ptr<nn::MlpModel> loadSpec(const image::PolicySpec& spec);

/// FNV-1a (64-bit, fsw/core/fnv1a.hpp) over the bits of `n` floats, each
/// least significant byte first, continuing from `h`.
using core::kFnvBasis;
std::uint64_t fnv1a(std::uint64_t h, const float* v, std::size_t n);

}  // namespace syncarm::test::bits
