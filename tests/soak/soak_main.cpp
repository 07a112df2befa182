// syncarm-soak: back-to-back full SIL episodes in ONE FSW lifetime (issue 15,
// item 5). After each episode it samples the FSW process (VmRSS, open fds,
// threads: /proc/PID) and the executive's health from telemetry (overruns,
// deadline misses, exec max, events stored / suppressed) into a CSV row, and
// at the end asserts they stayed flat:
//   - every episode ran to its end (state done, all steps), no HOLD frame;
//   - 0 deadline misses and 0 ticks on stale nav in every frame (lockstep);
//     budget overruns are recorded, not asserted: they compare a job's wall
//     time with its budget, and on a shared ground host that is the host's
//     load (the lockstep table logs them, rate_group_table.hpp withPolicy);
//   - open fds and threads equal those after episode 1, every episode;
//   - RSS grows by at most --rss-bound-kb: median of the last 10 episodes
//     against the median of the 10 after the warm-up (64 kB: issue 30's
//     goal; the 24 h run stays flat to the kB, tests/soak/README.md).
// Exit status 0 when all hold, 1 otherwise (2: bad arguments).
//
//   syncarm-soak --bin DIR --out DIR --csv FILE [--fsw syncarm-fsw] [--episodes 206] [--first-seed 1]
//                [--guidance dls|policy] [--image IMG] [--joint-bus dds|can]
//                [--steps 0] [--warmup 10] [--rss-bound-kb 64]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "tests/soak/soak_rig.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace {
using namespace syncarm;

struct Args {
  test::RigOptions rig;
  std::string csv, image;
  int episodes = 206;
  std::uint64_t firstSeed = 1;
  std::uint32_t steps = 0;  // 0: the scenario's full episode (420 s)
  int warmup = 10;
  long rssBoundKb = 64;
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--bin") a.rig.binDir = v;
    else if (k == "--out") a.rig.outDir = v;
    else if (k == "--fsw") a.rig.fswExe = v;
    else if (k == "--csv") a.csv = v;
    else if (k == "--episodes") a.episodes = std::atoi(v.c_str());
    else if (k == "--first-seed") a.firstSeed = std::strtoull(v.c_str(), nullptr, 10);
    else if (k == "--guidance") a.rig.guidance = v;
    else if (k == "--image") a.image = v;
    else if (k == "--joint-bus") a.rig.canJoints = v == "can";
    else if (k == "--steps") a.steps = static_cast<std::uint32_t>(std::atoi(v.c_str()));
    else if (k == "--warmup") a.warmup = std::atoi(v.c_str());
    else if (k == "--rss-bound-kb") a.rssBoundKb = std::atol(v.c_str());
    else return false;
  }
  return argc % 2 == 1 && !a.rig.binDir.empty() && !a.rig.outDir.empty() && !a.csv.empty() &&
         a.episodes > 0 && a.warmup >= 1 && a.warmup < a.episodes &&
         (a.rig.guidance == "dls" || !a.image.empty());
}

/// One CSV row: the episode, the process, the health seen in its frames.
struct Row {
  int episode = 0;
  std::uint64_t seed = 0;
  double wallS = 0;
  syncarm_msg_EpisodeStatus status{};
  std::size_t frames = 0, holdFrames = 0;
  test::ProcSample proc;
  std::uint32_t overruns = 0, misses = 0;   // the largest counter seen, any group
  std::int32_t execMaxUs[4] = {0, 0, 0, 0};  // per group, max over the episode's frames
  std::uint32_t eventsStored = 0, eventsSuppressed = 0, tcRejected = 0, navStale = 0;
};

Row summarize(const std::vector<syncarm_msg_Telemetry>& tm, std::size_t from) {
  Row r;
  for (std::size_t i = from; i < tm.size(); ++i) {
    const syncarm_msg_Telemetry& t = tm[i];
    ++r.frames;
    if (t.mode == 2) ++r.holdFrames;
    for (int g = 0; g < 4; ++g) {
      r.overruns = std::max(r.overruns, t.overruns[g]);
      r.misses = std::max(r.misses, t.deadline_misses[g]);
      r.execMaxUs[g] = std::max(r.execMaxUs[g], t.exec_max_us[g]);
    }
    r.eventsStored = t.events_stored;
    r.eventsSuppressed = t.events_suppressed;
    r.tcRejected = t.tc_rejected;
    r.navStale = std::max(r.navStale, t.nav_stale);
  }
  return r;
}

void writeRow(std::FILE* f, const Row& r) {
  std::fprintf(f,
               "%d,%llu,%.2f,%u,%u,%u,%u,%016llx,%zu,%zu,%ld,%ld,%ld,%u,%u,%d,%d,%d,%d,%u,%u,%u,%u\n",
               r.episode, static_cast<unsigned long long>(r.seed), r.wallS, r.status.state,
               r.status.steps, r.status.total_steps, r.status.success,
               static_cast<unsigned long long>(r.status.hash), r.frames, r.holdFrames,
               r.proc.rssKb, r.proc.fds, r.proc.threads, r.overruns, r.misses, r.execMaxUs[0],
               r.execMaxUs[1], r.execMaxUs[2], r.execMaxUs[3], r.eventsStored,
               r.eventsSuppressed, r.tcRejected, r.navStale);
  std::fflush(f);
}

/// Median VmRSS of rows [from, to) (clamped to the rows there are).
long medianRss(const std::vector<Row>& rows, std::size_t from, std::size_t to) {
  to = std::min(to, rows.size());
  from = std::min(from, to == 0 ? 0 : to - 1);
  std::vector<long> v;
  for (std::size_t i = from; i < to; ++i) v.push_back(rows[i].proc.rssKb);
  if (v.empty()) return -1;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

/// The flatness checks over all rows; prints each failure. True when all hold.
/// RSS: the median of the last 10 episodes against the median of the 10
/// after the warm-up (a one-episode spike, e.g. a burst of Cyclone's receive
/// buffers, shows in the CSV but is not growth).
bool verdict(const std::vector<Row>& rows, const Args& a) {
  bool ok = true;
  const auto fail = [&](const Row& r, const char* what) {
    std::fprintf(stderr, "syncarm-soak: episode %d: %s\n", r.episode, what);
    ok = false;
  };
  const Row& first = rows.front();
  const std::size_t w = static_cast<std::size_t>(a.warmup);
  const long rssBase = medianRss(rows, w, w + 10);
  const long rssEnd = medianRss(rows, rows.size() < 10 ? 0 : rows.size() - 10, rows.size());
  long rssMax = 0;
  std::uint32_t overruns = 0;
  for (const Row& r : rows) {
    if (r.status.state != 2 || r.status.steps != r.status.total_steps) fail(r, "did not run to its end");
    if (r.holdFrames != 0) fail(r, "HOLD frames");
    if (r.misses != 0) fail(r, "deadline miss");
    if (r.navStale != 0) fail(r, "ticks on stale nav");
    if (r.proc.fds != first.proc.fds) fail(r, "open fds changed");
    if (r.proc.threads != first.proc.threads) fail(r, "thread count changed");
    overruns = std::max(overruns, r.overruns);
    if (r.episode > a.warmup) rssMax = std::max(rssMax, r.proc.rssKb);
  }
  std::fprintf(stderr,
               "syncarm-soak: %zu episodes; fds %ld, threads %ld; RSS median after warm-up %ld kB, "
               "of the last 10 %ld kB (growth %ld kB, bound %ld kB), largest %ld kB; budget "
               "overruns %u (wall time, recorded only)\n",
               rows.size(), first.proc.fds, first.proc.threads, rssBase, rssEnd,
               rssEnd - rssBase, a.rssBoundKb, rssMax, overruns);
  if (rssEnd - rssBase > a.rssBoundKb) {
    std::fprintf(stderr, "syncarm-soak: RSS grew beyond the bound\n");
    ok = false;
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) {
    std::fprintf(stderr,
                 "usage: syncarm-soak --bin DIR --out DIR --csv FILE [--fsw EXE] [--episodes N] "
                 "[--first-seed S] [--guidance dls|policy] [--image IMG] [--joint-bus dds|can] "
                 "[--steps N] [--warmup W] [--rss-bound-kb KB]\n");
    return 2;
  }
  std::FILE* csv = std::fopen(a.csv.c_str(), "w");
  if (csv == nullptr) {
    std::perror(a.csv.c_str());
    return 2;
  }
  std::fprintf(csv,
               "episode,seed,wall_s,state,steps,total_steps,success,hash,frames,hold_frames,"
               "rss_kb,fds,threads,overruns,deadline_misses,exec_max_us_control,"
               "exec_max_us_guidance,exec_max_us_health,exec_max_us_telemetry,events_stored,"
               "events_suppressed,tc_rejected,nav_stale\n");
  std::vector<Row> rows;
  try {
    test::SoakRig rig(a.rig);
    if (!a.image.empty()) {
      const syncarm_msg_TelecommandAck u = rig.ground().upload(image::readFile(a.image));
      if (u.accepted != 1) throw std::runtime_error("upload refused: " + std::string(u.reason));
    }
    for (int i = 0; i < a.episodes; ++i) {
      const std::size_t from = rig.ground().telemetry().size();
      const auto t0 = std::chrono::steady_clock::now();
      const std::uint64_t seed = a.firstSeed + static_cast<std::uint64_t>(i);
      const syncarm_msg_EpisodeStatus s = rig.episode(seed, 0, a.steps);  // nominal campaign
      Row r = summarize(rig.ground().telemetry(), from);
      r.episode = i + 1;
      r.seed = seed;
      r.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.status = s;
      r.proc = test::sampleProcess(rig.fswPid());
      writeRow(csv, r);
      std::printf("episode %d seed %llu: state %u, %u steps, success %u, rss %ld kB, fds %ld, "
                  "threads %ld, %.1f s\n",
                  r.episode, static_cast<unsigned long long>(seed), s.state, s.steps, s.success,
                  r.proc.rssKb, r.proc.fds, r.proc.threads, r.wallS);
      std::fflush(stdout);
      rows.push_back(r);
    }
    const int rc = rig.stop();
    if (rc != 0) std::fprintf(stderr, "syncarm-soak: syncarm-fsw exited with %d\n", rc);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm-soak: %s\n", e.what());
    std::fclose(csv);
    return 1;
  }
  std::fclose(csv);
  return verdict(rows, a) ? 0 : 1;
}
