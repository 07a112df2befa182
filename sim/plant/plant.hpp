#pragma once
// The dynamics plant (issue 3, SPEC §4): the 13-DoF free-flying robot,
// forward dynamics by ABA, and the torque-free target (Eq. 3), integrated
// together by classical RK4 over one control period with the generalized
// force held (zero-order hold). The period may be split into `substeps`
// equal RK4 steps (convergence checks). The plant owns its own copy of the
// model, which the mismatch option perturbs (SPEC §4).

#include <array>
#include <optional>

#include "fsw/model/algorithms.hpp"
#include "fsw/model/target_rotation.hpp"

namespace syncarm::sim {

/// The true state of the simulated world.
struct PlantState {
  model::Configuration q;     ///< r0 (I, m), q0 = q_IB, qm (rad)
  model::VectorU u;           ///< [w0 (B), r0dot (I), qmdot] (rad/s, m/s)
  model::TargetState target;  ///< q_IT and w_T (in T)
};

/// Scales body i's mass by massFactor[i] and its rotational inertia about its
/// own CoM by inertiaFactor[i], keeping the CoM (the mismatch campaign).
void perturbInertias(model::RobotModel& model,
                     const std::array<double, model::kMaxBodies>& massFactor,
                     const std::array<double, model::kMaxBodies>& inertiaFactor);

class Plant {
 public:
  /// model: copied; targetInertia: principal moments (kg m^2); substeps >= 1.
  void configure(const model::RobotModel& model, const Eigen::Vector3d& targetInertia,
                 int substeps = 1);
  /// The plant's model (mutable for perturbInertias before reset()).
  model::RobotModel& model() { return m_model; }
  void reset(const PlantState& s) { m_state = s; }
  const PlantState& state() const { return m_state; }
  /// Advances by dt (s) with tau held (size 6 + n; [n0 (B), f0 (I), taum]).
  void step(const model::VectorU& tau, double dt);

 private:
  struct Derivative {
    Eigen::Vector3d r0dot;
    Eigen::Vector4d q0dot;
    model::VectorJ qmdot;
    model::VectorU udot;
  };
  Derivative derivative(const model::Configuration& q, const model::VectorU& u,
                        const model::VectorU& tau);
  void rk4(const model::VectorU& tau, double h);

  model::RobotModel m_model;
  std::optional<model::RobotData> m_data;
  Eigen::Vector3d m_targetInertia = Eigen::Vector3d::Ones();
  int m_substeps = 1;
  PlantState m_state;
};

}  // namespace syncarm::sim
