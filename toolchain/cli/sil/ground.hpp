#pragma once
// The ground segment of the SIL (ground side: may allocate and throw): one
// DDS participant that sends telecommands and waits for their
// acknowledgements (resending until acknowledged), uploads policy images in
// CRC-checked chunks, starts episodes on the simulator and collects
// telemetry. Used by `syncarm sil`, `syncarm upload` and the SIL tests.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fsw/core/fnv1a.hpp"
#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/topics.hpp"

namespace syncarm::ground {

/// Loopback-only Cyclone config (shared/notes/cyclonedds.md), as XML text.
std::string loopbackConfigXml();
/// Writes it to `path` and sets CYCLONEDDS_URI for this process and its children.
void useLoopbackConfig(const std::string& path);

/// How the SIL's joint path runs (SPEC §8, docs/icd/can.md).
struct JointPath {
  bool can = true;             ///< through syncarm-bridge over CAN (false: DDS straight to the sim)
  bool udp = true;             ///< CAN-over-UDP on loopback (false: SocketCAN on `canIf`)
  std::string canIf = "vcan0";
  std::vector<std::string> bridgeExtra;  ///< more bridge arguments (fault injection)
};
/// syncarm-fsw's joint-bus arguments. CAN-over-UDP ports follow from the
/// domain (6000 + 2 d for the FSW, + 1 for the bridge): parallel runs never
/// share one, and they stay clear of DDS's and the kernel's ephemeral ports.
std::vector<std::string> fswJointArgs(const JointPath& p, std::uint32_t domain);
/// The FSW's CAN-over-UDP port on `domain` (the bridge's is one above).
std::uint32_t canUdpPort(std::uint32_t domain);
/// syncarm-bridge's arguments (empty when the path is DDS: no bridge runs).
std::vector<std::string> bridgeArgs(const JointPath& p, std::uint32_t domain);
/// "DDS", "CAN-over-UDP" or "SocketCAN vcan0", for logs.
std::string describe(const JointPath& p);

/// FNV-1a over the deterministic fields of a telemetry frame, chained into h:
/// every field but the run id (which run, not what happened) and the
/// wall-clock-dependent ones (exec_mean_us, exec_max_us, overruns,
/// deadline_misses, events_stored, events_suppressed), zeroed.
std::uint64_t hashTelemetry(std::uint64_t h, const syncarm_msg_Telemetry& t);
inline constexpr std::uint64_t kHashSeed = core::kFnvBasis;

/// A ground client's default telecommand source id (docs/icd/dds.md
/// § Several ground clients): (pid mod 2^24) * 256 + n, n = 1, 2, ... the
/// count of sources this process made (mod 255, never 0). Two launchers (two
/// pids) and two Ground objects of one process differ; never 0.
std::uint32_t defaultSource();

class Ground {
 public:
  /// `source` 0: defaultSource().
  Ground(std::uint32_t domainId, std::uint32_t runId, std::uint32_t source = 0);
  /// Sends one telecommand from this client's source with the next seq and
  /// waits for its ack (resends every 200 ms). Throws on timeout.
  syncarm_msg_TelecommandAck command(std::uint8_t kind, std::uint32_t arg0 = 0,
                                     const std::uint8_t* data = nullptr, std::uint32_t length = 0,
                                     std::optional<std::uint32_t> crc = {}, double timeoutS = 10.0);
  /// Sends a raw sample as is (malformed-command tests) and waits for its
  /// ack: the ack naming the sample's source, seq, kind and digest.
  syncarm_msg_TelecommandAck commandRaw(const syncarm_msg_Telecommand& tc, double timeoutS = 10.0);
  /// Waits until the FSW answers a PING.
  void waitFsw(double timeoutS = 20.0);
  /// Uploads `image` (begin, chunks of `chunk` bytes, commit). Returns the
  /// first rejecting ack, or the commit's ack.
  syncarm_msg_TelecommandAck upload(const std::vector<std::uint8_t>& image,
                                    std::uint32_t chunk = 4096);
  /// Starts an episode; waits until the sim confirms. Throws on timeout.
  void startEpisode(std::uint64_t seed, std::uint8_t campaign, std::uint32_t steps,
                    bool lockstep = true);
  /// Serves DDS (telemetry, status) until the episode ends; `onStatus` sees
  /// every status; `poll` runs between waits (return false to stop waiting).
  /// Returns the final status (state 2 done or 3 aborted). A lockstep episode
  /// that is done returns once the FSW's frame of its last tick is in
  /// telemetry() too (awaitLastFrame).
  syncarm_msg_EpisodeStatus waitEpisode(
      const std::function<void(const syncarm_msg_EpisodeStatus&)>& onStatus,
      const std::function<bool()>& poll = {}, double timeoutS = 3600.0);
  /// Takes pending telemetry into telemetry().
  void pumpTelemetry();
  /// Shuts the sim and the FSW down (best effort).
  void shutdown();
  std::uint32_t nextSeq() { return ++m_seq; }
  const std::vector<syncarm_msg_Telemetry>& telemetry() const { return m_tm; }
  std::uint32_t runId() const { return m_runId; }
  std::uint32_t source() const { return m_source; }

 private:
  /// After the final status: the FSW sends the frame of a lockstep episode's
  /// last tick with its last answer, yet it can arrive after the sim's status
  /// (a loaded host); a done episode waits for it, by its (episode, tick), up
  /// to kLastFrameWaitS (an FSW gone since: a liveness bound, not a timing
  /// rule). Otherwise (aborted, free run: no such frame) 200 ms for what is
  /// in flight.
  void awaitLastFrame(const syncarm_msg_EpisodeStatus& end);
  /// Drops acks no command waits for (repeats' answers): a sample left in a
  /// reader keeps the waitset triggered, and every wait would return at once.
  void dropStaleAcks();
  // 60 s: with 5 % loss both ways, in the TCG guest on a loaded host, the
  // repair once took over 10 s (tests/sil/netem, issue 26).
  static constexpr double kLastFrameWaitS = 60.0;

  std::uint32_t m_runId;
  std::uint32_t m_source;
  std::uint32_t m_seq = 0;
  std::uint32_t m_episodeSeq = 0;
  bool m_lockstep = true;         ///< of the episode started last
  std::size_t m_episodeFrom = 0;  ///< telemetry().size() when it was started
  io::DdsDomain m_dds;
  io::Topics m_topics;
  io::Writer<syncarm_msg_Telecommand> m_tcW;
  io::Reader<syncarm_msg_TelecommandAck, 8> m_ackR;
  io::Reader<syncarm_msg_Telemetry, 64> m_tmR;
  io::Writer<syncarm_msg_EpisodeCommand> m_epW;
  io::Reader<syncarm_msg_EpisodeStatus, 8> m_epR;
  std::vector<syncarm_msg_Telemetry> m_tm;
};

class Child;
/// Waits until the log at `path` contains `text` (`child`'s "up" line).
/// Throws with the log's text when the child exits first or on timeout.
void waitForLine(const std::string& path, const std::string& text, Child& child,
                 double timeoutS = 20.0);

/// One child process (fork + execv), killed and reaped on destruction.
class Child {
 public:
  Child(const std::string& exe, const std::vector<std::string>& args, const std::string& logPath);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  int pid() const { return m_pid; }
  /// Sends SIGKILL now.
  void kill();
  /// Waits up to timeoutS for exit (0: just looks); returns the exit status or -1.
  int wait(double timeoutS);

 private:
  int m_pid = -1;
  bool m_reaped = false;
};

}  // namespace syncarm::ground
