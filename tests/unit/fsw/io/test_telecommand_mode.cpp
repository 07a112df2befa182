// MODE telecommands against the executive's mode table (SPEC §7,
// docs/executive.md § Modes: "Any cause may go to HOLD; every other change
// needs a command"): a MODE command is accepted and takes effect at the next
// tick, never earlier; every (from, to) pair is in the table for a command,
// so none gives 6 mode-rejected; the latest command before a tick wins.
#include "tests/unit/fsw/io/telecommand_fixture.hpp"

#include "fsw/exec/exec_events.hpp"

namespace syncarm::io::test {
namespace {

using exec::Mode;

class TelecommandMode : public TelecommandFixture {};

TEST_F(TelecommandMode, IsAppliedAtTheNextTickNotBefore) {
  const TcResult r = expectAccepted(command(1, TcKind::kMode, 1));
  EXPECT_TRUE(r.modeCommanded);
  EXPECT_EQ(r.mode, Mode::kSync);
  EXPECT_EQ(m_rig->ex.mode(), Mode::kStandby);  // between ticks: not yet
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kSync);
}

TEST_F(TelecommandMode, EveryPairOfModesIsAllowedForACommand) {
  constexpr Mode kModes[] = {Mode::kStandby, Mode::kSync, Mode::kHold};
  std::uint32_t seq = 1;
  for (const Mode from : kModes) {
    for (const Mode to : kModes) {
      enterMode(seq++, from);
      const TcResult r =
          expectAccepted(command(seq++, TcKind::kMode, static_cast<std::uint32_t>(to)));
      EXPECT_NE(m_ack.status, static_cast<std::uint16_t>(TcStatus::kModeRejected));
      EXPECT_TRUE(r.modeCommanded);
      EXPECT_EQ(r.mode, to);
      tick();
      EXPECT_EQ(m_rig->ex.mode(), to) << exec::toString(from) << " -> " << exec::toString(to);
    }
  }
  EXPECT_EQ(m_rig->handler.rejected(), 0u);
}

TEST_F(TelecommandMode, TheLatestCommandBeforeATickWins) {
  expectAccepted(command(1, TcKind::kMode, 1));
  expectAccepted(command(2, TcKind::kMode, 2));
  tick();
  EXPECT_EQ(m_rig->ex.mode(), Mode::kHold);
  // The executive logged one change, STANDBY -> HOLD by command, no SYNC.
  std::array<exec::Event, exec::kEventLogCapacity> evs{};
  const std::size_t n = m_rig->log.peek(evs);
  int changes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (evs[i].id != exec::events::kModeChange || evs[i].a0 == 0) continue;  // 0: startup
    ++changes;
    EXPECT_EQ(evs[i].a0, (static_cast<int>(Mode::kStandby) << 8) | static_cast<int>(Mode::kHold));
    EXPECT_EQ(evs[i].a1 >> 16, static_cast<int>(exec::ModeCause::kCommand));
  }
  EXPECT_EQ(changes, 1);
}

}  // namespace
}  // namespace syncarm::io::test
