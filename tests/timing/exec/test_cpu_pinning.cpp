// CPU pinning (ExecConfig::cpus): by default no thread is pinned (each keeps
// the process's mask, behaviour as before); pinned, every executive thread
// runs its jobs with a one-CPU mask, in one thread and one thread per group;
// a CPU the process may not use is refused by configure() with kBadCpu and
// one kCpuRefused event per entry, and the executive stays unconfigured;
// createThread reports a pin the kernel refused and runs the thread anyway.

#include <gtest/gtest.h>

#include <pthread.h>
#include <sched.h>

#include <cerrno>

#include "fsw/exec/exec_events.hpp"
#include "fsw/exec/rt_thread.hpp"
#include "tests/timing/exec/rig.hpp"

namespace syncarm::test {
namespace {

using exec::Status;
using exec::Threading;

cpu_set_t processMask() {
  cpu_set_t set;
  CPU_ZERO(&set);
  EXPECT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  return set;
}

/// The highest CPU this process may use (on a 2-CPU host: 1, not the
/// default CPU 0, so a pin is seen to move the threads).
int lastAllowedCpu() {
  const cpu_set_t set = processMask();
  int last = -1;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) last = c;
  }
  return last;
}

/// Records the affinity mask of the thread that runs its job.
class WhereTask final : public exec::Task {
 public:
  const char* name() const noexcept override { return "where"; }
  void step(exec::TaskContext&) noexcept override {
    CPU_ZERO(&mask);
    ok = pthread_getaffinity_np(pthread_self(), sizeof mask, &mask) == 0;
  }
  cpu_set_t mask{};
  bool ok = false;
};

struct Where {
  WhereTask control, guidance;
};

/// Runs 31 lockstep ticks (control and guidance each released) with `cpus`.
void runWith(Threading threading, const exec::CpuPinning& cpus, Where& w) {
  auto rig = makeRig();
  exec::ExecConfig cfg;
  cfg.threading = threading;
  cfg.jobTimer = &kDeclaredJobTime;
  cfg.cpus = cpus;
  ASSERT_EQ(rig->ex.configure(cfg, rig->clock), Status::kOk);
  ASSERT_EQ(rig->ex.addTask(exec::kControl, w.control), Status::kOk);
  ASSERT_EQ(rig->ex.addTask(exec::kGuidance, w.guidance), Status::kOk);
  ASSERT_EQ(rig->ex.start(), Status::kOk);
  for (std::uint64_t k = 0; k < 31; ++k) ASSERT_EQ(rig->clock.release(k), Status::kOk);
  ASSERT_EQ(rig->ex.stop(), Status::kOk);  // joins: the tasks' records are ours now
  ASSERT_TRUE(w.control.ok);
  ASSERT_TRUE(w.guidance.ok);
}

class PinnedRun : public ::testing::TestWithParam<Threading> {};

TEST_P(PinnedRun, ByDefaultNoThreadIsPinned) {
  Where w;
  runWith(GetParam(), exec::CpuPinning{}, w);
  const cpu_set_t all = processMask();
  EXPECT_TRUE(CPU_EQUAL(&w.control.mask, &all));
  EXPECT_TRUE(CPU_EQUAL(&w.guidance.mask, &all));
}

TEST_P(PinnedRun, EveryThreadRunsOnItsCpu) {
  const int cpu = lastAllowedCpu();
  ASSERT_GE(cpu, 0);
  Where w;
  runWith(GetParam(), exec::pinAllTo(cpu), w);
  EXPECT_EQ(CPU_COUNT(&w.control.mask), 1);
  EXPECT_TRUE(CPU_ISSET(cpu, &w.control.mask));
  EXPECT_EQ(CPU_COUNT(&w.guidance.mask), 1);
  EXPECT_TRUE(CPU_ISSET(cpu, &w.guidance.mask));
}

TEST(CpuPinning, OneGroupOnItsOwnCpu) {
  // Per group: guidance pinned, control and the driver left free.
  const int cpu = lastAllowedCpu();
  exec::CpuPinning cpus;
  cpus.groups[exec::kGuidance] = cpu;
  Where w;
  runWith(Threading::kPerGroup, cpus, w);
  const cpu_set_t all = processMask();
  EXPECT_TRUE(CPU_EQUAL(&w.control.mask, &all));
  EXPECT_EQ(CPU_COUNT(&w.guidance.mask), 1);
  EXPECT_TRUE(CPU_ISSET(cpu, &w.guidance.mask));
}

TEST(CpuPinning, ACpuTheProcessMayNotUseIsRefusedWithAnEvent) {
  auto rig = makeRig();
  exec::ExecConfig cfg;
  cfg.jobTimer = &kDeclaredJobTime;
  cfg.cpus.driver = CPU_SETSIZE;                            // beyond any mask
  cfg.cpus.groups[exec::kHealth] = -2;                      // neither a CPU nor kAnyCpu
  cfg.cpus.groups[exec::kMaxRateGroups - 1] = CPU_SETSIZE;  // no such row in the table: unused
  EXPECT_EQ(rig->ex.configure(cfg, rig->clock), Status::kBadCpu);
  EXPECT_EQ(rig->ex.start(), Status::kWrongState);  // not configured
  const auto refused = withId(rig->drainAll(), exec::events::kCpuRefused);
  ASSERT_EQ(refused.size(), 2u);
  EXPECT_EQ(refused[0].a0, -1);  // the driver
  EXPECT_EQ(refused[0].a1, CPU_SETSIZE);
  EXPECT_EQ(refused[1].a0, static_cast<std::int32_t>(exec::kHealth));
  EXPECT_EQ(refused[1].a1, -2);
  EXPECT_STREQ(exec::toString(Status::kBadCpu), "kBadCpu");
  EXPECT_STREQ(exec::events::eventName(exec::events::kCpuRefused), "kCpuRefused");
  // The same executive configures once the entries are valid.
  cfg.cpus = exec::CpuPinning{};
  EXPECT_EQ(rig->ex.configure(cfg, rig->clock), Status::kOk);
}

TEST(CpuPinning, AllowedCpusAreThoseOfTheProcessMask) {
  EXPECT_TRUE(exec::cpuAllowed(exec::kAnyCpu));
  EXPECT_TRUE(exec::cpuAllowed(lastAllowedCpu()));
  EXPECT_FALSE(exec::cpuAllowed(-2));
  EXPECT_FALSE(exec::cpuAllowed(CPU_SETSIZE));
}

TEST(RtThread, ARefusedPinIsReportedAndTheThreadRunsAnyway) {
  pthread_t th{};
  exec::ThreadStart info{};
  static int ran = 0;
  auto fn = [](void*) -> void* {
    ran = 1;
    return nullptr;
  };
  ASSERT_EQ(exec::createThread(th, fn, nullptr, 0, "badpin", info, CPU_SETSIZE), Status::kOk);
  ASSERT_EQ(pthread_join(th, nullptr), 0);
  EXPECT_EQ(info.cpuErrno, EINVAL);
  EXPECT_EQ(ran, 1);
}

INSTANTIATE_TEST_SUITE_P(Threading, PinnedRun,
                         ::testing::Values(Threading::kSingle, Threading::kPerGroup),
                         threadingName);

}  // namespace
}  // namespace syncarm::test
