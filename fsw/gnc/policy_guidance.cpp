#include "fsw/gnc/policy_guidance.hpp"

namespace syncarm::gnc {

Status PolicyGuidance::step(const GuidanceInput& in, ArmVector& qmdotCmd) {
  qmdotCmd.setZero();
  const nn::MlpModel* model = m_source.activeModel();
  if (model == nullptr) return Status::kNotConfigured;
  for (std::size_t i = 0; i < nn::kObsDim; ++i) {
    m_obs[i] = static_cast<float>(in.observation(static_cast<Eigen::Index>(i)));
  }
  if (nn::evaluate(*model, m_data, m_obs, m_action) != nn::EvalStatus::kOk) {
    return Status::kBadArgument;  // action is zero: the HOLD command
  }
  for (std::size_t i = 0; i < nn::kActionDim; ++i) {
    qmdotCmd(static_cast<Eigen::Index>(i)) = static_cast<double>(m_action[i]);
  }
  return Status::kOk;
}

}  // namespace syncarm::gnc
