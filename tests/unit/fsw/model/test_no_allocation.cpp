// No model algorithm touches the heap (STYLE §4): counted over every call.

#include "tests/support/alloc_counter.hpp"
#include "fsw/model/target_rotation.hpp"
#include "tests/unit/fsw/model/model_fixtures.hpp"

namespace syncarm::model::test {
namespace {

TEST(NoAllocation, CounterSeesAnAllocation) {
  // The counter itself works, so a zero below means something.
  syncarm::test::AllocationScope scope;
  // Through a volatile pointer so the compiler cannot elide the pair.
  void* (*volatile allocate)(std::size_t) = &::operator new;
  void (*volatile release)(void*) = &::operator delete;
  release(allocate(64));
  EXPECT_EQ(scope.count(), 1u);
}

TEST(NoAllocation, AlgorithmsAllocateNothing) {
  const RobotModel m = loadServicer();
  RobotData d(m);
  Rng rng(11);
  const Configuration q = randomConfiguration(m, rng);
  const VectorU u = randomVector(m, rng, 0.5);
  const VectorU tau = randomVector(m, rng, 5.0);
  TargetState target;
  target.w << 0.01, 0.02, 0.05;
  const Eigen::Vector3d I(98.8, 48.8, 105.0);
  double sink = 0.0;
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());
  syncarm::test::AllocationScope scope;
  for (int k = 0; k < 100; ++k) {
    sink += forwardKinematics(m, d, q).p.x();
    sink += eeJacobian(m, d, q)(0, 0);
    sink += crba(m, d, q)(0, 0);
    sink += rnea(m, d, q, u, tau)[0];
    sink += nonlinearEffects(m, d, q, u)[0];
    sink += coriolisMatrix(m, d, q, u)(0, 0);
    sink += aba(m, d, q, u, tau)[0];
    sink += momentum(m, d, q, u).kineticEnergy;
    target = stepTargetRk4(I, target, 0.01);
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink + target.w.x()));
}

}  // namespace
}  // namespace syncarm::model::test
