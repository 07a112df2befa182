#pragma once
// The network as a guidance law (SPEC §6): the 32 observation values (SI, in
// B) rounded to float32 into the flight NN engine (fsw/nn, which normalizes,
// evaluates, clips and scales), the 7 actions (rad/s) back as doubles.
// The network comes from a ModelSource read at every step: the table
// service's active slot in flight (fsw/app/table_model_source.hpp; it may
// change at guidance releases), one fixed, verified image on the ground.
// No model -> kNotConfigured and a zero command: the caller holds (SPEC §9).
#include <array>

#include "fsw/gnc/guidance.hpp"
#include "fsw/nn/mlp.hpp"

namespace syncarm::gnc {

/// Where the policy law finds its network.
class ModelSource {
 public:
  /// The network to run now, or nullptr. Guidance thread; O(1).
  virtual const nn::MlpModel* activeModel() const noexcept = 0;

 protected:
  ~ModelSource() = default;
};

/// One network for the whole run (ground: a verified image, shared by workers).
class FixedModelSource final : public ModelSource {
 public:
  explicit FixedModelSource(const nn::MlpModel* m) noexcept : m_model(m) {}
  const nn::MlpModel* activeModel() const noexcept override { return m_model; }

 private:
  const nn::MlpModel* m_model;
};

class PolicyGuidance final : public GuidanceLaw {
 public:
  /// `source` must outlive the law.
  explicit PolicyGuidance(const ModelSource& source) noexcept : m_source(source) {}
  /// Statuses: kOk; kNotConfigured (no model); kBadArgument (non-finite
  /// observation or output: the engine's HOLD command). qmdotCmd is zero unless kOk.
  [[nodiscard]] Status step(const GuidanceInput& in, ArmVector& qmdotCmd) override;

 private:
  const ModelSource& m_source;
  nn::MlpData m_data;
  std::array<float, nn::kObsDim> m_obs{};
  std::array<float, nn::kActionDim> m_action{};
};

}  // namespace syncarm::gnc
