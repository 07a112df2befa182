// Zero heap in the flight process (issue 15 item 5, issue 30 item 3):
// syncarm-fsw-alloccount (syncarm-fsw's own sources with the per-thread
// tracer of tests/support/alloc_trace.hpp, armed right after the executive's
// start()) runs real SIL episodes. Each lifetime has two windows:
//   - first contact (arm .. SIGUSR1): telecommands of every kind, an upload,
//     one 300-step episode: Cyclone's one-time allocations at the first
//     sample of each writer to its newly matched readers and of each new
//     instance (kFirstUseAllocations; what they are: tests/soak/README.md);
//   - steady (SIGUSR1 .. shutdown): an upload + commit and three full
//     episodes, then HOLD: every flight thread (the I/O thread of FlightLoop
//     and the executive's) counts exactly 0 allocations.
// Over the whole lifetime: the counter is live (a probe malloc and operator
// new on the I/O thread, Cyclone's own threads seen allocating); the
// executive's threads allocate nothing; every I/O-thread allocation is made
// inside Cyclone DDS (libddsc), called from a documented flight function
// (kKnownIoCallers), none the flight code's own: at most
// kFirstUseAllocations first uses plus kMaxHistoryHashGrowths growths of a
// RELIABLE writer's history hash table, however many samples were written.
// Two lifetimes: DDS joint path with DLS guidance (rejected telecommands
// too), and the CAN-over-UDP joint path through syncarm-bridge with the
// shipped policy.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fsw/exec/rate_group_table.hpp"
#include "fsw/io/telecommand.hpp"
#include "tests/soak/soak_rig.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace syncarm::test {
namespace {

/// Cyclone's one-time allocations on the I/O thread at first contact: per
/// writer the first transmit buffer to its readers, per RELIABLE writer its
/// history's index node and hash tables for the instance (measured: 13 on
/// the DDS path, tests/soak/README.md; the hash tables' growth counted
/// apart: kMaxHistoryHashGrowths). None per sample.
constexpr std::uint64_t kFirstUseAllocations = 16;

/// What Cyclone may still allocate on the I/O thread after first contact:
/// its RELIABLE writer history's hash table of unacknowledged samples
/// (ddsrt_hh: 32 buckets at its first entry) doubles when the backlog of
/// unacknowledged samples reaches a new high and never shrinks; KEEP_LAST
/// 512 bounds the backlog, so the doublings stop (measured 0 to 4 per
/// steady window), however many samples are written. Cyclone 0.10 has no
/// way to size it beforehand (tests/soak/README.md).
constexpr std::uint64_t kMaxHistoryHashGrowths = 16;
const char* const kHistoryHashGrowth = "ddsrt_hh_add";
const std::vector<std::string> kReliableWriters = {"TelemetryOutput7publish",
                                                   "TelecommandInput4poll"};

/// The flight functions whose Cyclone calls allocate (once) on the I/O
/// thread (mangled-name fragments, matched in the first frame of syncarm-fsw).
const std::vector<std::string> kKnownIoCallers = {
    "TelemetryOutput7publish",   // dds_writecdr of a Telemetry frame (RELIABLE)
    "TelecommandInput4poll",     // dds_writecdr of a TelecommandAck (RELIABLE)
    "CommandOutput4send",        // dds_writecdr of the tick's BaseWrench (BEST_EFFORT)
    "DdsJointBus11sendTorques",  // dds_writecdr of JointTorques (BEST_EFFORT)
    "DdsJointBus10pollStates",   // dds_take of JointState
};

struct Census {
  bool probeMalloc = false, probeNew = false;
  long ioTid = 0;
  std::map<long, std::pair<std::string, std::uint64_t>> threads;  // tid -> name, count
  struct Site {
    std::uint64_t count = 0;
    long tid = 0;
    std::vector<std::string> frames;
  };
  std::vector<Site> sites;
  bool marked = false;                          // the steady window was opened
  std::map<long, std::uint64_t> steadyThreads;  // tid -> count since the mark
  std::vector<Site> steadySites;
  bool ended = false;
};

Census readCensus(const std::string& log) {
  Census c;
  std::ifstream in(log);
  const std::string tag = "syncarm-alloc: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(tag, 0) != 0) continue;
    std::istringstream w(line.substr(tag.size()));
    std::string kind;
    w >> kind;
    if (kind == "probe") {
      c.probeMalloc = line.find("malloc=1") != std::string::npos;
      c.probeNew = line.find("new=1") != std::string::npos;
    } else if (kind == "thread") {
      long tid = 0;
      std::string name, origin;
      std::uint64_t n = 0;
      w >> tid >> name >> origin >> n;
      c.threads[tid] = {name, n};
      if (origin == "io") c.ioTid = tid;
    } else if (kind == "site" || kind == "steady-site") {
      Census::Site s;
      w >> s.count >> s.tid;
      for (std::string f; w >> f;)
        if (f != "<-") s.frames.push_back(f);
      (kind == "site" ? c.sites : c.steadySites).push_back(s);
    } else if (kind == "marked") {
      c.marked = true;
    } else if (kind == "steady-thread") {
      long tid = 0;
      std::uint64_t n = 0;
      w >> tid >> n;
      c.steadyThreads[tid] = n;
    } else if (kind == "end") {
      c.ended = true;
    }
  }
  return c;
}

/// The executive's thread names: its driver and one per rate group.
std::set<std::string> executiveThreadNames() {
  std::set<std::string> names = {"exec-driver"};
  for (const exec::RateGroupSpec& g : exec::kFlightRateGroups) names.insert(g.name);
  return names;
}

/// Whether a stack is the history hash table of a RELIABLE writer growing
/// (its first 32 buckets or a doubling): frames[1] is the caller of malloc.
bool isHistoryHashGrowth(const Census::Site& s) {
  if (s.frames.size() < 2 || s.frames[1].find(kHistoryHashGrowth) == std::string::npos) return false;
  for (const std::string& f : s.frames)
    for (const std::string& w : kReliableWriters)
      if (f.find(w) != std::string::npos) return true;
  return false;
}

/// The steady window: exactly 0 on the executive's threads; on the I/O
/// thread nothing but the history hash-table growth (kHistoryHashGrowth in a
/// RELIABLE writer's write), at most kMaxHistoryHashGrowths.
void checkSteady(const Census& c, const std::set<std::string>& execNames) {
  ASSERT_TRUE(c.marked) << "the steady window was never opened (SIGUSR1)";
  for (const auto& [tid, t] : c.threads) {
    const bool exec = execNames.count(t.first) != 0;
    const std::uint64_t n = c.steadyThreads.count(tid) != 0 ? c.steadyThreads.at(tid) : 0;
    std::printf("steady window: thread %s%s: %llu allocations\n", t.first.c_str(),
                tid == c.ioTid ? " (I/O)" : exec ? " (executive)" : " (Cyclone)",
                static_cast<unsigned long long>(n));
    if (exec) {
      EXPECT_EQ(n, 0u) << "executive thread " << t.first << " allocated";
    }
  }
  std::uint64_t growths = 0;
  for (const Census::Site& s : c.steadySites) {
    if (s.tid != c.ioTid) continue;
    std::string stack;
    for (const std::string& f : s.frames) stack += " " + f;
    if (isHistoryHashGrowth(s)) {
      growths += s.count;
      std::printf("steady window: I/O thread: %llu history hash-table growth(s):%s\n",
                  static_cast<unsigned long long>(s.count), stack.c_str());
    } else {
      ADD_FAILURE() << s.count << " on the I/O thread in the steady window:" << stack;
    }
  }
  EXPECT_LE(growths, kMaxHistoryHashGrowths);
}

/// Runs the census assertions; returns the I/O thread's count per known caller.
/// `writes`: the FSW's RELIABLE writes (telemetry frames + telecommand acks).
std::map<std::string, std::uint64_t> checkCensus(const Census& c, const std::string& log,
                                                 std::uint64_t writes) {
  std::map<std::string, std::uint64_t> perCaller;
  EXPECT_TRUE(c.ended) << log << " has no allocation census (did syncarm-fsw-alloccount exit?)";
  EXPECT_TRUE(c.probeMalloc && c.probeNew) << "the counter is blind on the I/O thread";
  EXPECT_NE(c.ioTid, 0);
  if (c.threads.count(c.ioTid) == 0) return perCaller;
  const std::set<std::string> execNames = executiveThreadNames();
  int execThreads = 0;
  std::uint64_t others = 0;
  for (const auto& [tid, t] : c.threads) {
    if (execNames.count(t.first) != 0) {
      ++execThreads;
      EXPECT_EQ(t.second, 0u) << "executive thread " << t.first << " allocated";
    } else if (tid != c.ioTid) {
      others += t.second;
    }
  }
  EXPECT_GE(execThreads, 1) << "no executive thread in the census";
  EXPECT_GT(others, 0u) << "no allocation seen on Cyclone's threads: the counter is blind there";
  std::uint64_t ioSum = 0, growths = 0;
  for (const Census::Site& s : c.sites) {
    if (s.tid != c.ioTid) continue;
    ioSum += s.count;
    if (isHistoryHashGrowth(s)) growths += s.count;
    std::size_t own = 0;
    while (own < s.frames.size() && s.frames[own].find("syncarm-fsw-alloccount+") != 0) ++own;
    EXPECT_LT(own, s.frames.size()) << "an I/O-thread allocation with no flight frame";
    if (own == s.frames.size()) continue;
    EXPECT_GE(own, 1u) << "the flight code allocated itself: " << s.frames[own];
    EXPECT_EQ(s.frames[0].find("libddsc"), 0u) << "not inside Cyclone: " << s.frames[0];
    std::string caller;
    for (const std::string& k : kKnownIoCallers)
      if (s.frames[own].find(k) != std::string::npos) caller = k;
    EXPECT_FALSE(caller.empty()) << "an undocumented I/O-thread allocation site: " << s.frames[own];
    perCaller[caller.empty() ? s.frames[own] : caller] += s.count;
  }
  EXPECT_EQ(ioSum, c.threads.at(c.ioTid).second) << "every I/O-thread allocation has its stack";
  // Bounds that do not grow with the writes: first uses, and the history
  // hash tables' growth (first contact or a new backlog high).
  EXPECT_LE(ioSum - growths, kFirstUseAllocations) << writes << " reliable writes";
  EXPECT_LE(growths, kMaxHistoryHashGrowths);
  for (const auto& [k, n] : perCaller) std::printf("I/O thread: %llu allocations in %s\n",
                                                  static_cast<unsigned long long>(n), k.c_str());
  std::printf("I/O thread: %llu allocations for %llu reliable writes (lifetime), %llu of them "
              "history hash-table growth\n",
              static_cast<unsigned long long>(ioSum), static_cast<unsigned long long>(writes),
              static_cast<unsigned long long>(growths));
  checkSteady(c, execNames);
  return perCaller;
}

/// Opens the steady window of the FSW's census (alloc_trace.hpp) once the
/// signal has surely been taken.
void markSteady(SoakRig& rig) {
  ASSERT_EQ(kill(rig.fswPid(), SIGUSR1), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
}

RigOptions options(const std::string& tag, const std::string& guidance, bool can) {
  RigOptions o;
  o.binDir = SYNCARM_BIN_DIR;
  o.fswExe = "syncarm-fsw-alloccount";
  o.guidance = guidance;
  o.canJoints = can;
  o.outDir = (std::filesystem::temp_directory_path() /
              ("syncarm-alloc-" + tag + "-" + std::to_string(getpid())))
                 .string();
  return o;
}

std::vector<std::uint8_t> shippedImage() {
  std::ifstream d(SYNCARM_SOURCE_DIR "/policy/images/DEFAULT");
  std::string name;
  d >> name;
  return image::readFile(SYNCARM_SOURCE_DIR "/policy/images/" + name);
}

constexpr std::uint32_t kSteps = 300;  // first contact: 90 s of mission time
constexpr std::uint32_t kFullEpisode = 0;  // the campaign's full episode (1,400 steps, 420 s)

/// The FSW's reliable writes as its own last frame counts them: frames sent
/// (seq) and telecommands acked, plus the few after it (mode change, HOLD,
/// SHUTDOWN frames and acks).
std::uint64_t reliableWrites(const ground::Ground& g) {
  if (g.telemetry().empty()) return 0;
  const syncarm_msg_Telemetry& t = g.telemetry().back();
  return std::uint64_t{t.seq} + t.tc_accepted + t.tc_rejected + 8;
}

TEST(FswAllocations, DdsJointsDlsTelecommandsAndUpload) {
  const RigOptions o = options("dds", "dls", false);
  std::uint64_t writes = 0;
  {
    SoakRig rig(o);
    ground::Ground& g = rig.ground();
    using io::TcKind;
    EXPECT_EQ(g.command(static_cast<std::uint8_t>(TcKind::kPing)).accepted, 1);
    EXPECT_EQ(g.command(static_cast<std::uint8_t>(TcKind::kMode), 7).accepted, 0);  // bad argument
    EXPECT_EQ(g.command(99).accepted, 0);                                           // bad kind
    EXPECT_EQ(g.command(static_cast<std::uint8_t>(TcKind::kCommit)).accepted, 0);   // nothing uploaded
    EXPECT_EQ(g.upload(shippedImage()).accepted, 1);
    EXPECT_EQ(rig.episode(1, 0, kSteps).state, 2);
    markSteady(rig);
    EXPECT_EQ(g.command(static_cast<std::uint8_t>(TcKind::kPing)).accepted, 1);
    EXPECT_EQ(g.command(static_cast<std::uint8_t>(TcKind::kMode), 7).accepted, 0);  // bad argument
    (void)g.upload(shippedImage());  // the same image again: its acks, whatever they say
    for (std::uint64_t seed : {2, 3, 4}) EXPECT_EQ(rig.episode(seed, 0, kFullEpisode).state, 2);
    EXPECT_EQ(g.command(static_cast<std::uint8_t>(TcKind::kMode), 2).accepted, 1);  // HOLD
    g.pumpTelemetry();
    writes = reliableWrites(g);
    EXPECT_EQ(rig.stop(), 0);
  }
  (void)checkCensus(readCensus(o.outDir + "/fsw.log"), o.outDir + "/fsw.log", writes);
  if (!HasFailure()) std::filesystem::remove_all(o.outDir);
}

TEST(FswAllocations, CanJointsShippedPolicy) {
  const RigOptions o = options("can", "policy", true);
  std::uint64_t writes = 0;
  {
    SoakRig rig(o);
    EXPECT_EQ(rig.ground().upload(shippedImage()).accepted, 1);
    EXPECT_EQ(rig.episode(1, 0, kSteps).state, 2);
    markSteady(rig);
    (void)rig.ground().upload(shippedImage());  // as above
    for (std::uint64_t seed : {2, 3, 4}) EXPECT_EQ(rig.episode(seed, 0, kFullEpisode).state, 2);
    writes = reliableWrites(rig.ground());
    EXPECT_EQ(rig.stop(), 0);
  }
  const std::map<std::string, std::uint64_t> perCaller =
      checkCensus(readCensus(o.outDir + "/fsw.log"), o.outDir + "/fsw.log", writes);
  // The CAN joint bus is the flight code's own (a UDP socket): never in Cyclone.
  EXPECT_EQ(perCaller.count("DdsJointBus11sendTorques") + perCaller.count("DdsJointBus10pollStates"),
            0u);
  if (!HasFailure()) std::filesystem::remove_all(o.outDir);
}

}  // namespace
}  // namespace syncarm::test
