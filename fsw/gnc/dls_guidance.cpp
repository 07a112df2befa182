#include "fsw/gnc/dls_guidance.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "fsw/core/det_math.hpp"
#include "fsw/gnc/observation.hpp"
#include "fsw/model/rotation.hpp"

namespace syncarm::gnc {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

}  // namespace

Status DlsGuidance::configure(const model::RobotModel& model, const DlsParams& params) {
  if (model.n != kArmJoints || !(params.rateLimit > 0.0) || !(params.fdStep > 0.0)) {
    return Status::kBadArgument;
  }
  m_model = &model;
  m_data.emplace(model);
  m_params = params;
  m_probe = model::Configuration::zero(model);
  return Status::kOk;
}

Vector6 DlsGuidance::taskTwist(const GuidanceInput& in, const model::Jacobian6U& J) const {
  const Eigen::Matrix3d RIB = in.state.q.q0.toRotationMatrix();
  Eigen::Matrix3d dcm;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) dcm(i, j) = in.observation(kObsDcm + 3 * i + j);
  }
  Vector6 xi;
  // Feed-forward: the desired EE twist less what the base motion alone gives.
  const Vector6 baseTwist = J.leftCols<6>() * in.state.u.head<6>();
  xi.head<3>() = in.desired.w - baseTwist.head<3>();
  xi.tail<3>() = in.desired.v - baseTwist.tail<3>();
  xi.head<3>() += m_params.kRot * (in.measured.R * model::rotationVector(dcm));
  xi.tail<3>() += m_params.kPos * (RIB * in.observation.segment<3>(kObsR));
  return xi;
}

ArmVector DlsGuidance::nullSpaceGradient(const model::Configuration& q, double logW0) {
  ArmVector g;
  m_probe.r0 = q.r0;
  m_probe.q0 = q.q0;
  for (int i = 0; i < kArmJoints; ++i) {
    m_probe.qm = q.qm;
    m_probe.qm(i) += m_params.fdStep;
    const double w = manipulability(armJacobian(model::eeJacobian(*m_model, *m_data, m_probe)));
    g(i) = (det::log(std::max(w, 1e-300)) - logW0) / m_params.fdStep;
  }
  return g;
}

Status DlsGuidance::step(const GuidanceInput& in, ArmVector& qmdotCmd) {
  qmdotCmd.setZero();
  if (m_model == nullptr) return Status::kNotConfigured;
  if (!in.observation.allFinite() || !in.state.u.allFinite() ||
      in.state.q.qm.size() != kArmJoints) {
    return Status::kBadArgument;
  }
  const model::Jacobian6U& Jee = model::eeJacobian(*m_model, *m_data, in.state.q);
  const Vector6 xi = taskTwist(in, Jee);
  const ArmJacobian Jm = armJacobian(Jee);
  m_sigmaMin = sigmaMin(Jm);
  const double w0 = manipulability(Jm);

  double lambda2 = m_params.lambda0 * m_params.lambda0;
  if (m_sigmaMin < m_params.epsilon) {
    const double r = m_sigmaMin / m_params.epsilon;
    lambda2 += m_params.lambdaMax * m_params.lambdaMax * (1.0 - r * r);
  }
  const Matrix6 JJt = Jm * Jm.transpose();
  const Eigen::LDLT<Matrix6> damped(JJt + lambda2 * Matrix6::Identity());
  ArmVector qmdot = Jm.transpose() * damped.solve(xi);

  if (m_params.kNull > 0.0) {
    const ArmVector z =
        m_params.kNull * nullSpaceGradient(in.state.q, det::log(std::max(w0, 1e-300)));
    // Exact projector I - J^+ J (J^+ = J^T (J J^T)^-1); the tiny diagonal only
    // keeps the factorization defined at an exact singularity.
    const Eigen::LDLT<Matrix6> plain(JJt + 1e-12 * Matrix6::Identity());
    qmdot += z - Jm.transpose() * plain.solve(Jm * z);
  }

  const double peak = qmdot.cwiseAbs().maxCoeff();
  if (peak > m_params.rateLimit) qmdot *= m_params.rateLimit / peak;
  if (!qmdot.allFinite()) return Status::kBadArgument;
  qmdotCmd = qmdot;
  return Status::kOk;
}

}  // namespace syncarm::gnc
