#pragma once
// A faulty policy for the run-time assurance campaigns (issue 28, "RTA
// against faulty policies"): a guidance law whose command is another law's
// with Gaussian noise added to the network's output, i.e. to the clipped
// mean a = cmd / L before the flight's clip (SPEC §6: action = clip(mean) L):
//   cmd' = clip(cmd + sigma L n, -L, L),   n ~ N(0, 1) per joint.
// The noise is a pure function of the observation's bits and the joint (a
// counter-based draw: FNV-1a of the bits, a splitmix64 finalizer, Box-Muller
// on det:: math), so an episode's bits do not depend on threads or on the
// order episodes run in, on every CPU. Ground-side fault injection: sim only.
#include <memory>

#include "fsw/gnc/guidance.hpp"

namespace syncarm::sim {

/// `law` with output noise of standard deviation sigma (in units of the
/// rate limit L, rad/s) and the result clipped to L. Throws
/// std::invalid_argument for sigma < 0 or not finite, or L <= 0.
std::unique_ptr<gnc::GuidanceLaw> withOutputNoise(std::unique_ptr<gnc::GuidanceLaw> law,
                                                  double sigma, double rateLimit);

/// The standard normal draw of joint `joint` at observation `obs` (tests).
double outputNoise(const gnc::Observation& obs, int joint);

}  // namespace syncarm::sim
