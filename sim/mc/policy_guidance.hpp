#pragma once
// The flight's policy law (fsw/app/policy_guidance.hpp) on one network
// loaded from an image file, so the policy runs in the same in-process loop
// as the DLS baseline (SPEC §6), exactly as flight evaluates it.

#include <memory>

#include <string>

#include "fsw/app/policy_guidance.hpp"
#include "fsw/gnc/guidance.hpp"
#include "fsw/nn/mlp.hpp"

namespace syncarm::sim {

class PolicyGuidance final : public gnc::GuidanceLaw {
 public:
  /// model: a loaded network, shared read-only by every worker.
  explicit PolicyGuidance(std::shared_ptr<const nn::MlpModel> model);
  /// The flight law's statuses (fsw/app/policy_guidance.hpp).
  [[nodiscard]] gnc::Status step(const gnc::GuidanceInput& in, gnc::ArmVector& qmdotCmd) override {
    return m_law->step(in, qmdotCmd);
  }

 private:
  std::shared_ptr<const nn::MlpModel> m_model;
  app::FixedModelSource m_source;
  std::unique_ptr<app::PolicyGuidance> m_law;  ///< with its workspace (allocated once)
};

/// Reads and checks a policy image file and packs it into a model.
/// With keys (non-empty), the full flight acceptance check (CRC, Ed25519)
/// runs; without, the structure only. Ground side: throws
/// std::runtime_error naming the file and the ImageStatus.
std::shared_ptr<const nn::MlpModel> loadPolicy(const std::string& path,
                                               const nn::TrustedKeys* keys);

}  // namespace syncarm::sim
