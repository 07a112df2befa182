#pragma once
// The flight's policy law (gnc::PolicyGuidance) on one network loaded from an
// image file, so the policy runs in the same in-process loop as the DLS
// baseline (SPEC §6), exactly as flight evaluates it.
#include <memory>
#include <string>

#include "fsw/gnc/guidance.hpp"
#include "fsw/nn/mlp.hpp"
#include "sim/mc/episode.hpp"

namespace syncarm::sim {

/// A guidance law running `model` (a loaded network, shared read-only by
/// every worker); each law has its own engine workspace, allocated here.
/// Its statuses are the flight law's (fsw/gnc/policy_guidance.hpp).
std::unique_ptr<gnc::GuidanceLaw> makePolicyLaw(std::shared_ptr<const nn::MlpModel> model);

/// `primary` as the flight runs it: alone when the flight table's run-time
/// assurance is off (ec.rta.params.enabled false), else inside the guard
/// (gnc::RtaGuidance) with the DLS baseline (default gains, ec's rate limit)
/// as the recovery law, as syncarm-fsw builds it. Throws std::runtime_error
/// when the guard or DLS refuses the configuration.
std::unique_ptr<gnc::GuidanceLaw> guardLaw(std::unique_ptr<gnc::GuidanceLaw> primary,
                                           const EpisodeConfig& ec);

/// Reads and checks a policy image file and packs it into a model.
/// With keys (non-empty), the full flight acceptance check (CRC, Ed25519)
/// runs; without, the structure only. Ground side: throws
/// std::runtime_error naming the file and the ImageStatus.
std::shared_ptr<const nn::MlpModel> loadPolicy(const std::string& path,
                                               const nn::TrustedKeys* keys);

}  // namespace syncarm::sim
