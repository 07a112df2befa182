#include "sim/mc/policy_guidance.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace syncarm::sim {

PolicyGuidance::PolicyGuidance(std::shared_ptr<const nn::MlpModel> model)
    : m_model(std::move(model)), m_data(std::make_unique<nn::MlpData>()) {}

gnc::Status PolicyGuidance::step(const gnc::GuidanceInput& in, gnc::ArmVector& qmdotCmd) {
  qmdotCmd.setZero();
  for (std::size_t i = 0; i < nn::kObsDim; ++i) {
    m_obs[i] = static_cast<float>(in.observation(static_cast<int>(i)));
  }
  if (nn::evaluate(*m_model, *m_data, m_obs, m_action) != nn::EvalStatus::kOk) {
    return gnc::Status::kBadArgument;
  }
  for (std::size_t i = 0; i < nn::kActionDim; ++i) qmdotCmd(static_cast<int>(i)) = m_action[i];
  return gnc::Status::kOk;
}

std::shared_ptr<const nn::MlpModel> loadPolicy(const std::string& path,
                                               const nn::TrustedKeys* keys) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read policy image " + path);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                        std::istreambuf_iterator<char>());
  nn::ImageLayout layout;
  const nn::ImageStatus st = keys != nullptr && keys->count > 0
                                 ? nn::verifyImage(bytes.data(), bytes.size(), *keys, layout)
                                 : nn::parseLayout(bytes.data(), bytes.size(), layout);
  if (st != nn::ImageStatus::kOk) {
    throw std::runtime_error("policy image " + path + " rejected: " + nn::toString(st));
  }
  auto model = std::make_shared<nn::MlpModel>();
  nn::loadModel(bytes.data(), layout, *model);
  return model;
}

}  // namespace syncarm::sim
