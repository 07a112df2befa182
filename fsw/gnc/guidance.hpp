#pragma once
// The guidance interface shared by the neural network and the classical DLS
// baseline (SPEC §6): once per agent step (0.3 s), observation and state in,
// seven joint-rate commands out (rad/s, |.| <= 3 deg/s each).

#include "fsw/gnc/ee_state.hpp"
#include "fsw/model/target_rotation.hpp"

namespace syncarm::gnc {

/// Everything a guidance law may read at one agent step.
struct GuidanceInput {
  const Observation& observation;  ///< SPEC §6, raw SI, in B
  const RobotState& state;         ///< measured robot state
  const EeState& desired;          ///< desired EE state, in I
  const EeState& measured;         ///< measured EE state, in I
  double t = 0.0;                  ///< s since the start of the episode
  /// The target's attitude q_IT and body rate w_T (rad/s, in T), the nav
  /// state's target_q / target_w; its CoM is I's origin (SPEC §2). The run-
  /// time assurance guard needs it (fsw/gnc/rta_guidance.hpp); the other
  /// laws ignore it. nullptr: not known (the guard refuses the step).
  const model::TargetState* target = nullptr;
};

/// A guidance law. Implementations allocate nothing in step().
class GuidanceLaw {
 public:
  virtual ~GuidanceLaw() = default;
  /// Start of an episode.
  virtual void reset() {}
  /// Joint-rate command for the next agent step, rad/s, clipped to the limit.
  /// On any status other than kOk, qmdotCmd is zero.
  [[nodiscard]] virtual Status step(const GuidanceInput& in, ArmVector& qmdotCmd) = 0;
};

}  // namespace syncarm::gnc
