// Forward kinematics and the EE Jacobian (SPEC §2; SPART's Jacob_EE).

#include "fsw/model/algorithms.hpp"
#include "fsw/model/joint_axis.hpp"

namespace syncarm::model {

void specializeJoints(RobotModel& model, bool enable) {
  for (int i = 1; i <= model.n; ++i) {
    model.jointKind[i] = JointKind::kGeneric;
    model.axisSign[i] = 1.0;
    const Eigen::Vector3d& a = model.axis[i];
    // Exact comparisons on purpose: only an exact unit axis and an exact
    // identity make the dropped terms exact zeros (joint_axis.hpp).
    if (!enable || model.jointPlacement[i].R != Eigen::Matrix3d::Identity()) continue;
    for (int k = 0; k < 3; ++k) {
      const int o1 = (k + 1) % 3;
      const int o2 = (k + 2) % 3;
      if (a(o1) == 0.0 && a(o2) == 0.0 && (a(k) == 1.0 || a(k) == -1.0)) {
        model.jointKind[i] = static_cast<JointKind>(static_cast<int>(JointKind::kAxisX) + k);
        model.axisSign[i] = a(k);
      }
    }
  }
}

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
    detail::withJoint(model, i, [&](const auto& J) {
      const Transform& pl = model.jointPlacement[i];
      Transform& X = data.liMi[i];
      J.setRotation(X.R, pl, q.qm[i - 1]);
      X.p = pl.p;
      data.oMi[i] = J.compose(data.oMi[i - 1], X);
    });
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
