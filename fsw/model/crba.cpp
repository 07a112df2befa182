// Composite-rigid-body algorithm for H (RBDA §6.2) on a floating base,
// returned in SPART's coordinates: H_S = T' H_F T with T = diag(1, R0', 1).

#include "fsw/model/passes.hpp"

namespace syncarm::model {

const MatrixU& crba(const RobotModel& model, RobotData& data, const Configuration& q) {
  forwardKinematics(model, data, q);
  const Eigen::Matrix3d& R0 = data.oMi[0].R;
  MatrixU& H = data.H;
  for (int i = 0; i <= model.n; ++i) data.Ycrb[i] = model.inertia[i];
  for (int i = model.n; i >= 1; --i) {
    const int col = 5 + i;
    Vector6 F = data.Ycrb[i] * data.S[i];
    H(col, col) = model.axis[i].dot(F.head<3>());
    for (int j = i; j >= 1; --j) {
      F = data.liMi[j].forceToParent(F);
      if (j > 1) {
        H(4 + j, col) = H(col, 4 + j) = model.axis[j - 1].dot(F.head<3>());
      }
    }
    // F is now the joint's column of the base block, in B; rotate its linear part to I.
    H.block<3, 1>(0, col) = F.head<3>();
    H.block<3, 1>(3, col).noalias() = R0 * F.tail<3>();
    H.block<1, 6>(col, 0) = H.block<6, 1>(0, col).transpose();
    data.Ycrb[i - 1] += data.Ycrb[i].toParent(data.liMi[i]);
  }
  const Inertia& Y0 = data.Ycrb[0];
  const Eigen::Matrix3d hx = skew(Y0.h);
  H.topLeftCorner<3, 3>() = Y0.Io;
  H.block<3, 3>(0, 3).noalias() = hx * R0.transpose();
  H.block<3, 3>(3, 0) = H.block<3, 3>(0, 3).transpose();
  H.block<3, 3>(3, 3) = Y0.m * Eigen::Matrix3d::Identity();
  return H;
}

}  // namespace syncarm::model
