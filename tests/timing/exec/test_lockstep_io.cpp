// Lockstep I/O with an external simulator: sensor data written by the clock's
// thread into an external-input port before release(k) is latched by the
// jobs released at k; the control job's output is read back after
// waitForJob() (lockstep egress) and applied by the simulator over [k, k+1).
// The closed loop equals a hand-written zero-delay loop bit for bit, in one
// thread and one thread per group.

#include <gtest/gtest.h>

#include <cstring>

#include "tests/timing/exec/rig.hpp"
#include "tests/timing/exec/synthetic_mission.hpp"

namespace syncarm::test {
namespace {

using exec::Mode;
using exec::Status;
using exec::Threading;

constexpr Setpoint kGoal{{0.4, -0.3}, 0.0, 0.0};
constexpr std::uint64_t kTicks = 3'000;

/// Controller task: PD on the latched sensor value (mode SYNC after tick 0).
class SensorController final : public exec::Task {
 public:
  SensorController(const exec::Port<PlantState>& sensor, exec::Port<Command>& cmd)
      : in(sensor), m_cmd(cmd) {}
  const char* name() const noexcept override { return "controller"; }
  void step(exec::TaskContext& ctx) noexcept override {
    bool sat = false;
    m_cmd.write(controlLaw(in.get(), kGoal, ctx.mode(), sat));
  }
  exec::Input<PlantState> in;

 private:
  exec::Port<Command>& m_cmd;
};

std::uint64_t referenceLoop(PlantState& x) {
  std::uint64_t h = kFnvBasis;
  for (std::uint64_t k = 0; k < kTicks; ++k) {
    bool sat = false;
    const Command u = controlLaw(x, kGoal, Mode::kSync, sat);
    x = plantStep(x, u);
    h = fnv1a(h, &x, sizeof x);
  }
  return h;
}

std::uint64_t executiveLoop(Threading threading, PlantState& x) {
  auto rig = makeRig();
  exec::Port<PlantState> sensor{"sensor", kInitialState};
  exec::Port<Command> cmd{"cmd"};
  SensorController ctl(sensor, cmd);
  EXPECT_EQ(rig->configure(exec::kFlightRateGroups, threading), Status::kOk);
  EXPECT_EQ(rig->ex.addExternalInput(sensor), Status::kOk);
  EXPECT_EQ(rig->ex.addExternalInput(sensor), Status::kBadConfig);  // one writer
  EXPECT_EQ(rig->ex.addTask(exec::kControl, ctl), Status::kOk);
  EXPECT_EQ(rig->ex.addInput(exec::kControl, ctl.in), Status::kOk);
  EXPECT_EQ(rig->ex.addOutput(exec::kControl, cmd), Status::kOk);
  EXPECT_EQ(rig->ex.waitForJob(exec::kControl, 0), Status::kWrongState);  // not running
  EXPECT_EQ(rig->ex.start(), Status::kOk);
  EXPECT_EQ(rig->ex.waitForJob(exec::kControl, 0), Status::kWrongState);  // nothing released
  EXPECT_EQ(rig->ex.commandMode(Mode::kSync), Status::kOk);
  std::uint64_t h = kFnvBasis;
  for (std::uint64_t k = 0; k < kTicks; ++k) {
    sensor.write(x);  // the simulator's measurement at tick k
    EXPECT_EQ(rig->clock.release(k), Status::kOk);
    EXPECT_EQ(rig->ex.waitForJob(exec::kControl, 1'000'000'000), Status::kOk);
    x = plantStep(x, cmd.pending());  // torque of tick k held over [k, k+1)
    h = fnv1a(h, &x, sizeof x);
  }
  EXPECT_EQ(rig->ex.stop(), Status::kOk);
  return h;
}

class LockstepIo : public ::testing::TestWithParam<Threading> {};

TEST_P(LockstepIo, ExternalPlantLoopMatchesZeroDelayReference) {
  PlantState xr = kInitialState, xe = kInitialState;
  const std::uint64_t ref = referenceLoop(xr);
  EXPECT_EQ(executiveLoop(GetParam(), xe), ref);
  EXPECT_EQ(std::memcmp(&xr, &xe, sizeof xr), 0);
  EXPECT_NEAR(xe.x[0], kGoal.r[0], 0.05);  // the loop did converge: the hash means something
}

INSTANTIATE_TEST_SUITE_P(Threading, LockstepIo,
                         ::testing::Values(Threading::kSingle, Threading::kPerGroup),
                         threadingName);

}  // namespace
}  // namespace syncarm::test
