#pragma once
// Singularity measure of the arm (SPEC §4): sigma_min, the smallest singular
// value of the 6 x 7 arm Jacobian J_m (the qmdot columns of J_EE, rows
// [w; v]; angular rows in rad/s per rad/s, linear rows in m/s per rad/s).
// sigma_min = sqrt(lambda_min(J_m J_m^T)); it is invariant to the frame the
// rows are expressed in. The arm is singular when sigma_min < threshold.

#include "fsw/config/flight_keys.hpp"
#include "fsw/gnc/gnc_config.hpp"
#include "fsw/model/config.hpp"

namespace syncarm::gnc {

/// Default singularity threshold on sigma_min (mixed units, see above): the
/// flight table's singularity_threshold row (0.01).
inline constexpr double kDefaultSingularityThreshold =
    config::defaultSi(config::FlightKey::kSingularityThreshold);

/// The arm block (columns 6..12) of a 6 x 13 EE Jacobian.
ArmJacobian armJacobian(const model::Jacobian6U& Jee);

/// Smallest singular value of a 6 x 7 Jacobian (fixed-size, no allocation).
double sigmaMin(const ArmJacobian& J);

/// Manipulability sqrt(det(J J^T)) (Yoshikawa), used by the DLS null-space term.
double manipulability(const ArmJacobian& J);

}  // namespace syncarm::gnc
