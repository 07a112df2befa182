#include "tests/soak/soak_rig.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "fsw/io/telecommand.hpp"
#include "tests/support/test_names.hpp"
#include "toolchain/cli/sil/joint_path.hpp"
#include "toolchain/cli/sil/loopback_config.hpp"

namespace syncarm::test {
namespace fs = std::filesystem;

namespace {
/// The number after `key` on its line of /proc/PID/status, or -1.
long statusField(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\n" + key);
  if (at == std::string::npos) return -1;
  return std::stol(text.substr(at + key.size() + 1));
}
}  // namespace

ProcSample sampleProcess(int pid) {
  ProcSample s;
  const std::string dir = "/proc/" + std::to_string(pid);
  std::ifstream in(dir + "/status");
  if (!in) return s;
  const std::string text =
      test::prefixed("\n", std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  s.rssKb = statusField(text, "VmRSS:");
  s.threads = statusField(text, "Threads:");
  std::error_code ec;
  long n = 0;
  for (fs::directory_iterator it(dir + "/fd", ec), end; !ec && it != end; it.increment(ec)) ++n;
  if (!ec) s.fds = n;
  return s;
}

SoakRig::SoakRig(const RigOptions& o) : m_o(o) {
  m_slot = SilSlot::claim();
  const std::uint32_t domain = m_slot->domain();
  const std::string d = std::to_string(domain);
  const std::string run = std::to_string(m_slot->runId());
  fs::remove_all(m_o.outDir);
  fs::create_directories(m_o.outDir);
  ground::useLoopbackConfig(m_o.outDir + "/cyclonedds.xml");
  ground::JointPath joints;
  joints.can = m_o.canJoints;
  std::vector<std::string> fswArgs = {
      "--domain", d, "--run-id", run, "--guidance", m_o.guidance, "--trust",
      SYNCARM_SOURCE_DIR "/tests/data/keys/policy_test.pub", "--store", m_o.outDir + "/policy.img",
      "--flight-config", SYNCARM_SOURCE_DIR "/fsw/config/flight.cfg", "--stale-timeout-ms",
      std::to_string(m_o.staleTimeoutMs)};
  for (const std::string& a : ground::fswJointArgs(joints, domain)) fswArgs.push_back(a);
  m_fsw = std::make_unique<ground::Child>(m_o.binDir + "/" + m_o.fswExe, fswArgs, fswLogPath());
  m_sim = std::make_unique<ground::Child>(m_o.binDir + "/syncarm-sim",
                                          std::vector<std::string>{"--domain", d, "--run-id", run},
                                          m_o.outDir + "/sim.log");
  if (joints.can) {
    std::vector<std::string> b = ground::bridgeArgs(joints, domain);
    b.insert(b.end(), {"--run-id", run});
    m_bridge = std::make_unique<ground::Child>(m_o.binDir + "/syncarm-bridge", b,
                                               m_o.outDir + "/bridge.log");
    ground::waitForLine(m_o.outDir + "/bridge.log", "syncarm-bridge: up", *m_bridge);
  }
  m_ground = std::make_unique<ground::Ground>(domain, m_slot->runId());
  m_ground->waitFsw();
}

syncarm_msg_EpisodeStatus SoakRig::episode(std::uint64_t seed, std::uint8_t campaign,
                                           std::uint32_t steps) {
  const syncarm_msg_TelecommandAck a =
      m_ground->command(static_cast<std::uint8_t>(io::TcKind::kMode), 1);
  if (a.accepted != 1) throw std::runtime_error("SYNC refused: " + std::string(a.reason));
  m_ground->startEpisode(seed, campaign, steps);
  return m_ground->waitEpisode({}, {}, 1800.0);
}

int SoakRig::stop() {
  if (m_stopped) return m_fswStatus;
  m_stopped = true;
  m_ground->shutdown();
  m_fswStatus = m_fsw->wait(20.0);
  for (ground::Child* c : {m_sim.get(), m_bridge.get()})
    if (c != nullptr) (void)c->wait(20.0);
  return m_fswStatus;
}

SoakRig::~SoakRig() {
  try {
    (void)stop();
  } catch (const std::exception&) {
    // the processes are killed with their Child objects
  }
}

}  // namespace syncarm::test
