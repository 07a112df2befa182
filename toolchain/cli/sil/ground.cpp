#include "toolchain/cli/sil/ground.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "fsw/exec/rt_thread.hpp"
#include "fsw/io/telecommand.hpp"
#include "fsw/nn/crc32c.hpp"

namespace syncarm::ground {
namespace {

void fnvBytes(std::uint64_t& h, const void* p, std::size_t n) {
  h = core::fnv1a(h, p, n);
}

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

// Below Cyclone's port ranges (7400 + 250 d + ...) and the kernel's ephemeral
// range (32768+), so neither a DDS domain nor an OS-picked port can hold it.
std::uint32_t canUdpPort(std::uint32_t domain) { return 6000 + 2 * domain; }

std::vector<std::string> fswJointArgs(const JointPath& p, std::uint32_t domain) {
  if (!p.can) return {"--joint-bus", "dds"};
  const std::uint32_t port = canUdpPort(domain);
  if (p.udp)
    return {"--joint-bus", "can", "--can-transport", "udp", "--can-udp-ports",
            std::to_string(port) + ":" + std::to_string(port + 1)};
  return {"--joint-bus", "can", "--can-transport", "socketcan", "--can-if", p.canIf};
}

std::vector<std::string> bridgeArgs(const JointPath& p, std::uint32_t domain) {
  if (!p.can) return {};
  const std::uint32_t port = canUdpPort(domain);
  std::vector<std::string> a = {"--domain", std::to_string(domain)};
  if (p.udp) {
    a.insert(a.end(), {"--can-transport", "udp", "--can-udp-ports",
                       std::to_string(port + 1) + ":" + std::to_string(port)});
  } else {
    a.insert(a.end(), {"--can-transport", "socketcan", "--can-if", p.canIf});
  }
  a.insert(a.end(), p.bridgeExtra.begin(), p.bridgeExtra.end());
  return a;
}

std::string describe(const JointPath& p) {
  if (!p.can) return "DDS";
  return p.udp ? "CAN-over-UDP" : "SocketCAN " + p.canIf;
}

void waitForLine(const std::string& path, const std::string& text, Child& child,
                 double timeoutS) {
  const auto log = [&] {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const double end = nowS() + timeoutS;
  while (nowS() < end) {
    if (log().find(text) != std::string::npos) return;
    if (const int rc = child.wait(0.0); rc >= 0)
      throw std::runtime_error(path + ": exited with status " + std::to_string(rc) + ": " + log());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  throw std::runtime_error("no '" + text + "' in " + path + " within " + std::to_string(timeoutS) +
                           " s; it says: " + log());
}

std::string loopbackConfigXml() {
  return "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain Id=\"any\"><General>"
         "<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General><Discovery>"
         "<ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>\n";
}

void useLoopbackConfig(const std::string& path) {
  std::ofstream(path) << loopbackConfigXml();
  if (setenv("CYCLONEDDS_URI", ("file://" + path).c_str(), 1) != 0) {
    throw std::runtime_error("setenv CYCLONEDDS_URI failed");
  }
}

std::uint64_t hashTelemetry(std::uint64_t h, const syncarm_msg_Telemetry& t) {
  syncarm_msg_Telemetry c = t;
  c.run_id = 0;  // runs of one episode on different slots hash alike
  std::memset(c.exec_mean_us, 0, sizeof(c.exec_mean_us));
  std::memset(c.exec_max_us, 0, sizeof(c.exec_max_us));
  // Budget overruns and deadline misses come from wall-clock execution times
  // (on a shared host), and each one is an event: not part of the hash.
  std::memset(c.overruns, 0, sizeof(c.overruns));
  std::memset(c.deadline_misses, 0, sizeof(c.deadline_misses));
  c.events_stored = 0;
  c.events_suppressed = 0;
  fnvBytes(h, &c, sizeof(c));
  return h;
}

std::uint32_t defaultSource() {
  static std::uint32_t made = 0;
  const std::uint32_t n = 1 + (made++ % 255);
  return ((static_cast<std::uint32_t>(getpid()) & 0xFFFFFFu) << 8) | n;
}

Ground::Ground(std::uint32_t domainId, std::uint32_t runId, std::uint32_t source)
    : m_runId(runId), m_source(source != 0 ? source : defaultSource()) {
  using io::IoStatus;
  using io::QosProfile;
  if (m_dds.prepare(domainId, nullptr) != IoStatus::kOk ||
      m_topics.create(m_dds) != IoStatus::kOk ||
      m_tcW.prepare(m_dds, m_topics.tc, QosProfile::kCommand) != IoStatus::kOk ||
      m_ackR.prepare(m_dds, m_topics.ack, QosProfile::kCommand, true) != IoStatus::kOk ||
      m_tmR.prepare(m_dds, m_topics.telemetry, QosProfile::kTelemetry, true) != IoStatus::kOk ||
      m_epW.prepare(m_dds, m_topics.episodeCmd, QosProfile::kCommand) != IoStatus::kOk ||
      m_epR.prepare(m_dds, m_topics.episodeStatus, QosProfile::kCommand, true) != IoStatus::kOk) {
    throw std::runtime_error("ground: DDS set-up failed on domain " + std::to_string(domainId));
  }
}

void Ground::pumpTelemetry() {
  (void)m_tmR.take([&](const syncarm_msg_Telemetry& t) {
    if (t.run_id == m_runId) m_tm.push_back(t);
  });
}

syncarm_msg_TelecommandAck Ground::commandRaw(const syncarm_msg_Telecommand& tc, double timeoutS) {
  const std::uint32_t digest = io::tcDigest(tc);
  const double t0 = nowS();
  double lastSend = -1.0;
  while (nowS() - t0 < timeoutS) {
    if (lastSend < 0.0 || nowS() - lastSend > 0.2) {
      if (m_tcW.write(tc) != io::IoStatus::kOk)
        throw std::runtime_error("ground: telecommand write failed");
      lastSend = nowS();
    }
    (void)m_dds.wait(20'000'000);
    std::optional<syncarm_msg_TelecommandAck> got;
    (void)m_ackR.take([&](const syncarm_msg_TelecommandAck& a) {
      // Ours only when it names this very command: another client's ack, or
      // ours of another command on the same seq, is not the answer.
      if (a.run_id == m_runId && a.source == tc.source && a.seq == tc.seq && a.kind == tc.kind &&
          a.digest == digest) {
        got = a;
      }
    });
    pumpTelemetry();
    if (got) return *got;
  }
  throw std::runtime_error("ground: no acknowledgement for telecommand source " +
                           std::to_string(tc.source) + " seq " + std::to_string(tc.seq));
}

syncarm_msg_TelecommandAck Ground::command(std::uint8_t kind, std::uint32_t arg0,
                                           const std::uint8_t* data, std::uint32_t length,
                                           std::optional<std::uint32_t> crc, double timeoutS) {
  auto tc = std::make_unique<syncarm_msg_Telecommand>();
  std::memset(tc.get(), 0, sizeof(*tc));
  tc->run_id = m_runId;
  tc->source = m_source;
  tc->seq = nextSeq();
  tc->kind = kind;
  tc->arg0 = arg0;
  tc->length = length;
  if (data != nullptr && length > 0)
    std::memcpy(tc->data, data, std::min<std::size_t>(length, sizeof(tc->data)));
  tc->crc = crc ? *crc : (data != nullptr ? nn::crc32c(data, length) : 0U);
  return commandRaw(*tc, timeoutS);
}

void Ground::waitFsw(double timeoutS) {
  const syncarm_msg_TelecommandAck a =
      command(static_cast<std::uint8_t>(io::TcKind::kPing), 0, nullptr, 0, {}, timeoutS);
  m_seq = std::max(m_seq, a.last_seq);  // continue above what the FSW executed last of this source
}

syncarm_msg_TelecommandAck Ground::upload(const std::vector<std::uint8_t>& image,
                                          std::uint32_t chunk) {
  syncarm_msg_TelecommandAck a = command(static_cast<std::uint8_t>(io::TcKind::kBeginUpload),
                                         static_cast<std::uint32_t>(image.size()));
  if (!a.accepted) return a;
  for (std::size_t off = 0; off < image.size(); off += chunk) {
    const auto n = static_cast<std::uint32_t>(std::min<std::size_t>(chunk, image.size() - off));
    a = command(static_cast<std::uint8_t>(io::TcKind::kChunk), static_cast<std::uint32_t>(off),
                image.data() + off, n);
    if (!a.accepted) return a;
  }
  return command(static_cast<std::uint8_t>(io::TcKind::kCommit));
}

void Ground::startEpisode(std::uint64_t seed, std::uint8_t campaign, std::uint32_t steps,
                          bool lockstep) {
  syncarm_msg_EpisodeCommand c{};
  c.run_id = m_runId;
  c.seq = ++m_episodeSeq;
  c.action = 1;
  c.campaign = campaign;
  c.lockstep = lockstep ? 1 : 0;
  c.seed = seed;
  c.steps = steps;
  m_lockstep = lockstep;
  m_episodeFrom = m_tm.size();
  const double t0 = nowS();
  double lastSend = -1.0;
  while (nowS() - t0 < 20.0) {
    if (lastSend < 0.0 || nowS() - lastSend > 0.2) {
      (void)m_epW.write(c);  // resent until confirmed
      lastSend = nowS();
    }
    (void)m_dds.wait(20'000'000);
    bool ok = false;
    (void)m_epR.take([&](const syncarm_msg_EpisodeStatus& s) {
      if (s.run_id == m_runId && s.seq == c.seq && s.state >= 1) ok = true;
    });
    pumpTelemetry();
    if (ok) return;
  }
  throw std::runtime_error("ground: the simulator did not confirm the episode start");
}

syncarm_msg_EpisodeStatus Ground::waitEpisode(
    const std::function<void(const syncarm_msg_EpisodeStatus&)>& onStatus,
    const std::function<bool()>& poll, double timeoutS) {
  const double t0 = nowS();
  while (nowS() - t0 < timeoutS) {
    (void)m_dds.wait(50'000'000);
    std::optional<syncarm_msg_EpisodeStatus> end;
    (void)m_epR.take([&](const syncarm_msg_EpisodeStatus& s) {
      if (s.run_id != m_runId || s.seq != m_episodeSeq) return;
      if (onStatus) onStatus(s);
      if (s.state >= 2) end = s;
    });
    pumpTelemetry();
    dropStaleAcks();
    if (end) {
      awaitLastFrame(*end);
      return *end;
    }
    if (poll && !poll()) break;
  }
  syncarm_msg_EpisodeStatus s{};
  s.state = 3;
  return s;
}

void Ground::awaitLastFrame(const syncarm_msg_EpisodeStatus& end) {
  const bool due = m_lockstep && end.state == 2;
  const auto arrived = [&] {
    for (std::size_t i = std::min(m_episodeFrom, m_tm.size()); i < m_tm.size(); ++i)
      if (m_tm[i].episode == end.episode && m_tm[i].episode_tick == end.tick) return true;
    return false;
  };
  const double t0 = nowS();
  while (nowS() - t0 < (due ? kLastFrameWaitS : 0.2)) {
    if (due && arrived()) return;
    (void)m_dds.wait(20'000'000);
    pumpTelemetry();
    dropStaleAcks();
  }
}

void Ground::dropStaleAcks() {
  (void)m_ackR.take([](const syncarm_msg_TelecommandAck&) {});
}

void Ground::shutdown() {
  syncarm_msg_EpisodeCommand c{};
  c.run_id = m_runId;
  c.seq = ++m_episodeSeq;
  c.action = 3;
  for (int i = 0; i < 3; ++i) (void)m_epW.write(c);
  try {
    (void)command(static_cast<std::uint8_t>(io::TcKind::kShutdown), 0, nullptr, 0, {}, 2.0);
  } catch (const std::exception&) {
    // already gone: nothing to shut down
  }
}

Child::Child(const std::string& exe, const std::vector<std::string>& args,
             const std::string& logPath) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  m_pid = fork();
  if (m_pid < 0) throw std::runtime_error("fork failed");
  if (m_pid == 0) {
    const int fd = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
}

void Child::kill() {
  if (m_pid > 0 && !m_reaped) ::kill(m_pid, SIGKILL);
}

int Child::wait(double timeoutS) {
  if (m_pid <= 0 || m_reaped) return -1;
  const double t0 = nowS();
  for (;;) {  // polls at least once: wait(0) tells whether it has exited
    int st = 0;
    if (waitpid(m_pid, &st, WNOHANG) == m_pid) {
      m_reaped = true;
      return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    }
    if (nowS() - t0 >= timeoutS) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

Child::~Child() {
  if (m_pid > 0 && !m_reaped) {
    if (wait(3.0) < 0) {
      kill();
      (void)wait(2.0);
    }
  }
}

}  // namespace syncarm::ground
