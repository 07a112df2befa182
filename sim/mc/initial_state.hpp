#pragma once
// The states a scenario sample fixes (SPEC §4): the synchronized initial
// plant state and the desired EE state at any target state. Every layer
// starts an episode from initialState() (runner, simulator, mission).

#include "fsw/gnc/ee_state.hpp"
#include "sim/plant/plant.hpp"
#include "sim/scenario/scenario.hpp"

namespace syncarm::sim {

/// The synchronized initial state of `sample` for an arm of `n` joints:
/// base at -distance along z_I, attitude Eq. 15, w0 = [wT + w_err, 0, 0] in B
/// (Eq. 14 / 16), target at rest orientation spinning at wT about z_T.
PlantState initialState(const ScenarioSample& sample, int n);

/// Desired EE state at the target state s: the capture pose fixed in T.
gnc::EeState desiredEeState(const ScenarioSample& sample, const model::TargetState& s);

}  // namespace syncarm::sim
