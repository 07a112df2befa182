#pragma once
// Reward of paper Eq. 11-13 (SPEC §6), with r~ in m and theta~ in rad:
//   U_k  = -|r~| + 10/(1 + r~_ax) + 10/(1 + r~_tx) + 10/(1 + theta~)   (Eq. 11)
//   dU   = U_k - U_{k-1}                                               (Eq. 12)
//   R_k  = dU if dU >= 0, else 1.5 dU                                  (Eq. 13)
// plus a bonus of 0.01 while r~_ax, r~_tx < 5 cm and theta~ < 5 deg.

#include "fsw/gnc/ee_state.hpp"

namespace syncarm::gnc {

/// The artificial potential field U of Eq. 11.
double potential(const EeErrors& e);

/// Parameters of the shaped reward (SPEC §6 defaults).
struct RewardParams {
  double negativeScale = 1.5;           ///< Eq. 13
  double bonus = 0.01;                  ///< per step inside the thresholds
  SuccessThresholds bonusThresholds{};  ///< position and angle used for the bonus
};

/// Stateful reward: remembers U_{k-1}.
class Reward {
 public:
  explicit Reward(const RewardParams& params = {}) : m_params(params) {}
  /// Sets U_{k-1} from the errors at reset (so the first step rewards progress).
  void reset(const EeErrors& e) { m_previous = potential(e); }
  /// Reward of the step that ended with errors e (Eq. 12-13 + bonus).
  double step(const EeErrors& e);

 private:
  RewardParams m_params;
  double m_previous = 0.0;
};

}  // namespace syncarm::gnc
