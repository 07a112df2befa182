#include "sim/mc/policy_law.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/gnc/policy_guidance.hpp"
#include "fsw/gnc/rta_guidance.hpp"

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

/// The guard with the laws it owns: the primary and a DLS recovery.
class OwningGuard final : public gnc::GuidanceLaw, public GuardedLaw {
 public:
  OwningGuard(std::unique_ptr<gnc::GuidanceLaw> primary, const EpisodeConfig& ec)
      : m_primary(std::move(primary)), m_guard(*m_primary, m_dls) {
    gnc::DlsParams p;
    p.rateLimit = ec.limits.jointRateCmd;
    if (m_dls.configure(ec.model, p) != gnc::Status::kOk) throw std::runtime_error("DLS configure");
    if (m_guard.configure(ec.model, ec.rta) != gnc::Status::kOk) {
      throw std::runtime_error("run-time assurance: the flight table's rta_* parameters refused");
    }
  }
  void reset() override { m_guard.reset(); }
  [[nodiscard]] gnc::Status step(const gnc::GuidanceInput& in, gnc::ArmVector& qmdotCmd) override {
    return m_guard.step(in, qmdotCmd);
  }
  const gnc::RtaReport& rtaReport() const override { return m_guard.report(); }

 private:
  std::unique_ptr<gnc::GuidanceLaw> m_primary;
  gnc::DlsGuidance m_dls;
  gnc::RtaGuidance m_guard;
};

}  // namespace

std::unique_ptr<gnc::GuidanceLaw> guardLaw(std::unique_ptr<gnc::GuidanceLaw> primary,
                                           const EpisodeConfig& ec) {
  if (!ec.rta.params.enabled) return primary;
  return std::make_unique<OwningGuard>(std::move(primary), ec);
}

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
