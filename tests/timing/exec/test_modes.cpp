// Modes STANDBY / SYNC / HOLD: the transition table, every transition and
// refusal logged with its cause, commands applied at the next tick, and task
// requests applied at the requesting job's LET deadline.

#include <gtest/gtest.h>

#include "fsw/exec/exec_events.hpp"
#include "fsw/exec/mode_manager.hpp"
#include "tests/timing/exec/rig.hpp"

namespace syncarm::test {
namespace {

using exec::Mode;
using exec::ModeCause;
using exec::ModeManager;
using exec::Status;

TEST(ModeTable, AutomaticCausesMayOnlySafe) {
  const Mode all[] = {Mode::kStandby, Mode::kSync, Mode::kHold};
  const ModeCause automatic[] = {ModeCause::kOverrun, ModeCause::kDeadlineMiss,
                                 ModeCause::kWatchdog, ModeCause::kTask};
  for (Mode from : all) {
    for (Mode to : all) {
      EXPECT_TRUE(ModeManager::isAllowed(from, to, ModeCause::kCommand));
      for (ModeCause c : automatic) {
        EXPECT_EQ(ModeManager::isAllowed(from, to, c), to == Mode::kHold || to == from)
            << toString(from) << "->" << toString(to) << " by " << toString(c);
      }
    }
  }
}

TEST(ModeManager, EveryTransitionAndRefusalIsLoggedWithItsCause) {
  exec::EventLog log;
  ModeManager modes(log);
  modes.reset();
  EXPECT_EQ(modes.request(Mode::kSync, ModeCause::kTask), Status::kInvalidTransition);
  EXPECT_EQ(modes.request(Mode::kSync, ModeCause::kCommand), Status::kOk);
  EXPECT_EQ(modes.request(Mode::kSync, ModeCause::kCommand), Status::kOk);  // no change, no event
  EXPECT_EQ(modes.request(Mode::kHold, ModeCause::kWatchdog, 2), Status::kOk);
  EXPECT_EQ(modes.request(Mode::kSync, ModeCause::kTask), Status::kInvalidTransition);
  EXPECT_EQ(modes.mode(), Mode::kHold);
  std::array<exec::Event, 16> ev{};
  const std::size_t n = log.drain(ev);
  ASSERT_EQ(n, 5u);
  EXPECT_EQ(ev[0].id, exec::events::kModeChange);  // startup
  EXPECT_EQ(ev[0].a1, static_cast<std::int32_t>(ModeCause::kStartup) << 16);
  EXPECT_EQ(ev[1].id, exec::events::kModeRejected);
  EXPECT_EQ(ev[1].a0, packModes(Mode::kStandby, Mode::kSync));
  EXPECT_EQ(ev[2].id, exec::events::kModeChange);
  EXPECT_EQ(ev[2].a0, packModes(Mode::kStandby, Mode::kSync));
  EXPECT_EQ(ev[3].id, exec::events::kModeChange);
  EXPECT_EQ(ev[3].a0, packModes(Mode::kSync, Mode::kHold));
  EXPECT_EQ(ev[3].a1, (static_cast<std::int32_t>(ModeCause::kWatchdog) << 16) | 2);
  EXPECT_EQ(ev[3].severity, exec::Severity::kWarningHi);
  EXPECT_EQ(ev[4].id, exec::events::kModeRejected);
  EXPECT_EQ(modes.transitions(), 3u);
}

/// Asks for HOLD at one release of its group.
class HoldRequester final : public exec::Task {
 public:
  explicit HoldRequester(std::uint64_t at) : m_at(at) {}
  const char* name() const noexcept override { return "requester"; }
  void step(exec::TaskContext& ctx) noexcept override {
    if (ctx.releaseIndex() == m_at) ctx.requestMode(Mode::kHold);
  }

 private:
  std::uint64_t m_at;
};

class TaskRequest : public ::testing::TestWithParam<exec::Threading> {};

TEST_P(TaskRequest, AppliedAtTheJobsDeadline) {
  auto rig = makeRig();
  HoldRequester task(2);  // health (divisor 10, offset 3): release 2 is tick 23, deadline 33
  ASSERT_EQ(rig->configure(exec::kFlightRateGroups, GetParam()), Status::kOk);
  ASSERT_EQ(rig->ex.addTask(exec::kHealth, task), Status::kOk);
  ASSERT_EQ(rig->ex.start(), Status::kOk);
  std::vector<Mode> mode;
  for (std::uint64_t k = 0; k < 50; ++k) {
    if (k == 5) {
      ASSERT_EQ(rig->ex.commandMode(Mode::kSync), Status::kOk);
    }
    ASSERT_EQ(rig->clock.release(k), Status::kOk);
    mode.push_back(rig->ex.mode());
  }
  ASSERT_EQ(rig->ex.stop(), Status::kOk);
  EXPECT_EQ(mode[4], Mode::kStandby);
  EXPECT_EQ(mode[5], Mode::kSync);  // a command takes effect at the next tick
  EXPECT_EQ(mode[32], Mode::kSync);
  EXPECT_EQ(mode[33], Mode::kHold);
  const auto changes = withId(rig->drainAll(), exec::events::kModeChange);
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_EQ(changes[2].tick, 33u);
  EXPECT_EQ(changes[2].a1, (static_cast<std::int32_t>(ModeCause::kTask) << 16) | exec::kHealth);
}

INSTANTIATE_TEST_SUITE_P(Threading, TaskRequest,
                         ::testing::Values(exec::Threading::kSingle, exec::Threading::kPerGroup),
                         threadingName);

}  // namespace
}  // namespace syncarm::test
