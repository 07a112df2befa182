#pragma once
// Inference-only MLP engine for the guidance policy (SPEC §6).
//
// Model / data split (STYLE §3): MlpModel holds the frozen weights, packed at
// load time into panels so the run-time kernel streams them once;
// MlpData is the caller's preallocated workspace. Both are plain fixed-size
// structs: put them in static storage (an MlpModel is ~1.2 MB). Evaluation
// allocates nothing, takes no locks, reads no clock, and is deterministic:
// the same model and observation give the same bits, on every CPU and build
// (dense_kernel.hpp).
//
// Only the first kActionDim (mean) rows of the last layer are packed and
// computed; the std head (outputs 7..13) is a training-only quantity.

#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/nn/nn_config.hpp"
#include "fsw/nn/policy_image.hpp"

namespace syncarm::nn {

/// One dense layer of the packed model: its output panels one after the
/// other, (in + 1) * panel floats each, the panel's bias first, then its
/// weights input-major. With n = p * (in + 1) * panel (output panel p, width
/// `panel`): w[n + k] = b[p * panel + k] and
/// w[n + (1 + j) * panel + k] = W[p * panel + k][j], zero for rows >= out.
/// So the whole network is one sequential stream, in the kernel's order.
struct PackedLayer {
  std::uint16_t in = 0;         ///< inputs used
  std::uint16_t out = 0;        ///< outputs computed (last layer: kActionDim)
  std::uint16_t outPadded = 0;  ///< out rounded up to a whole panel
  std::uint16_t panel = 0;      ///< kPanelWide or kPanelNarrow
  Activation activation = Activation::kIdentity;
  std::uint32_t offset = 0;  ///< of panel 0 into MlpModel::params ((in + 1) * outPadded floats)
};

/// The frozen network: weights (static storage), normalization, scaling.
struct MlpModel {
  std::uint8_t layerCount = 0;
  std::uint32_t imageVersion = 0;  ///< version of the image it came from
  float actionScale = 0.0f;        ///< rad/s per unit of clipped mean
  std::array<PackedLayer, kMaxLayers> layers{};
  alignas(64) std::array<float, kObsDim> obsOffset{};
  alignas(64) std::array<float, kObsDim> obsScale{};
  alignas(64) std::array<float, kMaxPackedParams> params{};
};

/// Activations of one evaluation (the workspace). Contents after a call:
/// `mean` holds the unclipped mean outputs.
struct MlpData {
  alignas(64) std::array<float, kMaxWidthPadded> a{};
  alignas(64) std::array<float, kMaxWidthPadded> b{};
  std::array<float, kActionDim> mean{};
};

enum class [[nodiscard]] EvalStatus : std::uint8_t{
    kOk = 0,
    kNoModel,          ///< model has no layers (never loaded)
    kNonFiniteInput,   ///< an observation element is NaN or infinite
    kNonFiniteOutput,  ///< a mean output is NaN or infinite
};

/// Packs a verified image (verifyImage or parseLayout returned kOk for
/// `layout`) into `model`. Asserts on a layout that was not validated; cannot
/// fail otherwise. Not real-time: copies up to 1 MiB.
void loadModel(const std::uint8_t* image, const ImageLayout& layout, MlpModel& model) noexcept;

/// Action for one observation (batch 1), SPEC §6:
///   x = (obs - offset) .* scale;  h = layers(x);  action = clip(h[0..7], -1, 1) * actionScale.
/// obs: the 32 observation values (SI units, frame B). action: joint-rate
/// commands in rad/s. On any status other than kOk, action is all zeros (the
/// HOLD command). Real-time safe; thread-compatible (one MlpData per thread).
EvalStatus evaluate(const MlpModel& model, MlpData& data, const std::array<float, kObsDim>& obs,
                    std::array<float, kActionDim>& action) noexcept;

}  // namespace syncarm::nn
