#include "fsw/gnc/rta_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fsw/core/det_math.hpp"
#include "fsw/gnc/singularity.hpp"
#include "fsw/model/algorithms.hpp"

namespace syncarm::gnc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool finiteNonNegative(double x) {
  return std::isfinite(x) && x >= 0.0;
}

/// The URDF gives no position limit when lower >= upper (0, 0), and the
/// model stores +-1e300 when there is no <limit> at all.
bool limited(const model::JointLimits& l) {
  return l.lower < l.upper && l.upper - l.lower < 1e30;
}

bool paramsOk(const RtaSetup& s) {
  const RtaParams& p = s.params;
  if (!finiteNonNegative(p.recoveryClearance) || p.recoveryClearance > s.clearance.keepOut) return false;
  const double nonNegative[] = {p.jointMargin,         p.returnClearance, p.returnSigma,
                                p.returnJoint,         p.growthPosition,  p.growthAngle,
                                s.singularityThreshold};
  for (double x : nonNegative) {
    if (!finiteNonNegative(x)) return false;
  }
  return std::isfinite(p.sigmaMin) && p.sigmaMin > s.singularityThreshold && p.dwellSteps >= 1 &&
         p.growthSteps >= 1 && std::isfinite(s.stepS) && s.stepS > 0.0 &&
         std::isfinite(s.rateLimit) && s.rateLimit > 0.0;
}

}  // namespace

Eigen::Quaterniond rotationQuaternion(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (!(angle > 0.0)) return Eigen::Quaterniond::Identity();
  double s = 0.0, c = 1.0;
  det::sincos(0.5 * angle, s, c);
  const Eigen::Vector3d v = (s / angle) * phi;
  return Eigen::Quaterniond(c, v.x(), v.y(), v.z());
}

Status RtaEnvelope::configure(const model::RobotModel& model, const RtaSetup& setup) {
  m_model = nullptr;
  if (model.n != kArmJoints || !paramsOk(setup) || (setup.groups & ~unsigned{kGroupAll}) != 0u) {
    return Status::kBadArgument;
  }
  const double room = 2.0 * (setup.params.jointMargin + setup.params.returnJoint);
  for (int i = 0; i < kArmJoints; ++i) {
    const model::JointLimits& l = model.limits[static_cast<std::size_t>(i + 1)];
    const auto j = static_cast<std::size_t>(i);
    m_lower[j] = limited(l) ? l.lower : -kInf;
    m_upper[j] = limited(l) ? l.upper : kInf;
    if (limited(l) && !(l.upper - l.lower > room)) return Status::kBadArgument;
  }
  if (m_monitor.configure(model.n, setup.clearance) != Status::kOk) return Status::kBadArgument;
  m_setup = setup;
  m_data.emplace(model);
  m_q = model::Configuration::zero(model);
  // A float32 policy action scale of 3 deg/s may round up by half an ulp
  // (2^-24 relative): such a command is at the limit, not above it.
  m_rateBound = setup.rateLimit + setup.rateLimit * 0x1p-23;
  m_model = &model;
  return Status::kOk;
}

double RtaEnvelope::jointMargin() const {
  double m = kInf;
  for (int i = 0; i < kArmJoints; ++i) {
    const auto j = static_cast<std::size_t>(i);
    m = std::min(m, std::min(m_q.qm(i) - m_lower[j], m_upper[j] - m_q.qm(i)));
  }
  return m;
}

std::uint32_t RtaEnvelope::check(const RobotState& x, const model::TargetState& target,
                                 const ArmVector& cmd, const RtaExtra& extra, RtaMargins& m) {
  m = RtaMargins{};
  if (m_model == nullptr) return kRtaPredict;
  std::uint32_t fired = 0;
  m.rate = cmd.allFinite() ? m_setup.rateLimit - cmd.cwiseAbs().maxCoeff() : -kInf;
  if (!cmd.allFinite()) return kRtaOutput;
  if (cmd.cwiseAbs().maxCoeff() > m_rateBound) fired |= kRtaOutput;

  const double dt = m_setup.stepS;
  m_q.r0 = x.q.r0 + dt * x.u.segment<3>(3);
  m_q.q0 = (x.q.q0.normalized() * rotationQuaternion(dt * x.u.head<3>())).normalized();
  m_q.qm = x.q.qm + dt * cmd;
  m_oMt.R = (target.q.normalized() * rotationQuaternion(dt * target.w)).toRotationMatrix();
  m_oMt.p.setZero();

  // eeJacobian runs forwardKinematics: the monitor reads the same frames.
  const double sigma = sigmaMin(armJacobian(model::eeJacobian(*m_model, *m_data, m_q)));
  if (m_monitor.check(*m_model, *m_data, m_oMt, m_result, m_setup.groups) != Status::kOk) {
    fired |= kRtaPredict;  // a non-finite predicted pose: the safe value, a violation
  }
  m.clearance = m_result.clearance - m_setup.clearance.keepOut;
  m.pair = static_cast<std::uint32_t>(m_result.pairIndex);
  m.sigma = sigma - m_setup.params.sigmaMin;
  m.joint = jointMargin() - m_setup.params.jointMargin;
  if (!(m.clearance >= extra.clearance)) fired |= kRtaClearance;
  if (!(m.sigma >= extra.sigma)) fired |= kRtaSigma;
  if (!(m.joint >= extra.joint)) fired |= kRtaJoints;
  return fired;
}

}  // namespace syncarm::gnc
