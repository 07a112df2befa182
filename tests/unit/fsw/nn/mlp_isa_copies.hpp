#pragma once
// The test's own copies of the engine kernel, each compiled for one ISA
// (mlp_isa_copy.cpp; flags in tests/unit/fsw/nn/CMakeLists.txt), x86-64 only.
// Same contract as nn::kernel::runLayers.

#include "fsw/nn/mlp.hpp"

namespace syncarm::test::bits {

/// -march=x86-64 (SSE2), -ffp-contract=off.
const float* forwardX8664(const nn::MlpModel& model, float* a, float* b) noexcept;
/// -march=x86-64-v3 (AVX2, FMA available), -ffp-contract=off.
const float* forwardV3(const nn::MlpModel& model, float* a, float* b) noexcept;
/// -march=x86-64-v4 (AVX-512), -ffp-contract=off.
const float* forwardV4(const nn::MlpModel& model, float* a, float* b) noexcept;
/// -march=x86-64-v3 -ffp-contract=fast: the old build's flags, FMAs fused.
const float* forwardV3Fused(const nn::MlpModel& model, float* a, float* b) noexcept;

}  // namespace syncarm::test::bits
