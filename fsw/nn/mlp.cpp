#include "fsw/nn/mlp.hpp"

#include <cmath>

#include "fsw/core/assert.hpp"
#include "fsw/nn/dense_kernel.hpp"

namespace syncarm::nn {
namespace {

void packLayer(const std::uint8_t* src, std::size_t in, std::size_t rows, std::size_t out,
               PackedLayer& layer, float* params) noexcept {
  const std::size_t panel = layer.panel;
  for (std::size_t r = 0; r < layer.outPadded; ++r) {
    const std::size_t k = r % panel;
    float* w = params + layer.offset + r / panel * (in + 1) * panel;  // this row's panel
    w[k] = r < rows ? readF32(src + 4 * (out * in + r)) : 0.0f;
    for (std::size_t j = 0; j < in; ++j) {
      w[(1 + j) * panel + k] = r < rows ? readF32(src + 4 * (r * in + j)) : 0.0f;
    }
  }
}

}  // namespace

void loadModel(const std::uint8_t* image, const ImageLayout& layout, MlpModel& model) noexcept {
  SYNCARM_ASSERT(image != nullptr && layout.layerCount >= 1 && layout.layerCount <= kMaxLayers);
  SYNCARM_ASSERT(layout.dims[0] == kObsDim && layout.meanCount == kActionDim);
  model.layerCount = 0;  // invalid until complete
  const std::uint8_t* p = image + kHeaderSize;
  for (std::size_t i = 0; i < kObsDim; ++i) {
    model.obsOffset[i] = readF32(p + 4 * i);
    model.obsScale[i] = readF32(p + 4 * (kObsDim + i));
  }
  p += 4 * 2 * kObsDim;
  std::size_t packed = 0;
  for (std::size_t l = 0; l < layout.layerCount; ++l) {
    const std::size_t in = layout.dims[l];
    const std::size_t out = layout.dims[l + 1];
    const bool last = l + 1 == layout.layerCount;
    const std::size_t rows = last ? kActionDim : out;
    PackedLayer& pl = model.layers[l];
    pl.in = static_cast<std::uint16_t>(in);
    pl.out = static_cast<std::uint16_t>(rows);
    pl.panel = static_cast<std::uint16_t>(panelFor(rows));
    pl.outPadded = static_cast<std::uint16_t>(paddedOut(rows));
    pl.activation = layout.activations[l];
    pl.offset = static_cast<std::uint32_t>(packed);
    packed += (in + 1) * pl.outPadded;
    SYNCARM_ASSERT(packed <= kMaxPackedParams && in <= kMaxWidth && out <= kMaxWidth);
    packLayer(p, in, rows, out, pl, model.params.data());
    p += 4 * (out * in + out);
  }
  model.actionScale = layout.actionScale;
  model.imageVersion = layout.imageVersion;
  model.layerCount = layout.layerCount;
}

EvalStatus evaluate(const MlpModel& model, MlpData& data, const std::array<float, kObsDim>& obs,
                    std::array<float, kActionDim>& action) noexcept {
  action.fill(0.0f);
  if (model.layerCount == 0) return EvalStatus::kNoModel;
  float* x = data.a.data();
  for (std::size_t i = 0; i < kObsDim; ++i) {
    if (!std::isfinite(obs[i])) return EvalStatus::kNonFiniteInput;
    x[i] = (obs[i] - model.obsOffset[i]) * model.obsScale[i];
  }
  const float* h = kernel::runLayers(model, x, data.b.data());
  for (std::size_t i = 0; i < kActionDim; ++i) data.mean[i] = h[i];
  for (std::size_t i = 0; i < kActionDim; ++i) {
    if (!std::isfinite(h[i])) return EvalStatus::kNonFiniteOutput;
  }
  for (std::size_t i = 0; i < kActionDim; ++i) {
    const float c = h[i] > 1.0f ? 1.0f : (h[i] < -1.0f ? -1.0f : h[i]);
    action[i] = c * model.actionScale;
  }
  return EvalStatus::kOk;
}

}  // namespace syncarm::nn
