#pragma once
// The joint-rate integrator of Figure 3 / SPEC §5: the guidance's joint-rate
// command (held for one 0.3 s agent step) is integrated at the control rate
// into the joint reference qm*; qmdot* is the command itself, clipped to
// the joint-rate limit here and nowhere else.

#include "fsw/gnc/gnc_config.hpp"

namespace syncarm::gnc {

/// `qmdot` with each joint clipped to +/- `limit` (rad/s): the one rate clamp.
inline ArmVector clipJointRates(const ArmVector& qmdot, double limit) {
  return qmdot.cwiseMax(-limit).cwiseMin(limit);
}

class JointRateIntegrator {
 public:
  /// Starts the reference at qm (rad) with a zero command.
  void reset(const ArmVector& qm);
  /// Holds a new command (rad/s), each joint clipped to +/- `limit`, from
  /// this tick on.
  void setCommand(const ArmVector& qmdotCmd, double limit) {
    m_qmdot = clipJointRates(qmdotCmd, limit);
  }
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
