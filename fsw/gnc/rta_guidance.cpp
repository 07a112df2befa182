#include "fsw/gnc/rta_guidance.hpp"

#include <algorithm>

namespace syncarm::gnc {
namespace {

/// The checks the recovery's command must pass (not sigma, not growth).
constexpr std::uint32_t kRecoveryChecks =
    kRtaClearance | kRtaJoints | kRtaOutput | kRtaLawStatus | kRtaPredict;
/// The recovery's checks that a command may fail and still fly, when it
/// leaves the margin no worse than the zero command.
constexpr std::uint32_t kRecoverable = kRtaClearance | kRtaJoints;

bool inputOk(const GuidanceInput& in) {
  const RobotState& x = in.state;
  if (x.q.qm.size() != kArmJoints || x.u.size() != kDof) return false;
  if (!in.observation.allFinite() || !x.u.allFinite() || !x.q.qm.allFinite() ||
      !x.q.r0.allFinite() || !x.q.q0.coeffs().allFinite() || !(x.q.q0.norm() > 0.5)) {
    return false;
  }
  const model::TargetState* t = in.target;
  return t != nullptr && t->q.coeffs().allFinite() && t->q.norm() > 0.5 && t->w.allFinite() &&
         in.measured.R.allFinite() && in.measured.p.allFinite() && in.desired.R.allFinite() &&
         in.desired.p.allFinite();
}

}  // namespace

Status RtaGuidance::configure(const model::RobotModel& model, const RtaSetup& setup) {
  m_configured = false;
  if (m_envelope.configure(model, setup) != Status::kOk) return Status::kBadArgument;
  m_params = setup.params;
  m_configured = true;
  reset();
  return Status::kOk;
}

void RtaGuidance::reset() {
  m_primary.reset();
  m_recovery.reset();
  m_mode = RtaMode::kPrimary;
  m_report = RtaReport{};
  m_recoverySteps = 0;
  m_runPosition = m_runAngle = 0;
  m_haveLast = false;
}

void RtaGuidance::enter(RtaMode mode) {
  if (mode == m_mode) return;
  m_mode = mode;
  m_report.switched = true;
  if (mode == RtaMode::kRecovery) ++m_report.toRecovery;
  if (mode == RtaMode::kPrimary) ++m_report.toPrimary;
  if (mode == RtaMode::kHold) ++m_report.toHold;
  m_recoverySteps = 0;
  m_runPosition = m_runAngle = 0;  // the growth run is the primary's record, from now on
}

void RtaGuidance::trackGrowth(const GuidanceInput& in) {
  const EeErrors e = eeErrors(in.state.q.q0, in.measured, in.desired);
  if (m_haveLast && m_mode == RtaMode::kPrimary) {
    m_runPosition = e.rNorm - m_lastPosition > m_params.growthPosition ? m_runPosition + 1 : 0;
    m_runAngle = e.theta - m_lastAngle > m_params.growthAngle ? m_runAngle + 1 : 0;
  }
  m_lastPosition = e.rNorm;
  m_lastAngle = e.theta;
  m_haveLast = true;
  m_report.growthRun = std::max(m_runPosition, m_runAngle);
}

Status RtaGuidance::recover(const GuidanceInput& in, ArmVector& qmdotCmd) {
  ArmVector r;
  const Status rs = m_recovery.step(in, r);
  if (rs != Status::kOk) r.setZero();
  m_report.recoveryAsked = true;
  // The recovery's floor is rta_recovery_clearance_m, below the keep-out.
  const RtaExtra floor{m_params.recoveryClearance - m_envelope.setup().clearance.keepOut, 0.0, 0.0};
  m_report.recoveryFired =
      m_envelope.check(in.state, *in.target, r, floor, m_report.recovery) & kRecoveryChecks;
  if (rs != Status::kOk) m_report.recoveryFired |= kRtaLawStatus;
  if ((m_report.recoveryFired & kRecoverable) != 0 && (m_report.recoveryFired & ~kRecoverable) == 0) {
    // Below its floor, or at a joint margin, the recovery may not clear it
    // in one step: it flies while it leaves each failed margin no worse
    // than stopping would (HOLD's zero command: the arm stops, the base and
    // the target move on).
    const RtaMargins& mr = m_report.recovery;
    RtaMargins& ms = m_report.stop;
    (void)m_envelope.check(in.state, *in.target, ArmVector::Zero(), RtaExtra{}, ms);
    m_report.stopAsked = true;
    if (mr.clearance >= ms.clearance) m_report.recoveryFired &= ~kRtaClearance;
    if (mr.joint >= ms.joint) m_report.recoveryFired &= ~kRtaJoints;
  }
  if (m_report.recoveryFired == 0) {
    ++m_recoverySteps;
    m_report.recoverySteps = m_recoverySteps;
    m_report.mode = RtaMode::kRecovery;
    qmdotCmd = r;
    return Status::kOk;
  }
  enter(RtaMode::kHold);
  m_report.mode = RtaMode::kHold;
  return Status::kHold;
}

Status RtaGuidance::step(const GuidanceInput& in, ArmVector& qmdotCmd) {
  qmdotCmd.setZero();
  if (!m_configured) return Status::kNotConfigured;
  if (!m_params.enabled) return m_primary.step(in, qmdotCmd);  // off: the primary alone
  RtaReport& rep = m_report;
  rep.mode = m_mode;
  rep.switched = rep.recoveryAsked = rep.stopAsked = false;
  rep.primaryFired = rep.recoveryFired = 0;
  rep.primary = rep.recovery = rep.stop = RtaMargins{};
  if (!inputOk(in)) return Status::kBadArgument;
  if (m_mode == RtaMode::kHold) return Status::kHold;  // latched: left by reset()

  trackGrowth(in);
  ArmVector p;
  const Status ps = m_primary.step(in, p);
  if (ps == Status::kNotConfigured) return Status::kNotConfigured;  // no policy: the caller holds
  if (ps != Status::kOk) p.setZero();
  const bool returning = m_mode == RtaMode::kRecovery;
  const RtaExtra extra =
      returning ? RtaExtra{m_params.returnClearance, m_params.returnSigma, m_params.returnJoint}
                : RtaExtra{};
  rep.primaryFired = m_envelope.check(in.state, *in.target, p, extra, rep.primary);
  if (ps != Status::kOk) rep.primaryFired |= kRtaLawStatus;
  if (!returning && rep.growthRun >= m_params.growthSteps) rep.primaryFired |= kRtaGrowth;

  if (!returning && rep.primaryFired == 0) {
    qmdotCmd = p;
    return Status::kOk;
  }
  if (returning && m_recoverySteps >= m_params.dwellSteps && rep.primaryFired == 0 &&
      rep.toPrimary < m_params.maxReturns) {
    enter(RtaMode::kPrimary);
    rep.mode = RtaMode::kPrimary;
    rep.recoverySteps = 0;
    qmdotCmd = p;
    return Status::kOk;
  }
  enter(RtaMode::kRecovery);  // no-op while already recovering
  return recover(in, qmdotCmd);
}

}  // namespace syncarm::gnc
