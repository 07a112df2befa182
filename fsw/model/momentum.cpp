// Total momentum and kinetic energy, summed body by body in I.

#include "fsw/model/passes.hpp"

namespace syncarm::model {

Momentum momentum(const RobotModel& model, RobotData& data, const Configuration& q,
                  const VectorU& u) {
  detail::velocityPass(model, data, q, u);
  Momentum out;
  for (int i = 0; i <= model.n; ++i) {
    const Vector6 h = model.inertia[i] * data.v[i];  // about body i's origin, in body i
    const Vector6 hI = data.oMi[i].forceToParent(h);  // about I's origin, in I
    out.angular += hI.head<3>();
    out.linear += hI.tail<3>();
    out.kineticEnergy += 0.5 * data.v[i].dot(h);
  }
  return out;
}

}  // namespace syncarm::model
