#pragma once
// One closed-loop step, written once (SPEC §4-§6): what the flight tasks,
// the reference runner (sim/mc/episode.cpp) and the simulator's truth
// (sim/mc/episode_truth.cpp) all run, so the three cannot drift apart.
//   sense():      state -> measured EE (FK + J_EE u) -> EE errors -> sigma_min
//                 -> the SPEC §6 observation;
//   guide():      the guidance law on a sensing -> the joint-rate command;
//   ControlLoop:  one control tick: base reference q0*(t), qm* and qmdot*
//                 from the latched command, the Eq. 8 controller, then
//                 qm* += dt qmdot*.
// Time is tick * dt (integer ticks, no accumulated rounding). Pure maths:
// no heap after configure(), no exceptions.
#include <cstdint>

#include "fsw/gnc/base_trajectory.hpp"
#include "fsw/gnc/controller.hpp"
#include "fsw/gnc/guidance.hpp"
#include "fsw/gnc/joint_rate_integrator.hpp"

namespace syncarm::gnc {

/// What one look at the robot state gives.
struct Sensing {
  EeState measured;                               ///< FK + J_EE u of the state, in I
  EeErrors errors;                                ///< desired - measured (SPEC §6)
  double sigmaMin = 0.0;                          ///< of the 6x7 arm Jacobian
  Observation observation = Observation::Zero();  ///< SPEC §6, raw SI, in B
};

/// Senses the state x against the desired EE state. `data` is the model's
/// workspace (its J_EE is left at x).
Sensing sense(const model::RobotModel& model, model::RobotData& data, const RobotState& x,
              const EeState& desired);

/// The law's command from the sensing `s` of the state x and the target
/// state `target` (q_IT, w_T in T) at time t (s since the start of the
/// episode). The law's status; on any but kOk, cmd is zero.
[[nodiscard]] Status guide(GuidanceLaw& law, const Sensing& s, const RobotState& x,
                           const EeState& desired, const model::TargetState& target, double t,
                           ArmVector& cmd);

/// The control tick: the synchronized base trajectory, the integrated arm
/// reference and the Eq. 8 controller. One per control thread.
class ControlLoop {
 public:
  /// Init time. kOk, or the controller's kBadArgument; dt > 0 is the tick (s).
  [[nodiscard]] Status configure(const model::RobotModel& model, const ControllerGains& gains,
                                 const ActuatorLimits& limits, double dt);
  /// Start of an episode at the state x: the base trajectory from its base,
  /// qm* from its joints, the saturation counters zeroed.
  void reset(const RobotState& x);
  /// Control tick `tick` of the episode at the state x, following the
  /// command `qmdotCmd` (clipped to the joint-rate limit): the torque into
  /// `out`, then qm* advances by one tick whatever the controller's status.
  [[nodiscard]] Status tick(const RobotState& x, const ArmVector& qmdotCmd, std::int64_t tick,
                            ControlOutput& out);
  /// The synchronized base reference q0* at control tick `tick`.
  BaseReference baseReference(std::int64_t tick) const;
  double dt() const { return m_dt; }
  const FeedbackLinearizationController& controller() const { return m_controller; }
  const SaturationCounters& counters() const { return m_controller.counters(); }

 private:
  FeedbackLinearizationController m_controller;
  BaseTrajectory m_base;
  JointRateIntegrator m_integrator;
  double m_jointRateLimit = 0.0;  ///< rad/s
  double m_dt = 0.0;              ///< s
};

}  // namespace syncarm::gnc
