#pragma once
// One SIL pair for a test: syncarm-fsw and syncarm-sim (and, for a CAN joint
// path, syncarm-bridge) as child processes on
// a domain, run id and CAN-over-UDP ports of their own (tests/support/
// sil_slot.hpp: distinct for any ctest -j), a loopback-only Cyclone config,
// and a ground station. Plus the in-process
// reference runner for the same seed (the independent result to compare).
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fsw/io/telecommand.hpp"
#include "sim/mc/episode.hpp"
#include "tests/support/sil_slot.hpp"
#include "toolchain/cli/image/image_writer.hpp"
#include "toolchain/cli/sil/child.hpp"
#include "toolchain/cli/sil/ground.hpp"
#include "toolchain/cli/sil/joint_path.hpp"
#include "toolchain/cli/sil/steady_seconds.hpp"

namespace syncarm::test {

/// The current gtest's full name ("Suite.Test").
std::string currentTestName();

class SilPair {
 public:
  /// guidance: "dls" or "policy". `tag` distinguishes pairs of one test.
  /// `joints`: the joint path (default: DDS straight to the sim, no bridge).
  /// `staleTimeoutMs`: the FSW's --stale-timeout-ms. Lockstep tests keep it
  /// far above any stall a loaded host can cause (a stale tick changes the
  /// telemetry); the test of a dead sim asks for the flight value, 250 ms.
  /// `guidanceDeadline`, `rta`: the flight table's guidance LET deadline D
  /// and rta_enabled (a copy of fsw/config/flight.cfg with those values is
  /// the FSW's --flight-config).
  explicit SilPair(const std::string& guidance = "dls", const std::string& tag = "",
                   const ground::JointPath& joints = ddsJoints(),
                   int staleTimeoutMs = kLockstepStaleMs,
                   std::uint32_t guidanceDeadline = exec::kDefaultGuidanceDeadline,
                   bool rta = false);
  static constexpr int kLockstepStaleMs = 5000;
  /// The restart tests' timeout: short, so the HOLD comes soon after a kill,
  /// yet above the stall of a freshly started process's first ticks. Under
  /// ThreadSanitizer a cold process stalls past 1 s (measured: the fresh
  /// episode after a restart then had a stale tick and left the reference).
#if defined(__SANITIZE_THREAD__)
  static constexpr int kRestartStaleMs = 4000;
#else
  static constexpr int kRestartStaleMs = 1000;
#endif
  static ground::JointPath ddsJoints() {
    ground::JointPath p;
    p.can = false;
    return p;
  }
  ~SilPair();
  ground::Ground& ground() { return *m_ground; }
  ground::Child& sim() { return *m_sim; }
  /// The bridge's log (its counters are printed at exit), "" without a bridge.
  std::string bridgeLog() const;
  /// Shuts the processes down and waits for them (the bridge prints its counters).
  void stop();
  std::uint32_t domain() const { return m_domain; }
  /// Commands SYNC (asserting the ack) and starts an episode.
  void start(std::uint64_t seed, sim::Campaign c, std::uint32_t steps);
  /// Waits for the end; poll() runs between waits.
  syncarm_msg_EpisodeStatus finish(
      const std::function<void(const syncarm_msg_EpisodeStatus&)>& onStatus = {});
  /// Telemetry hash of every frame received.
  std::uint64_t telemetryHash() const;

  /// Processes that die (issue 15): SIGKILL one now and reap it; restart()
  /// starts it again with the same arguments (the FSW: the same table store)
  /// and waits until it is up (the FSW: answers a PING). Logs: <name>.<n>.log.
  enum class Proc : std::uint8_t { kFsw, kSim, kBridge };
  void kill(Proc p);
  void restart(Proc p);
  /// The FSW's persisted policy image (--store).
  std::string storePath() const { return m_out + "/policy.img"; }

 private:
  void spawn(Proc p);
  std::unique_ptr<ground::Child>& child(Proc p);
  std::unique_ptr<SilSlot> m_slot;  ///< held until the processes are gone
  std::uint32_t m_domain = 0;
  std::string m_out;
  std::unique_ptr<ground::Child> m_fsw, m_sim, m_bridge;
  std::vector<std::string> m_args[3];  ///< per Proc, for restart()
  int m_starts[3] = {0, 0, 0};
  bool m_dead[3] = {false, false, false};  ///< killed by kill(), not restarted yet
  bool m_stopped = false;
  std::unique_ptr<ground::Ground> m_ground;
};

/// The restart tests' kill points: SYNCARM_RESTART_SEED (default 15) plus
/// `salt`, one per test, so the tests kill at different ticks (printed).
std::mt19937_64 restartRng(std::uint64_t salt);

/// Steady-clock seconds (the restart tests' wall figures; never asserted).
using ground::nowS;

/// Where a restart test killed a process during a running episode.
struct KillPoint {
  std::uint32_t after = 0;     ///< the status tick waited for (a random hundred, 100..3000)
  int delayMs = 0;             ///< then a random 0..50 ms more
  std::uint32_t seenTick = 0;  ///< the status tick seen (0: the episode never got there)
  double killedAtS = 0.0;      ///< nowS() at the kill
};

/// The ticks the FSW ran on stale nav from frame `start` to frame `to` of one
/// episode, counted in its executive ticks: in an episode every tick it
/// releases is fresh (the episode tick advances by one) or stale (it does
/// not), so this is the executive ticks between the two less the episode
/// ticks. Both must be frames filled from their own tick's jobs: the
/// episode's first (its mode change to SYNC at tick 0) and a mode-change
/// frame such as the first in HOLD. `to.nav_stale - start.nav_stale` must
/// equal it whatever a loaded host did (a stale tick before a kill is the
/// FSW's rule at work, not an error); `to.nav_age` says how many of them
/// follow the last fresh tick.
std::uint32_t staleTicksBetween(const syncarm_msg_Telemetry& start,
                                const syncarm_msg_Telemetry& to);

/// Draws a kill point from `rng`, waits for it in `p`'s running episode and
/// kills `proc`. Returns at the kill, or, with `end`, once the episode's
/// final status is in (written to `end`).
KillPoint killInEpisode(SilPair& p, SilPair::Proc proc, std::mt19937_64& rng,
                        syncarm_msg_EpisodeStatus* end = nullptr);

/// The reference runner (sim/mc) with the DLS baseline, or with the policy
/// image `policyImage` (bytes) when non-empty; `joints`: its joint path
/// (default exact, as over DDS).
/// `guidanceDeadline`: D of the flight table variant the runner follows.
sim::EpisodeResult referenceRun(std::uint64_t seed, sim::Campaign c, std::uint32_t steps,
                                const std::vector<std::uint8_t>& policyImage = {},
                                const sim::JointPathModel& joints = {},
                                std::uint32_t guidanceDeadline = exec::kDefaultGuidanceDeadline);

/// The sim's end-of-episode status (its truth) equals the reference's result
/// to the bit: hash, steps, success report, reward sum, min sigma, final errors.
void expectStatusEqualsReference(const syncarm_msg_EpisodeStatus& s, const sim::EpisodeResult& r);

/// The CAN joint path as the reference runner's joint-path model: TPDO1
/// position and rate, RPDO1 torque, each rounded through the codec's counts.
sim::JointPathModel canJointQuantization();

/// A 32-300-300-300-14 network with small output weights (gentle commands),
/// signed with the trusted test key.
std::vector<std::uint8_t> gentlePolicy(std::uint32_t version);
/// Its spec (unsigned images for the rejection tests).
image::PolicySpec gentleSpec(std::uint32_t version);

}  // namespace syncarm::test
