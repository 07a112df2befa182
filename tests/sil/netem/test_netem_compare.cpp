// After guest_netem.sh's runs: each faulty run against the clean run of the
// same guest, and the clean runs against the reference runner. Writes the
// fault tables of docs/sil.md to $SYNCARM_OUT/netem_tables.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tests/sil/dds/sil_fixture.hpp"
#include "tests/sil/netem/netem_record.hpp"

namespace syncarm::test {
namespace {

using netem::Record;

constexpr std::uint64_t kSeed = 2;            // as NetemRun
constexpr std::uint64_t kStaleLimit = 3;      // nav_stale_limit_ticks, fsw/config/flight.cfg

std::string outDir() {
  const char* o = std::getenv("SYNCARM_OUT");
  return o != nullptr ? std::string(o) : std::string();
}

std::vector<std::string> conditions() {
  std::vector<std::string> v;
  const char* c = std::getenv("SYNCARM_NETEM_CONDITIONS");
  std::istringstream in(c != nullptr ? c : "");
  for (std::string w; in >> w;)
    if (w != "blackout") v.push_back(w);  // a free-running run alone (FreeRunBlackout)
  return v;
}

/// Whether guest_netem.sh made the runs of `path` (SYNCARM_NETEM_RUNS).
bool ran(const std::string& path) {
  const char* r = std::getenv("SYNCARM_NETEM_RUNS");
  return r != nullptr && std::string(r).find(" " + path + " ") != std::string::npos;
}

/// Loads <cond>.<path>.rec and the netem drop count of its namespace.
bool load(const std::string& cond, const std::string& path, Record& r, long& dropped) {
  const std::string base = outDir() + "/" + cond + "." + path;
  dropped = netem::qdiscDropped(base + ".qdisc");
  return r.read(base + ".rec");
}

bool lossy(const std::string& cond) {
  return cond.rfind("loss", 0) == 0;
}

/// The reference runner's result as the keys putStatus writes.
Record referenceRecord(const sim::EpisodeResult& e) {
  syncarm_msg_EpisodeStatus s{};
  s.state = 2;
  s.steps = static_cast<std::uint32_t>(e.steps);
  s.hash = e.hash;
  s.success = e.success.success;
  s.entered = e.success.entered;
  s.singular = e.terminatedSingular;
  s.first_entry = e.success.firstEntryTime;
  s.longest_inside = e.success.longestInside;
  s.total_inside = e.success.totalInside;
  s.reward_sum = e.rewardSum;
  s.min_sigma = e.minSigma;
  s.final_r_ax = e.success.final.rAx;
  s.final_r_tx = e.success.final.rTx;
  s.final_theta = e.success.final.theta;
  Record r;
  netem::putStatus(r, s);
  return r;
}

void expectSameResult(const Record& got, const Record& want, const std::string& what) {
  for (const std::string& k : netem::resultKeys())
    EXPECT_EQ(got.text(k), want.text(k)) << what << ": " << k;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

void writeTable(const std::string& name, const std::string& text) {
  std::printf("%s", text.c_str());
  std::ofstream(outDir() + "/" + name, std::ios::app) << text << "\n";
}

/// One row of the lockstep table.
std::string lockstepRow(const std::string& cond, const std::string& path, const Record& r,
                        const Record& clean, bool same, bool sameTm, long dropped) {
  char hash[24];
  std::snprintf(hash, sizeof(hash), "%016llx",
                static_cast<unsigned long long>(r.u("result.hash")));
  const char* states[] = {"idle", "running", "done", "aborted"};
  const std::uint64_t state = r.u("result.state");
  std::ostringstream t;
  t << "| " << cond << " | " << path << " | " << states[state & 3] << " at tick "
    << (state == 3 ? r.u("sim_last_tick") : r.u("result.steps") * 30) << " | "
    << r.u("result.steps") << " | `" << hash << "` | " << (same ? "yes" : "**no**") << " | "
    << (sameTm ? "yes" : "**no**") << " | " << r.u("tm.joint_missing") << " | "
    << r.u("resends") << " | " << dropped << " | " << fmt("%.2f", r.d("sim_wall_s")) << " | "
    << fmt("%.2f", r.d("sim_wall_s") / clean.d("sim_wall_s")) << " |\n";
  return t.str();
}

// Lockstep over DDS, and over CAN-over-UDP with netem on the DDS legs
// ("can"), recovers every loss: the same bits as the clean run. With netem
// on the CAN datagrams too ("tunnel": CAN has no resend of its own, a lost
// SYNC or TPDO1 is lost) a run either equals the clean run, or the
// difference shows in its own telemetry (ticks with a joint missing, HOLD)
// or status (aborted): never a different result that looks clean.
TEST(NetemCompare, LockstepUnderEveryConditionEqualsTheCleanRunOrSaysWhy) {
  const std::vector<std::string> conds = conditions();
  ASSERT_FALSE(conds.empty()) << "SYNCARM_NETEM_CONDITIONS not set (guest_netem.sh sets it)";
  ASSERT_EQ(conds.front(), "clean");
  const char* stepsEnv = std::getenv("SYNCARM_NETEM_STEPS");
  const auto steps =
      static_cast<std::uint32_t>(std::strtoul(stepsEnv != nullptr ? stepsEnv : "20", nullptr, 10));
  std::ostringstream t;
  t << "| condition | joint path | state | steps | state hash | = clean (hash, report) | telemetry = clean"
       " | ticks with a joint missing | resends | netem dropped | wall (s) | slowdown |\n"
    << "| --- | --- | --- | ---: | --- | --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const std::string path : {"dds", "can", "tunnel"}) {
    if (!ran(path)) continue;
    Record clean;
    long cleanDropped = 0;
    ASSERT_TRUE(load("clean", path, clean, cleanDropped)) << "no clean " << path << " record";
    ASSERT_EQ(clean.u("result.state"), 2U) << "clean " << path << " run did not finish";
    EXPECT_EQ(cleanDropped, -1) << "the clean namespace has no netem";
    // The clean run of this guest is the reference runner (with the bus's
    // rounding on the CAN path), bit for bit.
    expectSameResult(clean,
                     referenceRecord(referenceRun(kSeed, sim::Campaign::kNominal, steps, {},
                                                  path == std::string("dds")
                                                      ? sim::JointPathModel{}
                                                      : canJointQuantization())),
                     std::string("clean ") + path + " vs reference");
    for (const std::string& cond : conds) {
      Record r;
      long dropped = -1;
      if (!load(cond, path, r, dropped)) {
        ADD_FAILURE() << "no record for " << cond << " " << path;
        continue;
      }
      const std::string what = cond + " " + path;
      bool same = true;
      for (const std::string& k : netem::resultKeys()) same = same && r.text(k) == clean.text(k);
      const bool sameTm = r.text("tm.hash") == clean.text("tm.hash");
      const std::uint64_t state = r.u("result.state"), missing = r.u("tm.joint_missing");
      if (path != std::string("tunnel")) {
        EXPECT_EQ(state, 2U) << what;
        expectSameResult(r, clean, what);
        EXPECT_TRUE(sameTm) << what << ": telemetry hash";
      } else {
        const bool saysWhy = state == 3 || missing > 0 || r.u("tm.mode") == 2;
        EXPECT_TRUE((same && sameTm) || saysWhy)
            << what << ": differs from the clean run, yet its telemetry and status look clean";
      }
      if (lossy(cond)) {
        EXPECT_GT(dropped, 0) << what << ": netem dropped nothing";
      }
      t << lockstepRow(cond, path, r, clean, same, sameTm, dropped);
    }
  }
  writeTable("netem_tables.md", t.str());
}

// Free-running: HOLD (nav-stale) takes kStaleLimit consecutive stale ticks,
// one per stale timeout (250 ms) without a fresh nav: 750 ms of silence,
// 75 sim ticks of 10 ms lost in a row. Random loss of a few % never reaches
// that during an episode: SYNC throughout, no stale tick. After the last
// tick the sim publishes nothing, so a lost last tick is a silence the FSW
// cannot tell from a dead sim: HOLD (nav_age 4) after the end. The blackout
// (1.5 s of 100 % loss) is beyond the bound: HOLD, nav_age 4.
TEST(NetemCompare, FreeRunHoldsExactlyWhenTheStaleBoundIsReached) {
  std::vector<std::string> conds = conditions();
  ASSERT_FALSE(conds.empty()) << "SYNCARM_NETEM_CONDITIONS not set (guest_netem.sh sets it)";
  if (ran("blackout")) conds.push_back("blackout");
  std::ostringstream t;
  t << "| condition | sim ticks | FSW fresh ticks | pairs missed | stale ticks | mode at end"
       " | HOLD frame (reason, nav_age, tick) | netem dropped |\n"
    << "| --- | ---: | ---: | ---: | ---: | --- | --- | ---: |\n";
  for (const std::string& cond : conds) {
    Record r;
    long dropped = -1;
    if (!load(cond, "free", r, dropped)) {
      ADD_FAILURE() << "no free-run record for " << cond;
      continue;
    }
    EXPECT_EQ(r.u("result.state"), 2U) << cond << ": the sim ran to the end";
    const bool hold = r.u("hold") == 1;
    if (cond != "blackout") {
      EXPECT_EQ(r.u("sync.stale_delta"), 0U) << cond << ": a stale tick during the episode";
      if (hold) {
        EXPECT_EQ(r.u("end_seen"), 0U) << cond << ": HOLD though the last tick arrived";
        EXPECT_EQ(r.u("hold.reason"), 2U) << cond;
        EXPECT_GE(r.u("hold.nav_age"), kStaleLimit) << cond;  // 4: the HOLD tick's own frame (issue 26)
        EXPECT_LE(r.u("hold.nav_age"), kStaleLimit + 1) << cond;
      } else {
        EXPECT_EQ(r.u("tm.mode"), 1U) << cond;
        EXPECT_EQ(r.u("end_seen"), 1U) << cond;
      }
      if (lossy(cond)) {
        EXPECT_GT(dropped, 0) << cond << ": netem dropped nothing";
      }
    }
    const std::uint64_t sim = r.u("sync.sim_ticks"), fsw = r.u("sync.fsw_ticks");
    t << "| " << cond << " | " << sim << " | " << fsw << " | "
      << (sim >= fsw ? std::to_string(sim - fsw) : std::string("?")) << " | "
      << r.u("sync.stale_delta") << " | " << (r.u("tm.mode") == 2 ? "HOLD" : "SYNC") << " | ";
    if (hold) {
      t << r.u("hold.reason") << ", " << r.u("hold.nav_age") << ", " << r.u("hold.episode_tick")
        << (r.u("end_seen") == 0 && cond != "blackout" ? " (after the end)" : "");
    } else {
      t << "none";
    }
    t << " | " << dropped << " |\n";
  }
  writeTable("netem_tables.md", t.str());
}

}  // namespace
}  // namespace syncarm::test
