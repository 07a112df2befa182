#pragma once
// The guidance each syncarm-mc episode flies: a fresh DLS baseline, or the
// flight policy law on one shared network, with an injected fault
// (--policy-noise) and inside the RTA guard when the episode config asks
// (sim::guardLaw). Ground tool: throws std::runtime_error.
#include <string>
#include <vector>

#include "sim/mc/campaign.hpp"

namespace syncarm::tools {

/// A fresh DLS baseline (issue 3) per episode, rate-limited as the episode's joints.
sim::GuidanceFactory dlsFactory();

/// The policy image, loaded once (with the acceptance check against the
/// public keys, if any) and shared read-only by every episode's guidance;
/// noise > 0: sim::withOutputNoise of that sigma.
sim::GuidanceFactory policyFactory(const std::string& image, const std::vector<std::string>& publicKeys,
                                   double noise);

}  // namespace syncarm::tools
