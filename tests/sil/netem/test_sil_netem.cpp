// The SIL on a faulty network (issue 15): inside the vcan guest (this host's
// kernel has no netem), guest_netem.sh runs each NetemRun test as a process
// of its own in a network namespace whose loopback carries a tc netem qdisc
// (loss, delay, reordering; none for the clean run), then NetemCompare
// outside it. NetemRun.* writes one record per run ($SYNCARM_OUT/<condition>.
// <path>.rec); NetemCompare.* asserts on them. Outside the guest they fail.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <thread>

#include "tests/sil/dds/sil_fixture.hpp"
#include "tests/sil/netem/netem_record.hpp"

namespace syncarm::test {
namespace {

using netem::Record;

constexpr std::uint64_t kSeed = 2;
constexpr int kFlightStaleMs = 250;     ///< --stale-timeout-ms of flight (docs/icd/dds.md)
constexpr std::uint32_t kStaleLimit = 3;  ///< nav_stale_limit_ticks, fsw/config/flight.cfg
constexpr std::uint32_t kTicksPerStep = 30;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::string(v) : std::string();
}

std::uint32_t steps() {
  const std::string s = env("SYNCARM_NETEM_STEPS");
  return s.empty() ? 20U : static_cast<std::uint32_t>(std::strtoul(s.c_str(), nullptr, 10));
}

/// $SYNCARM_OUT/<condition>.<path>.rec, or "" (and a failure) outside the harness.
std::string recordPath(const std::string& path) {
  const std::string out = env("SYNCARM_OUT"), cond = env("SYNCARM_NETEM_COND");
  if (out.empty() || cond.empty()) {
    ADD_FAILURE() << "SYNCARM_OUT / SYNCARM_NETEM_COND not set: these tests run inside the "
                     "guest (ctest -R netem; tests/sil/netem/guest_netem.sh)";
    return "";
  }
  return out + "/" + cond + "." + path + ".rec";
}

void putTelemetry(Record& r, const std::vector<syncarm_msg_Telemetry>& tm) {
  r.set("tm.frames", std::uint64_t{tm.size()});
  if (tm.empty()) return;
  const syncarm_msg_Telemetry& t = tm.back();
  r.set("tm.mode", std::uint64_t{t.mode});
  r.set("tm.hold_reason", std::uint64_t{t.hold_reason});
  r.set("tm.nav_stale", std::uint64_t{t.nav_stale});
  r.set("tm.joint_missing", std::uint64_t{t.joint_missing});
  r.set("tm.joint_rejected", std::uint64_t{t.joint_rejected});
  r.set("tm.joint_faults", std::uint64_t{t.joint_faults});
}

/// Sends this slot's CAN-over-UDP datagrams (both ports) to the prio root's
/// clean band 1:1, past netem (guest_netem.sh builds the qdiscs).
void exemptTunnel(std::uint32_t domain) {
  const std::uint32_t port = ground::canUdpPort(domain);
  for (const std::uint32_t p : {port, port + 1}) {
    const std::string cmd =
        "tc filter add dev lo parent 1: protocol ip prio 1 u32 match ip protocol 17 0xff "
        "match ip dport " + std::to_string(p) + " 0xffff flowid 1:1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
}

// One lockstep episode over the joint path SYNCARM_NETEM_PATH: dds, or
// CAN-over-UDP (can: the tunnel exempt from netem when
// SYNCARM_NETEM_EXEMPT_TUNNEL=1; tunnel: not).
TEST(NetemRun, Lockstep) {
  const std::string path = env("SYNCARM_NETEM_PATH");
  ASSERT_TRUE(path == "dds" || path == "can" || path == "tunnel") << "SYNCARM_NETEM_PATH=" << path;
  const std::string file = recordPath(path);
  ASSERT_FALSE(file.empty());
  ground::JointPath joints;  // CAN-over-UDP through syncarm-bridge
  if (path == "dds") joints = SilPair::ddsJoints();
  SilPair p("dls", "#" + path, joints);
  if (path == "can" && env("SYNCARM_NETEM_EXEMPT_TUNNEL") == "1") exemptTunnel(p.domain());
  if (HasFatalFailure()) return;
  const auto t0 = std::chrono::steady_clock::now();
  p.start(kSeed, sim::Campaign::kNominal, steps());
  if (HasFatalFailure()) return;
  const syncarm_msg_EpisodeStatus s = p.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Record r;
  netem::putStatus(r, s);
  r.set("sim_last_tick", std::uint64_t{s.tick});
  r.set("test_wall_s", wall);
  r.set("tm.hash", p.telemetryHash());
  putTelemetry(r, p.ground().telemetry());
  p.stop();
  std::printf("%s", p.bridgeLog().c_str());
  ASSERT_TRUE(r.write(file)) << file;
  std::printf("netem %s %s: state %u, hash %016llx, resends %u, %.2f s\n",
              env("SYNCARM_NETEM_COND").c_str(), path.c_str(), s.state,
              static_cast<unsigned long long>(s.hash), s.resends, wall);
}

/// Free-running episode (sim on CLOCK_MONOTONIC, FSW on the flight stale
/// timeout); `during(status, ground)` runs at every status. After the end,
/// waits out the stale bound so a HOLD caused by a lost last tick shows.
Record freeRun(const std::function<void(const syncarm_msg_EpisodeStatus&)>& during) {
  EXPECT_TRUE(env("SYNCARM_SIL_STALE_MS").empty()) << "free-run takes the flight stale timeout";
  SilPair p("dls", "#free", SilPair::ddsJoints(), kFlightStaleMs);
  const syncarm_msg_TelecommandAck a =
      p.ground().command(static_cast<std::uint8_t>(io::TcKind::kMode), 1);
  EXPECT_EQ(a.accepted, 1) << a.reason;
  if (a.accepted != 1) return {};
  p.ground().startEpisode(kSeed, static_cast<std::uint8_t>(sim::Campaign::kNominal), steps(),
                          false);
  const syncarm_msg_EpisodeStatus s = p.finish(during);
  // (stale limit + 1) stale timeouts and a margin: time for the HOLD frame.
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds((kStaleLimit + 1) * kFlightStaleMs + 1000);
  while (std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    p.ground().pumpTelemetry();
  }
  Record r;
  netem::putStatus(r, s);
  r.set("sim_last_tick", std::uint64_t{s.tick});
  const std::vector<syncarm_msg_Telemetry>& tm = p.ground().telemetry();
  putTelemetry(r, tm);
  // The episode's frames: first SYNC frame, last fresh SYNC frame (nav_age 0)
  // before any HOLD, first HOLD. Reliable telemetry can deliver the stale
  // ticks of a silence before its HOLD frame: they belong to the silence.
  const syncarm_msg_Telemetry *first = nullptr, *lastFresh = nullptr, *hold = nullptr;
  bool endSeen = false;
  for (const syncarm_msg_Telemetry& t : tm) {
    if (t.episode != s.episode) continue;
    if (t.episode_tick == s.tick) endSeen = true;  // the frame of the last tick
    if (t.mode == 2 && hold == nullptr) hold = &t;
    if (t.mode == 1 && hold == nullptr) {
      if (first == nullptr) first = &t;
      if (t.nav_age == 0) lastFresh = &t;
    }
  }
  r.set("end_seen", std::uint64_t{endSeen});
  if (first != nullptr && lastFresh != nullptr) {
    // One executive tick per fresh (nav, joint) pair: sim ticks the FSW never
    // got fresh (lost, or overtaken by a newer one) between the two frames.
    r.set("sync.sim_ticks", std::uint64_t{lastFresh->episode_tick - first->episode_tick});
    r.set("sync.fsw_ticks", std::uint64_t{lastFresh->exec_tick - first->exec_tick});
    r.set("sync.stale_delta", std::uint64_t{lastFresh->nav_stale - first->nav_stale});
  }
  r.set("hold", std::uint64_t{hold != nullptr});
  if (hold != nullptr) {
    r.set("hold.reason", std::uint64_t{hold->hold_reason});
    r.set("hold.nav_age", std::uint64_t{hold->nav_age});
    r.set("hold.episode_tick", std::uint64_t{hold->episode_tick});
    r.set("hold.stale_delta",
          std::uint64_t{hold->nav_stale - (lastFresh != nullptr ? lastFresh->nav_stale : 0U)});
  }
  return r;
}

TEST(NetemRun, FreeRun) {
  const std::string file = recordPath("free");
  ASSERT_FALSE(file.empty());
  const Record r = freeRun({});
  ASSERT_TRUE(r.write(file)) << file;
}

// A blackout longer than the stale bound: 100 % loss for 1.5 s (150 sim
// ticks, 6 stale timeouts) from the status at tick >= 200 on.
TEST(NetemRun, FreeRunBlackout) {
  const std::string file = recordPath("free");
  ASSERT_FALSE(file.empty());
  bool done = false;
  int rcOn = -1, rcOff = -1;
  std::uint32_t from = 0;
  const Record r = freeRun([&](const syncarm_msg_EpisodeStatus& s) {
    if (done || s.tick < 200) return;
    done = true;
    from = s.tick;
    rcOn = std::system("tc qdisc add dev lo root netem loss 100%");
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    rcOff = std::system("tc qdisc del dev lo root");
  });
  ASSERT_TRUE(r.write(file)) << file;
  ASSERT_TRUE(done) << "no status at tick >= 200";
  ASSERT_EQ(rcOn, 0);
  ASSERT_EQ(rcOff, 0);
  EXPECT_EQ(r.u("result.state"), 2U) << "the sim runs on: the episode ends";
  ASSERT_EQ(r.u("hold"), 1U) << "no HOLD after a silence of 6 stale timeouts";
  EXPECT_EQ(r.u("hold.reason"), 2U) << "nav-stale";
  // The stale limit (3rd stale tick) asks for HOLD; it is in force from the
  // next tick boundary: the HOLD frame is the 4th stale tick (or, when a
  // periodic frame is due on it, that frame first, with the 3rd's status).
  EXPECT_GE(r.u("hold.nav_age"), kStaleLimit);
  EXPECT_LE(r.u("hold.nav_age"), kStaleLimit + 1);
  EXPECT_EQ(r.u("hold.stale_delta"), r.u("hold.nav_age"));
  EXPECT_GE(r.u("hold.episode_tick"), from) << "last fresh tick: after the status that began it";
  EXPECT_EQ(r.u("sync.stale_delta"), 0U) << "no stale tick before the blackout";
}

}  // namespace
}  // namespace syncarm::test
