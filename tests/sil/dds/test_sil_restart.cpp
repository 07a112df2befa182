// Processes that die (issue 15, item 4), over DDS: the sim and the FSW are
// SIGKILLed at seeded random points and started again.
//  - sim killed mid-episode: the FSW holds (nav-stale) within its stale bound;
//    a restarted sim's next episode equals the reference to the bit;
//  - FSW killed during an upload and during / just after a commit: the
//    persisted image is the last committed one, whole (never torn), and a
//    restarted FSW comes back in STANDBY with it;
//  - FSW killed mid-episode: the lockstep sim resends the unanswered tick,
//    aborts the episode after SimOptions::abortNs; a restarted FSW serves the
//    next episode, equal to the reference to the bit.
// The seed is SYNCARM_RESTART_SEED (default 15), printed with every kill point.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "fsw/app/gnc_ports.hpp"
#include "fsw/nn/crc32c.hpp"
#include "tests/sil/dds/sil_fixture.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace syncarm::test {
namespace {

using Proc = SilPair::Proc;

std::uint8_t k(io::TcKind kind) {
  return static_cast<std::uint8_t>(kind);
}

std::vector<std::uint8_t> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {(std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()};
}

/// Frames received after index `from` that the FSW sent.
std::vector<syncarm_msg_Telemetry> framesFrom(const SilPair& p, std::size_t from) {
  const std::vector<syncarm_msg_Telemetry>& tm = const_cast<SilPair&>(p).ground().telemetry();
  return {tm.begin() + static_cast<std::ptrdiff_t>(std::min(from, tm.size())), tm.end()};
}

/// Pumps telemetry (a PING each 50 ms) until a frame after index `from`
/// satisfies `pred`, up to `timeoutS`. Returns it, or a frame with seq 0.
syncarm_msg_Telemetry awaitFrame(SilPair& p, std::size_t from,
                                 const std::function<bool(const syncarm_msg_Telemetry&)>& pred,
                                 double timeoutS) {
  const double t0 = nowS();
  while (nowS() - t0 < timeoutS) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    try {
      (void)p.ground().command(k(io::TcKind::kPing), 0, nullptr, 0, {}, 1.0);
    } catch (const std::exception&) {
      p.ground().pumpTelemetry();  // the FSW may be gone: telemetry only
    }
    for (const syncarm_msg_Telemetry& t : framesFrom(p, from))
      if (pred(t)) return t;
  }
  return syncarm_msg_Telemetry{};
}

// The lockstep tests keep the stale timeout above any stall of a loaded host
// (a stale tick changes the result); 1 s (4 s under TSan): the HOLD comes
// 4 timeouts after the kill.
constexpr int kStaleMs = SilPair::kRestartStaleMs;
constexpr std::uint32_t kSteps = 20;  // 600 ticks: the fresh episodes

TEST(SilRestart, SimKilledAtARandomTickHoldsOnStaleNavAndARestartedSimRunsTheReference) {
  std::mt19937_64 rng = restartRng(1);
  SilPair p("dls", "", SilPair::ddsJoints(), kStaleMs);
  // Kill the sim at a random point of a 200-step episode (~0..150 ticks
  // after the status of a random hundred).
  p.start(2, sim::Campaign::kNominal, 200);
  const KillPoint kp = killInEpisode(p, Proc::kSim, rng);
  const std::uint32_t after = kp.after, seenTick = kp.seenTick;
  const int delayMs = kp.delayMs;
  const double killedAtS = kp.killedAtS;
  ASSERT_GT(seenTick, 0U);
  const std::size_t before = p.ground().telemetry().size();
  const syncarm_msg_Telemetry hold = awaitFrame(
      p, 0, [](const syncarm_msg_Telemetry& t) { return t.mode == 2; }, 30.0);
  const double holdAfterS = nowS() - killedAtS;
  ASSERT_NE(hold.seq, 0U) << "no HOLD frame after the sim was killed";
  EXPECT_EQ(hold.hold_reason, static_cast<std::uint8_t>(app::HoldReason::kNavStale));
  // Bound: stale limit 3 ticks (flight table) -> detected at the 3rd tick
  // without fresh nav, HOLD from the next tick: the 4th stale tick, i.e.
  // 4 x --stale-timeout-ms after the last answer. The HOLD frame is that
  // tick's (a periodic frame due on it is this one).
  EXPECT_EQ(hold.nav_age, 4U);
  // nav_stale (since boot) counts every tick run without fresh nav, counted
  // in executive ticks from the episode's first frame.
  const syncarm_msg_Telemetry start = p.ground().telemetry().front();
  ASSERT_EQ(start.mode, 1);
  ASSERT_EQ(start.episode_tick, 0U);
  EXPECT_EQ(hold.nav_stale - start.nav_stale, staleTicksBetween(start, hold));
  EXPECT_GE(hold.episode_tick, seenTick);  // the last fresh tick: at or after the status seen
  std::printf(
      "sim killed %d ms after the status of tick %u (after %u); last fresh tick %u; "
      "HOLD frame (nav-stale, nav_age %u) %.2f s after the kill (bound 4 x %d ms); "
      "%zu frames before\n",
      delayMs, seenTick, after, hold.episode_tick, hold.nav_age, holdAfterS, kStaleMs, before);
  // The sim comes back; the ground commands SYNC; a fresh episode is the reference's.
  p.restart(Proc::kSim);
  const std::size_t mark = p.ground().telemetry().size();
  p.start(7, sim::Campaign::kNominal, kSteps);
  const syncarm_msg_EpisodeStatus s = p.finish();
  ASSERT_EQ(s.state, 2);
  EXPECT_EQ(s.episode, 1U) << "a new sim process counts episodes from 1";
  expectStatusEqualsReference(s, referenceRun(7, sim::Campaign::kNominal, kSteps));
  const std::vector<syncarm_msg_Telemetry> tm = framesFrom(p, mark);
  ASSERT_FALSE(tm.empty());
  EXPECT_EQ(tm.back().mode, 1);
  // nav_stale counts since boot: the new episode added no stale tick.
  EXPECT_EQ(tm.back().nav_stale, tm.front().nav_stale) << "a stale tick in the new episode";
  EXPECT_EQ(tm.back().nav_age, 0U);
  EXPECT_EQ(tm.back().episode_tick, kSteps * 30);
}

/// The committed policy as the ground knows it.
struct Committed {
  std::uint32_t version = 0;
  std::vector<std::uint8_t> bytes;
};

/// After a restart: the store holds exactly the committed image (or, when
/// `maybeNew` is given, exactly that one: a commit the kill may have let
/// through), the FSW answers with its version. Returns the active version.
std::uint32_t expectStoreAndActive(SilPair& p, const Committed& c,
                                   const Committed* maybeNew = nullptr) {
  const std::vector<std::uint8_t> file = readFile(p.storePath());
  const bool isOld = file == c.bytes;
  const bool isNew = maybeNew != nullptr && file == maybeNew->bytes;
  EXPECT_TRUE(isOld || isNew) << "the persisted image is neither the old nor the new one ("
                              << file.size() << " bytes, CRC-32C "
                              << nn::crc32c(file.data(), file.size()) << ")";
  const syncarm_msg_TelecommandAck a = p.ground().command(k(io::TcKind::kPing));
  EXPECT_EQ(a.image_version, isNew ? maybeNew->version : c.version);
  return a.image_version;
}

/// Sends BEGIN_UPLOAD and the chunks [0, n) of `img` (4096-byte chunks).
void sendChunks(ground::Ground& g, const std::vector<std::uint8_t>& img, std::size_t n) {
  ASSERT_EQ(g.command(k(io::TcKind::kBeginUpload), static_cast<std::uint32_t>(img.size())).accepted,
            1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t off = i * 4096;
    const auto len = static_cast<std::uint32_t>(std::min<std::size_t>(4096, img.size() - off));
    ASSERT_EQ(
        g.command(k(io::TcKind::kChunk), static_cast<std::uint32_t>(off), img.data() + off, len)
            .accepted,
        1);
  }
}

/// A small signed policy (32-64-64-14: 10 chunks) of version v.
std::vector<std::uint8_t> smallPolicy(std::uint32_t v) {
  image::PolicySpec spec = randomSpec({32, 64, 64, 14}, 40 + v, v);
  return signedImage(spec);
}

/// Killed during an upload, after a random number of chunks: the upload
/// lived in RAM only; the committed image stays.
void killDuringUpload(SilPair& p, std::mt19937_64& rng, const Committed& c, std::uint32_t v) {
  const std::vector<std::uint8_t> img = smallPolicy(v);
  const std::size_t chunks = (img.size() + 4095) / 4096;
  const std::size_t n = std::uniform_int_distribution<std::size_t>(0, chunks)(rng);
  sendChunks(p.ground(), img, n);
  p.kill(Proc::kFsw);
  std::printf("FSW killed during an upload: after %zu of %zu chunks\n", n, chunks);
  p.restart(Proc::kFsw);
  EXPECT_EQ(expectStoreAndActive(p, c), c.version);
}

/// Killed during or just after COMMIT of version `v`: a random 0..8 ms after
/// it was sent (verify + pack + write-temp, fsync, rename). Either the old
/// image or the new one, whole; the new one for certain when it was acked.
/// `c` becomes the new one when it was the one booted.
void killAroundCommit(SilPair& p, std::mt19937_64& rng, Committed& c, std::uint32_t v) {
  const Committed n{v, smallPolicy(v)};
  sendChunks(p.ground(), n.bytes, (n.bytes.size() + 4095) / 4096);
  const int delayUs = std::uniform_int_distribution<int>(0, 8000)(rng);
  bool acked = false;
  std::thread commit([&] {
    try {
      acked = p.ground().command(k(io::TcKind::kCommit), 0, nullptr, 0, {}, 2.0).accepted == 1;
    } catch (const std::exception&) {
      // no ack: the FSW died first
    }
  });
  std::this_thread::sleep_for(std::chrono::microseconds(delayUs));
  p.kill(Proc::kFsw);
  commit.join();
  p.restart(Proc::kFsw);
  const std::uint32_t booted = expectStoreAndActive(p, c, &n);
  if (acked) {
    EXPECT_EQ(booted, n.version) << "an acked commit was lost";
  }
  std::printf("FSW killed %d us after COMMIT v%u: %s, boots with v%u\n", delayUs, n.version,
              acked ? "acked" : "not acked", booted);
  if (booted == n.version) c = n;
}

/// A restarted FSW is in STANDBY with `c`: an episode run without commanding
/// SYNC shows it (the first frame of the new process: seq 1).
void expectStandbyWith(SilPair& p, const Committed& c) {
  const std::size_t mark = p.ground().telemetry().size();
  p.ground().startEpisode(3, 0, 1);
  ASSERT_EQ(p.finish().state, 2);
  const std::vector<syncarm_msg_Telemetry> standby = framesFrom(p, mark);
  ASSERT_FALSE(standby.empty());
  EXPECT_EQ(standby.front().seq, 1U) << "the restarted FSW's first frame";
  EXPECT_GE(standby.front().events_stored, 1U) << "the boot event (kBootLoaded)";
  for (const syncarm_msg_Telemetry& t : standby) {
    EXPECT_EQ(t.mode, 0) << "STANDBY after a restart";
    EXPECT_EQ(t.image_version, c.version);
  }
}

TEST(SilRestart, FswKilledDuringUploadsAndCommitsKeepsTheCommittedPolicyAndBootsInStandby) {
  std::mt19937_64 rng = restartRng(2);
  SilPair p("policy");
  Committed c{1, smallPolicy(1)};
  // Killed just after an acked commit, before the swap (no guidance release
  // runs between episodes): it boots with the committed image.
  ASSERT_EQ(p.ground().upload(c.bytes).accepted, 1);
  p.kill(Proc::kFsw);
  ASSERT_EQ(readFile(p.storePath()), c.bytes);
  p.restart(Proc::kFsw);
  EXPECT_EQ(expectStoreAndActive(p, c), c.version);
  killDuringUpload(p, rng, c, 2);
  for (int round = 0; round < 4; ++round) killAroundCommit(p, rng, c, c.version + 1);
  expectStandbyWith(p, c);
  // A fresh episode with it equals the reference (sim::makePolicyLaw on the
  // same image) to the bit.
  p.start(5, sim::Campaign::kNominal, kSteps);
  const syncarm_msg_EpisodeStatus s = p.finish();
  ASSERT_EQ(s.state, 2);
  expectStatusEqualsReference(s, referenceRun(5, sim::Campaign::kNominal, kSteps, c.bytes));
  EXPECT_EQ(p.ground().telemetry().back().image_version, c.version);
  EXPECT_EQ(p.ground().telemetry().back().mode, 1);
}

TEST(SilRestart, FswKilledMidEpisodeTheSimAbortsAndARestartedFswServesTheNextEpisode) {
  std::mt19937_64 rng = restartRng(3);
  SilPair p("dls");
  p.start(4, sim::Campaign::kNominal, 200);
  syncarm_msg_EpisodeStatus s{};
  const KillPoint kp = killInEpisode(p, Proc::kFsw, rng, &s);
  const std::uint32_t after = kp.after, seenTick = kp.seenTick;
  const int delayMs = kp.delayMs;
  const double killedAtS = kp.killedAtS;
  const double abortAfterS = nowS() - killedAtS;
  ASSERT_GT(seenTick, 0U);
  // The sim resends the unanswered tick every 50 ms (SimOptions::resendNs)
  // and gives it up after SimOptions::abortNs (20 s): state aborted.
  EXPECT_EQ(s.state, 3) << "aborted";
  EXPECT_GE(s.tick, seenTick);
  EXPECT_LT(s.tick, 6000U) << "not the episode's end";
  EXPECT_GT(s.resends, 0U);
  std::printf(
      "FSW killed %d ms after the status of tick %u (after %u); the sim aborted at "
      "tick %u after %u resends, %.1f s after the kill (abortNs 20 s)\n",
      delayMs, seenTick, after, s.tick, s.resends, abortAfterS);
  p.restart(Proc::kFsw);
  const std::size_t mark = p.ground().telemetry().size();
  p.start(8, sim::Campaign::kNominal, kSteps);
  const syncarm_msg_EpisodeStatus s2 = p.finish();
  ASSERT_EQ(s2.state, 2);
  expectStatusEqualsReference(s2, referenceRun(8, sim::Campaign::kNominal, kSteps));
  const std::vector<syncarm_msg_Telemetry> tm = framesFrom(p, mark);
  ASSERT_FALSE(tm.empty());
  EXPECT_EQ(tm.front().seq, 1U) << "the restarted FSW's first frame";
  EXPECT_EQ(tm.back().mode, 1);
  EXPECT_EQ(tm.back().nav_stale, 0U);
}

}  // namespace
}  // namespace syncarm::test
