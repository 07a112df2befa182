#pragma once
// The joint-rate integrator of Figure 3 / SPEC §5: the guidance's joint-rate
// command (held for one 0.3 s agent step) is integrated at the control rate
// into the joint reference qm*; qmdot* is the command itself.

#include "fsw/gnc/gnc_config.hpp"

namespace syncarm::gnc {

class JointRateIntegrator {
 public:
  /// Starts the reference at qm (rad) with a zero command.
  void reset(const ArmVector& qm);
  /// Holds a new command (rad/s) from the next tick on.
  void setCommand(const ArmVector& qmdotCmd) { m_qmdot = qmdotCmd; }
  /// Reference for the current tick: qm* (rad) and qmdot* (rad/s).
  const ArmVector& qmStar() const { return m_qm; }
  const ArmVector& qmdotStar() const { return m_qmdot; }
  /// Advances qm* by one control period dt (s), forward Euler (exact for a
  /// command held over the period).
  void advance(double dt) { m_qm += dt * m_qmdot; }

 private:
  ArmVector m_qm = ArmVector::Zero();
  ArmVector m_qmdot = ArmVector::Zero();
};

}  // namespace syncarm::gnc
