// Forward kinematics and the EE Jacobian (SPEC §2; SPART's Jacob_EE).

#include "fsw/model/algorithms.hpp"

namespace syncarm::model {

RobotData::RobotData(const RobotModel& model)
    : H(MatrixU::Zero(model.dof(), model.dof())),
      C(MatrixU::Zero(model.dof(), model.dof())),
      tau(VectorU::Zero(model.dof())),
      udot(VectorU::Zero(model.dof())),
      Jee(Jacobian6U::Zero(6, model.dof())),
      Jbody(Jacobian6U::Zero(6, model.dof())),
      JbodyDot(Jacobian6U::Zero(6, model.dof())) {
  for (int i = 1; i <= model.n; ++i) {
    S[i] << model.axis[i], Eigen::Vector3d::Zero();
  }
}

const Transform& forwardKinematics(const RobotModel& model, RobotData& data,
                                   const Configuration& q) {
  data.oMi[0] = {q.q0.toRotationMatrix(), q.r0};
  for (int i = 1; i <= model.n; ++i) {
    const Transform& pl = model.jointPlacement[i];
    Transform& X = data.liMi[i];
    X.R.noalias() = pl.R * axisRotation(model.axis[i], q.qm[i - 1]);
    X.p = pl.p;
    data.oMi[i] = data.oMi[i - 1] * X;
  }
  data.oMee = data.oMi[model.n] * model.eePlacement;
  return data.oMee;
}

const Jacobian6U& eeJacobian(const RobotModel& model, RobotData& data, const Configuration& q) {
  const Transform& ee = forwardKinematics(model, data, q);
  Jacobian6U& J = data.Jee;
  const Eigen::Matrix3d& R0 = data.oMi[0].R;
  const Eigen::Vector3d r = ee.p - data.oMi[0].p;
  // Base angular rate w0 is given in B: the EE sees R0 w0, and v_EE gains w x r.
  J.block<3, 3>(0, 0) = R0;
  J.block<3, 3>(3, 0).noalias() = -skew(r) * R0;
  J.block<3, 3>(0, 3).setZero();
  J.block<3, 3>(3, 3).setIdentity();
  for (int i = 1; i <= model.n; ++i) {
    const Eigen::Vector3d a = data.oMi[i].R * model.axis[i];
    J.block<3, 1>(0, 5 + i) = a;
    J.block<3, 1>(3, 5 + i) = a.cross(ee.p - data.oMi[i].p);
  }
  return J;
}

}  // namespace syncarm::model
