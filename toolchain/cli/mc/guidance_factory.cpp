#include "toolchain/cli/mc/guidance_factory.hpp"

#include <sodium.h>

#include <cstdio>
#include <stdexcept>

#include "fsw/gnc/dls_guidance.hpp"
#include "sim/mc/output_noise.hpp"
#include "sim/mc/policy_law.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace syncarm::tools {

sim::GuidanceFactory dlsFactory() {
  return [](const sim::EpisodeConfig& c) {
    auto g = std::make_unique<gnc::DlsGuidance>();
    gnc::DlsParams p;
    p.rateLimit = c.limits.jointRateCmd;
    if (g->configure(c.model, p) != gnc::Status::kOk) throw std::runtime_error("DLS configure");
    return std::unique_ptr<gnc::GuidanceLaw>(std::move(g));
  };
}

sim::GuidanceFactory policyFactory(const std::string& image, const std::vector<std::string>& publicKeys,
                                   double noise) {
  nn::TrustedKeys keys;
  if (!publicKeys.empty() && sodium_init() < 0) throw std::runtime_error("sodium_init failed");
  for (const std::string& k : publicKeys) {
    if (keys.count == nn::TrustedKeys::kCapacity) throw std::runtime_error("too many --public keys");
    keys.keys[keys.count++] = image::readPublicKey(k);
  }
  if (keys.count == 0) {
    std::fprintf(stderr, "syncarm mc: no --public key: image structure checked, signature not\n");
  }
  const std::shared_ptr<const nn::MlpModel> net = sim::loadPolicy(image, &keys);
  return [net, noise](const sim::EpisodeConfig& c) {
    std::unique_ptr<gnc::GuidanceLaw> law = sim::makePolicyLaw(net);
    if (noise > 0.0) law = sim::withOutputNoise(std::move(law), noise, c.limits.jointRateCmd);
    return sim::guardLaw(std::move(law), c);  // ec.rta.params.enabled: --rta
  };
}

}  // namespace syncarm::tools
