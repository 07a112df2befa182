#pragma once
// The network as a guidance law (SPEC §6): the 32 observation values (SI, in
// B) as float32 into the active policy of the table service, the 7 actions
// (rad/s, already clipped and scaled by the engine) back as doubles.
// No active policy (boot found none, nothing committed) -> kNotConfigured and
// a zero command: the caller holds (SPEC §9).
#include "fsw/gnc/guidance.hpp"
#include "fsw/nn/mlp.hpp"
#include "fsw/tables/table_service.hpp"

namespace syncarm::io {

class PolicyGuidance final : public gnc::GuidanceLaw {
 public:
  /// `tables` must outlive the law; it is read at every step (the active
  /// slot may change at guidance releases).
  explicit PolicyGuidance(const tables::TableService& tables) noexcept : m_tables(tables) {}
  /// Statuses: kOk; kNotConfigured (no active policy); kBadArgument
  /// (non-finite observation or output). qmdotCmd is zero unless kOk.
  [[nodiscard]] gnc::Status step(const gnc::GuidanceInput& in, gnc::ArmVector& qmdotCmd) override;

 private:
  const tables::TableService& m_tables;
  nn::MlpData m_data;
  std::array<float, nn::kObsDim> m_obs{};
  std::array<float, nn::kActionDim> m_action{};
};

}  // namespace syncarm::io
