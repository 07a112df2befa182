#pragma once
// The flight NN engine (fsw/nn) behind the GuidanceLaw interface, so the
// policy runs in the same in-process loop as the DLS baseline (SPEC §6):
// the 32 raw observations (double, SI, B) are rounded to float, normalized
// and evaluated by nn::evaluate; the clipped, scaled mean is the command.

#include <memory>

#include "fsw/gnc/guidance.hpp"
#include "fsw/nn/mlp.hpp"

namespace syncarm::sim {

class PolicyGuidance final : public gnc::GuidanceLaw {
 public:
  /// model: a loaded network, shared read-only by every worker.
  explicit PolicyGuidance(std::shared_ptr<const nn::MlpModel> model);
  /// Statuses: kOk; kBadArgument (non-finite observation or output: the
  /// engine's HOLD command, all zeros).
  [[nodiscard]] gnc::Status step(const gnc::GuidanceInput& in, gnc::ArmVector& qmdotCmd) override;

 private:
  std::shared_ptr<const nn::MlpModel> m_model;
  std::unique_ptr<nn::MlpData> m_data;  ///< workspace (allocated once)
  std::array<float, nn::kObsDim> m_obs{};
  std::array<float, nn::kActionDim> m_action{};
};

/// Reads and checks a policy image file and packs it into a model.
/// With keys (non-empty), the full flight acceptance check (CRC, Ed25519)
/// runs; without, the structure only. Ground side: throws
/// std::runtime_error naming the file and the ImageStatus.
std::shared_ptr<const nn::MlpModel> loadPolicy(const std::string& path,
                                               const nn::TrustedKeys* keys);

}  // namespace syncarm::sim
