#include "fsw/gnc/singularity.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace syncarm::gnc {

ArmJacobian armJacobian(const model::Jacobian6U& Jee) {
  return Jee.block<6, kArmJoints>(0, 6);
}

double sigmaMin(const ArmJacobian& J) {
  const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(JJt, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
}

double manipulability(const ArmJacobian& J) {
  const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
  return std::sqrt(std::max(0.0, JJt.determinant()));
}

}  // namespace syncarm::gnc
