// Several ground clients on one syncarm-fsw over DDS (issue 15 item 1): three
// clients (three Ground participants, their own sources) command at once;
// every ack names its command (source, seq, kind, digest) and has the status
// that command gets. The old failure: a SHUTDOWN on a seq another command
// already used got that command's stored ack ("accepted"). Now, on the same
// source, it is seq-reused and not executed; on its own source it is its own
// command. And the launcher's verdict on real runs: bit-identical, and
// "differs" after another client's commanded HOLD.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <memory>
#include <thread>

#include "tests/sil/dds/sil_fixture.hpp"
#include "toolchain/cli/sil/verdict.hpp"

namespace syncarm::test {
namespace {

using io::TcKind;
using io::TcStatus;

std::uint8_t k(TcKind kind) {
  return static_cast<std::uint8_t>(kind);
}

/// A sample of `g`'s source with seq `seq`, every other field zero.
std::unique_ptr<syncarm_msg_Telecommand> sample(ground::Ground& g, TcKind kind, std::uint32_t arg0,
                                                std::uint32_t seq) {
  auto tc = std::make_unique<syncarm_msg_Telecommand>();
  std::memset(tc.get(), 0, sizeof(*tc));
  tc->run_id = g.runId();
  tc->source = g.source();
  tc->seq = seq;
  tc->kind = k(kind);
  tc->arg0 = arg0;
  return tc;
}

/// The ack names `tc` and carries `want`; false (and a failure) otherwise.
bool answers(const syncarm_msg_TelecommandAck& a, const syncarm_msg_Telecommand& tc,
             TcStatus want) {
  const bool ok = a.source == tc.source && a.seq == tc.seq && a.kind == tc.kind &&
                  a.digest == io::tcDigest(tc) && a.status == static_cast<std::uint16_t>(want) &&
                  a.accepted == (want == TcStatus::kOk ? 1 : 0);
  EXPECT_TRUE(ok) << "source " << tc.source << " seq " << tc.seq << " kind " << int(tc.kind)
                  << ": ack source " << a.source << " seq " << a.seq << " kind " << int(a.kind)
                  << " status " << a.status << " (" << a.reason << ")";
  return ok;
}

/// 100 commands of one client, cycling through five cases (plus a resend
/// of each accepted MODE); returns the wrong acks.
int clientRun(ground::Ground& g) {
  int wrong = 0;
  std::uint32_t executed = 0;  // this client's last executed seq
  for (int i = 0; i < 100; ++i) {
    switch (i % 5) {
      case 0: {  // MODE STANDBY in STANDBY: accepted
        const auto tc = sample(g, TcKind::kMode, 0, g.nextSeq());
        const syncarm_msg_TelecommandAck first = g.commandRaw(*tc);
        wrong += answers(first, *tc, TcStatus::kOk) ? 0 : 1;
        executed = tc->seq;
        // Resent as is (as after a lost ack): the stored original, the same bits.
        const syncarm_msg_TelecommandAck again = g.commandRaw(*tc);
        wrong += std::memcmp(&first, &again, sizeof(first)) == 0 ? 0 : 1;
        break;
      }
      case 1: {  // ROLLBACK with nothing to roll back to: executed, table-rejected
        const auto tc = sample(g, TcKind::kRollback, 0, g.nextSeq());
        wrong += answers(g.commandRaw(*tc), *tc, TcStatus::kTableRejected) ? 0 : 1;
        executed = tc->seq;
        break;
      }
      case 2: {  // MODE 3: bad-argument, not executed
        const auto tc = sample(g, TcKind::kMode, 3, g.nextSeq());
        wrong += answers(g.commandRaw(*tc), *tc, TcStatus::kBadArgument) ? 0 : 1;
        break;
      }
      case 3: {  // PING with seq 0: answered with this source's last executed seq
        const auto tc = sample(g, TcKind::kPing, 0, 0);
        const syncarm_msg_TelecommandAck a = g.commandRaw(*tc);
        wrong += answers(a, *tc, TcStatus::kOk) && a.last_seq == executed ? 0 : 1;
        break;
      }
      case 4: {  // the last executed seq with another command: seq-reused, not executed
        const auto tc = sample(g, TcKind::kShutdown, 0, executed);
        wrong += answers(g.commandRaw(*tc), *tc, TcStatus::kSeqReused) ? 0 : 1;
        break;
      }
    }
  }
  return wrong;
}

/// True once `g`'s PINGs go unanswered (the FSW has exited), within ~5 s.
bool fswGone(ground::Ground& g) {
  for (int i = 0; i < 10; ++i) {
    try {
      g.waitFsw(0.5);
    } catch (const std::runtime_error&) {
      return true;
    }
  }
  return false;
}

TEST(SilMultiClient, ThreeClientsAtOnceZeroWrongAcksAndTheOldFailureIsRejected) {
  SilPair p;
  ground::Ground& a = p.ground();
  ground::Ground b(p.domain(), a.runId()), c(p.domain(), a.runId());
  ASSERT_NE(a.source(), b.source());
  ASSERT_NE(b.source(), c.source());
  ASSERT_NE(a.source(), c.source());
  b.waitFsw();
  c.waitFsw();
  std::atomic<int> wrong{0};
  {
    std::thread tb([&] { wrong += clientRun(b); });
    std::thread tc([&] { wrong += clientRun(c); });
    wrong += clientRun(a);
    tb.join();
    tc.join();
  }
  EXPECT_EQ(wrong.load(), 0);
  std::printf("[multi-client SIL] 3 clients x 120 commands (100 + 20 resends), %d wrong acks\n",
              wrong.load());

  // The old failure, replayed: a MODE of client a on seq n, then a SHUTDOWN
  // on a's seq n. Now seq-reused, not executed: the FSW still answers.
  const auto mode = sample(a, TcKind::kMode, 0, a.nextSeq());
  EXPECT_TRUE(answers(a.commandRaw(*mode), *mode, TcStatus::kOk));
  auto shut = sample(b, TcKind::kShutdown, 0, 0);
  shut->source = mode->source;
  shut->seq = mode->seq;
  EXPECT_TRUE(answers(b.commandRaw(*shut), *shut, TcStatus::kSeqReused));
  c.waitFsw(5.0);  // throws if the FSW had shut down
  // b's own SHUTDOWN on that same seq number is b's command: executed.
  shut->source = b.source();
  const syncarm_msg_TelecommandAck bye = b.commandRaw(*shut);
  EXPECT_TRUE(answers(bye, *shut, TcStatus::kOk));
  EXPECT_TRUE(fswGone(c)) << "the FSW is still up after SHUTDOWN";
}

TEST(SilMultiClient, LauncherVerdictBitIdenticalThenDiffersAfterAnotherClientsHold) {
  constexpr std::uint32_t kSteps = 60;
  SilPair p;
  const sim::EpisodeResult ref = referenceRun(3, sim::Campaign::kNominal, kSteps);
  p.start(3, sim::Campaign::kNominal, kSteps);
  const auto same = tools::compareWithReference(p.finish(), ref);
  EXPECT_TRUE(same.empty()) << tools::verdictText(same, false);

  // The same episode again, and another ground client commands HOLD mid-way.
  ground::Ground other(p.domain(), p.ground().runId());
  other.waitFsw();
  p.start(3, sim::Campaign::kNominal, kSteps);
  bool held = false;
  const syncarm_msg_EpisodeStatus s = p.finish([&](const syncarm_msg_EpisodeStatus& st) {
    if (!held && st.tick >= 900) {
      held = other.command(k(TcKind::kMode), 2).accepted != 0;
    }
  });
  ASSERT_TRUE(held);
  const auto d = tools::compareWithReference(s, ref);
  const std::string text = tools::verdictText(d, false);
  std::printf("%s", text.c_str());
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d[0].field, "state hash");
  EXPECT_NE(text.find("differs"), std::string::npos);
  EXPECT_EQ(text.find("bit-identical"), std::string::npos);
}

}  // namespace
}  // namespace syncarm::test
