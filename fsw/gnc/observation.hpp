#pragma once
// The 32-element observation of SPEC §6 / paper Eq. 9, raw SI values in B:
//   [qm (7, rad), qmdot (7, rad/s), r~ (3, m), DCM~ (9, row-major),
//    v~ (3, m/s), w~ (3, rad/s)],
// errors = desired - measured EE state, vectors rotated into B by R_IB^T,
// DCM~ = R_EE^T R* (both in I). Normalization belongs to the policy image.

#include "fsw/gnc/ee_state.hpp"

namespace syncarm::gnc {

/// Offsets of the blocks inside the observation.
inline constexpr int kObsQm = 0;
inline constexpr int kObsQmdot = 7;
inline constexpr int kObsR = 14;
inline constexpr int kObsDcm = 17;
inline constexpr int kObsV = 26;
inline constexpr int kObsW = 29;

/// Builds the observation from the state x, the measured and desired EE states.
Observation buildObservation(const RobotState& x, const EeState& ee, const EeState& desired);

}  // namespace syncarm::gnc
