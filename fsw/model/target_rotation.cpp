#include "fsw/model/target_rotation.hpp"

namespace syncarm::model {

Eigen::Vector3d eulerRate(const Eigen::Vector3d& I, const Eigen::Vector3d& w) {
  // Principal axes: I diagonal, so (I w) x w divides component-wise.
  return {(I.y() - I.z()) * w.y() * w.z() / I.x(), (I.z() - I.x()) * w.z() * w.x() / I.y(),
          (I.x() - I.y()) * w.x() * w.y() / I.z()};
}

Eigen::Vector4d quaternionRate(const Eigen::Quaterniond& q, const Eigen::Vector3d& w) {
  const Eigen::Quaterniond p = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  return 0.5 * p.coeffs();  // Eigen's coeffs() order is [x, y, z, w]
}

TargetState stepTargetRk4(const Eigen::Vector3d& I, const TargetState& s, double dt) {
  auto at = [&](const Eigen::Vector4d& dq, const Eigen::Vector3d& dw, double h) {
    TargetState t;
    t.q.coeffs() = s.q.coeffs() + h * dq;
    t.w = s.w + h * dw;
    return t;
  };
  const Eigen::Vector4d q1 = quaternionRate(s.q, s.w);
  const Eigen::Vector3d w1 = eulerRate(I, s.w);
  const TargetState s2 = at(q1, w1, 0.5 * dt);
  const Eigen::Vector4d q2 = quaternionRate(s2.q, s2.w);
  const Eigen::Vector3d w2 = eulerRate(I, s2.w);
  const TargetState s3 = at(q2, w2, 0.5 * dt);
  const Eigen::Vector4d q3 = quaternionRate(s3.q, s3.w);
  const Eigen::Vector3d w3 = eulerRate(I, s3.w);
  const TargetState s4 = at(q3, w3, dt);
  const Eigen::Vector4d q4 = quaternionRate(s4.q, s4.w);
  const Eigen::Vector3d w4 = eulerRate(I, s4.w);
  TargetState out = at((q1 + 2.0 * q2 + 2.0 * q3 + q4) / 6.0, (w1 + 2.0 * w2 + 2.0 * w3 + w4) / 6.0,
                       dt);
  out.q.normalize();
  return out;
}

Eigen::Vector3d targetAngularMomentum(const Eigen::Vector3d& I, const TargetState& s) {
  return s.q * I.cwiseProduct(s.w);
}

double targetKineticEnergy(const Eigen::Vector3d& I, const TargetState& s) {
  return 0.5 * s.w.dot(I.cwiseProduct(s.w));
}

}  // namespace syncarm::model
