#include "sim/mc/policy_law.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "fsw/gnc/policy_guidance.hpp"

namespace syncarm::sim {

namespace {

/// The flight law, with the network it runs and the source it reads it from.
class OwningPolicyLaw final : public gnc::GuidanceLaw {
 public:
  explicit OwningPolicyLaw(std::shared_ptr<const nn::MlpModel> model)
      : m_model(std::move(model)), m_source(m_model.get()), m_law(m_source) {}
  [[nodiscard]] gnc::Status step(const gnc::GuidanceInput& in, gnc::ArmVector& qmdotCmd) override {
    return m_law.step(in, qmdotCmd);
  }

 private:
  std::shared_ptr<const nn::MlpModel> m_model;
  gnc::FixedModelSource m_source;
  gnc::PolicyGuidance m_law;
};

}  // namespace

std::unique_ptr<gnc::GuidanceLaw> makePolicyLaw(std::shared_ptr<const nn::MlpModel> model) {
  return std::make_unique<OwningPolicyLaw>(std::move(model));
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
