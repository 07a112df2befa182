// syncarm-tap: the read-only ground tap of a running SIL (issue 18, the live
// page). It joins the SIL's DDS domain with readers only (it never creates a
// writer: no telecommand, no episode command), takes the FSW's telemetry,
// the sim's episode status and, unless --no-states, the sim's NavState and
// JointState decimated to one state per --state-every ticks (the live 3D
// view), and prints one JSON object per line on stdout (docs/icd/live.md):
// hello, telemetry, status, state, event (derived: tap_events.hpp) and a
// "tap" heartbeat every second of wall time with its counters, so a reader
// knows the tap is alive while no FSW runs. The FSW and sim may start after
// the tap and may go away: the tap keeps running until SIGINT / SIGTERM.
//   syncarm-tap --domain D [--run-id R] [--no-states] [--state-every N]
// Ground tool: exceptions are caught here and turned into a message + exit 1.
#include <csignal>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/topics.hpp"
#include "toolchain/cli/sil/loopback_config.hpp"
#include "toolchain/cli/sil/steady_seconds.hpp"
#include "toolchain/cli/tap/json_line.hpp"
#include "toolchain/cli/tap/tap_events.hpp"
#include "toolchain/cli/tap/tap_frames.hpp"

namespace {

using namespace syncarm;
std::atomic<bool> g_stop{false};

struct Options {
  std::uint32_t domain = 0;
  std::uint32_t runId = 1;
  bool states = true;
  std::uint32_t stateEvery = 10;  ///< ticks: 10 = 10 Hz of sim time (the replay's rate)
};

enum Topic : std::size_t { kTelemetry, kStatus, kNav, kJoint, kTopics };

/// Counts of what the tap passed on and what it refused, per topic.
struct Counts {
  std::array<std::uint64_t, kTopics> kept{}, otherRun{}, badValue{};
  std::uint64_t states = 0, events = 0, staleStatus = 0;
  void count(Topic t, tap::Reject r) {
    if (r == tap::Reject::kNone) ++kept[t];
    if (r == tap::Reject::kOtherRun) ++otherRun[t];
    if (r == tap::Reject::kBadValue) ++badValue[t];
  }
};

/// Writes `line` to stdout; throws when stdout is gone (the live server exited).
void emit(const std::string& line) {
  if (std::fwrite(line.data(), 1, line.size(), stdout) != line.size())
    throw std::runtime_error("stdout closed");
}

class Tap {
 public:
  explicit Tap(const Options& o) : m_options(o) {
    using io::IoStatus;
    using io::QosProfile;
    // The ICD's QoS (docs/icd/dds.md): readers match the writers' profiles.
    if (m_dds.prepare(o.domain, nullptr) != IoStatus::kOk ||
        m_topics.create(m_dds) != IoStatus::kOk ||
        m_tm.prepare(m_dds, m_topics.telemetry, QosProfile::kTelemetry, true) != IoStatus::kOk ||
        m_st.prepare(m_dds, m_topics.episodeStatus, QosProfile::kCommand, true) !=
            IoStatus::kOk ||
        (o.states && (m_nav.prepare(m_dds, m_topics.nav, QosProfile::kStream, false) !=
                          IoStatus::kOk ||
                      m_joint.prepare(m_dds, m_topics.joint, QosProfile::kStream, false) !=
                          IoStatus::kOk)))
      throw std::runtime_error("DDS set-up failed on domain " + std::to_string(o.domain));
  }

  /// Serves until SIGINT / SIGTERM.
  void run() {
    emit(tap::JsonLine().str("type", "hello").num("domain", m_options.domain)
             .num("run_id", m_options.runId).flag("states", m_options.states)
             .num("state_every_ticks", m_options.stateEvery).line());
    std::fflush(stdout);
    double lastBeat = ground::nowS();
    while (!g_stop.load()) {
      // Telemetry and status wake the waitset; the 100 Hz-of-sim-time
      // streams are polled at most every 10 ms of wall time instead, so a
      // lockstep run (~30x real time) does not wake the tap 6000 times a second.
      (void)m_dds.wait(10'000'000);  // a timeout is the normal idle case
      takeTelemetry();
      takeStatus();
      if (m_options.states) takeStates();
      if (ground::nowS() - lastBeat >= 1.0) {
        heartbeat();
        lastBeat = ground::nowS();
      }
      std::fflush(stdout);
    }
  }

 private:
  void takeTelemetry() {
    (void)m_tm.take([&](const syncarm_msg_Telemetry& t) {
      const tap::Reject r = tap::check(t, m_options.runId);
      m_counts.count(kTelemetry, r);
      if (r != tap::Reject::kNone) return;
      emit(tap::telemetryLine(t));
      for (const std::string& e : m_events.onTelemetry(t)) {
        emit(e);
        ++m_counts.events;
      }
    });
  }

  void takeStatus() {
    (void)m_st.take([&](const syncarm_msg_EpisodeStatus& s) {
      const tap::Reject r = tap::check(s, m_options.runId);
      if (r == tap::Reject::kNone && m_events.staleStatus(s)) {
        ++m_counts.staleStatus;
        return;
      }
      m_counts.count(kStatus, r);
      if (r != tap::Reject::kNone) return;
      emit(tap::statusLine(s));
      for (const std::string& e : m_events.onStatus(s)) {
        emit(e);
        ++m_counts.events;
      }
    });
  }

  /// The newest nav sample of a new --state-every bucket (or the episode's
  /// last tick), with the newest joint sample of the same episode.
  void takeStates() {
    (void)m_joint.take([&](const syncarm_msg_JointState& j) {
      const tap::Reject r = tap::check(j, m_options.runId);
      m_counts.count(kJoint, r);
      if (r == tap::Reject::kNone) m_lastJoint = j;
    });
    bool fresh = false;
    (void)m_nav.take([&](const syncarm_msg_NavState& n) {
      const tap::Reject r = tap::check(n, m_options.runId);
      m_counts.count(kNav, r);
      if (r != tap::Reject::kNone) return;
      const bool newBucket = n.episode != m_lastNav.episode ||
                             n.tick / m_options.stateEvery != m_lastNav.tick / m_options.stateEvery ||
                             ((n.flags & 1U) != 0 && n.tick != m_lastNav.tick);
      if (!m_haveNav || newBucket) {  // the first sample of a bucket: nearest its tick
        m_pending = n;
        fresh = true;
      }
      m_haveNav = true;
      m_lastNav = n;
    });
    if (fresh && m_lastJoint.episode == m_pending.episode && m_lastJoint.run_id == m_options.runId) {
      emit(tap::stateLine(m_pending, m_lastJoint));
      ++m_counts.states;
    }
  }

  void heartbeat() {
    tap::JsonLine j;
    j.str("type", "tap").num("kept_telemetry", m_counts.kept[kTelemetry]);
    j.num("kept_status", m_counts.kept[kStatus]).num("kept_nav", m_counts.kept[kNav]);
    j.num("kept_joint", m_counts.kept[kJoint]).num("states", m_counts.states);
    j.num("events", m_counts.events).num("stale_status", m_counts.staleStatus);
    const char* names[kTopics] = {"telemetry", "status", "nav", "joint"};
    for (std::size_t t = 0; t < kTopics; ++t) {
      j.num(("other_run_" + std::string(names[t])).c_str(), m_counts.otherRun[t]);
      j.num(("bad_value_" + std::string(names[t])).c_str(), m_counts.badValue[t]);
    }
    emit(j.line());
  }

  Options m_options;
  io::DdsDomain m_dds;
  io::Topics m_topics;
  io::Reader<syncarm_msg_Telemetry, 64> m_tm;
  io::Reader<syncarm_msg_EpisodeStatus, 8> m_st;
  io::Reader<syncarm_msg_NavState, 4> m_nav;
  io::Reader<syncarm_msg_JointState, 4> m_joint;
  syncarm_msg_NavState m_lastNav{}, m_pending{};
  syncarm_msg_JointState m_lastJoint{};
  bool m_haveNav = false;
  tap::EventDeriver m_events;
  Counts m_counts;
};

void onSignal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"syncarm-tap: read-only JSON-lines tap of a running SIL's DDS domain"};
  Options o;
  std::string config;
  app.add_option("--domain", o.domain, "the SIL's DDS domain 1..232")
      ->required()
      ->check(CLI::Range(1, 232));
  app.add_option("--run-id", o.runId, "the SIL's run id (samples of other runs are counted, "
                                      "not shown)")
      ->capture_default_str();
  app.add_flag("!--no-states", o.states, "no NavState / JointState (no 3D view)");
  app.add_option("--state-every", o.stateEvery, "ticks per state line (10: 10 Hz of sim time)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--cyclone-config", config,
                 "where to write the loopback Cyclone config (default: a temporary file, "
                 "removed at exit)");
  CLI11_PARSE(app, argc, argv);
  const bool temporary = config.empty();
  if (temporary)
    config = (std::filesystem::temp_directory_path() /
              ("syncarm-tap-" + std::to_string(getpid()) + ".xml")).string();
  int rc = 0;
  try {
    ground::useLoopbackConfig(config);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGPIPE, SIG_IGN);  // a closed stdout is a write error, handled in emit()
    Tap tap(o);
    tap.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm-tap: %s\n", e.what());
    rc = 1;
  }
  if (temporary) std::filesystem::remove(config);
  return rc;
}
