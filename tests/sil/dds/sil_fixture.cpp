#include "tests/sil/dds/sil_fixture.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "fsw/nn/mlp.hpp"
#include "sim/mc/campaign.hpp"
#include "sim/mc/policy_law.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"
#include "toolchain/cli/sil/loopback_config.hpp"
#include "toolchain/cli/sil/telemetry_hash.hpp"
#include "toolchain/cli/sil/verdict.hpp"
#include "tests/support/test_names.hpp"

namespace syncarm::test {
namespace fs = std::filesystem;

std::string currentTestName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

namespace {

/// A copy of the flight table in `dir` with guidance deadline `d`,
/// rta_enabled `rta` (and the URDF path made absolute); returns its path.
std::string flightTableVariant(const std::string& dir, std::uint32_t d, bool rta) {
  std::ifstream in(SYNCARM_SOURCE_DIR "/fsw/config/flight.cfg");
  const std::string path = dir + "/flight.cfg";
  std::ofstream out(path);
  bool replaced = false, rtaReplaced = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("guidance_deadline_ticks", 0) == 0) {
      line = "guidance_deadline_ticks " + std::to_string(d);
      replaced = true;
    } else if (line.rfind("rta_enabled", 0) == 0) {
      line = std::string("rta_enabled ") + (rta ? "1" : "0");
      rtaReplaced = true;
    } else if (line.rfind("urdf ", 0) == 0) {
      line = "urdf " SYNCARM_SOURCE_DIR "/fsw/config/" + line.substr(5);
    }
    out << line << "\n";
  }
  EXPECT_TRUE(replaced) << "fsw/config/flight.cfg has no guidance_deadline_ticks line";
  EXPECT_TRUE(rtaReplaced) << "fsw/config/flight.cfg has no rta_enabled line";
  return path;
}

}  // namespace

SilPair::SilPair(const std::string& guidance, const std::string& tag,
                 const ground::JointPath& joints, int staleTimeoutMs,
                 std::uint32_t guidanceDeadline, bool rta) {
  const std::string name = currentTestName() + tag;
  m_slot = SilSlot::claim();
  m_domain = m_slot->domain();
  const std::string run = std::to_string(m_slot->runId());
  m_out = (fs::temp_directory_path() / ("syncarm-sil-" + name + "-" + std::to_string(getpid())))
              .string();
  fs::remove_all(m_out);
  fs::create_directories(m_out);
  ground::useLoopbackConfig(m_out + "/cyclonedds.xml");
  const std::string d = std::to_string(m_domain);
  std::vector<std::string> fswArgs = {
      "--domain",        d,
      "--run-id",        run,
      "--guidance",      guidance,
      "--trust",         SYNCARM_SOURCE_DIR "/tests/data/keys/policy_test.pub",
      "--store",         storePath(),
      "--flight-config", flightTableVariant(m_out, guidanceDeadline, rta)};
  for (const std::string& a : ground::fswJointArgs(joints, m_domain)) fswArgs.push_back(a);
  // SYNCARM_SIL_STALE_MS overrides the test's choice (the emulated vcan guest).
  const char* envMs = std::getenv("SYNCARM_SIL_STALE_MS");
  fswArgs.insert(fswArgs.end(), {"--stale-timeout-ms", envMs != nullptr
                                                           ? std::string(envMs)
                                                           : std::to_string(staleTimeoutMs)});
  m_args[0] = fswArgs;
  m_args[1] = {"--domain", d, "--run-id", run};
  spawn(Proc::kFsw);
  spawn(Proc::kSim);
  if (joints.can) {
    m_args[2] = ground::bridgeArgs(joints, m_domain);
    m_args[2].insert(m_args[2].end(), {"--run-id", run});
    spawn(Proc::kBridge);
  }
  m_ground = std::make_unique<ground::Ground>(m_domain, m_slot->runId());
  m_ground->waitFsw();
}

std::unique_ptr<ground::Child>& SilPair::child(Proc p) {
  return p == Proc::kFsw ? m_fsw : p == Proc::kSim ? m_sim : m_bridge;
}

void SilPair::spawn(Proc p) {
  static const char* const kNames[3] = {"fsw", "sim", "bridge"};
  const auto i = static_cast<std::size_t>(p);
  const std::string name = kNames[i];
  // The first start logs to <name>.log, a restart n to <name>.<n>.log.
  const int n = m_starts[i]++;
  const std::string log = m_out + "/" + name + (n == 0 ? "" : prefixed(".", std::to_string(n))) + ".log";
  child(p) = std::make_unique<ground::Child>(SYNCARM_BIN_DIR "/syncarm-" + name, m_args[i], log);
  if (p == Proc::kBridge) ground::waitForLine(log, "syncarm-bridge: up", *m_bridge);
}

void SilPair::kill(Proc p) {
  std::unique_ptr<ground::Child>& c = child(p);
  ASSERT_NE(c, nullptr);
  c->kill();
  ASSERT_GE(c->wait(10.0), 0) << "not reaped after SIGKILL";
  m_dead[static_cast<std::size_t>(p)] = true;
}

void SilPair::restart(Proc p) {
  std::unique_ptr<ground::Child>& c = child(p);
  ASSERT_NE(c, nullptr);
  if (!m_dead[static_cast<std::size_t>(p)]) kill(p);  // still running: a kill and a restart
  m_dead[static_cast<std::size_t>(p)] = false;
  spawn(p);
  if (p == Proc::kFsw) m_ground->waitFsw();
}

void SilPair::stop() {
  if (m_stopped) return;
  m_stopped = true;
  m_ground->shutdown();
  for (ground::Child* c : {m_fsw.get(), m_sim.get(), m_bridge.get()})
    if (c != nullptr) (void)c->wait(20.0);  // sanitizer builds shut down slowly
  // A sanitizer report in a child (ASan, UBSan, TSan print to its stderr,
  // which is its log) fails the test, whatever the episode's outcome.
  for (const fs::directory_entry& e : fs::directory_iterator(m_out)) {  // restarts' logs too
    if (e.path().extension() != ".log") continue;
    const std::string log = e.path().filename().string();
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      const bool report = line.find("Sanitizer") != std::string::npos ||
                          line.find("runtime error:") != std::string::npos;
      EXPECT_FALSE(report) << m_out << "/" << log << ": " << line;
      if (report) ::setenv("SYNCARM_KEEP_SIL", "1", 1);  // keep the logs to read
    }
  }
}

std::string SilPair::bridgeLog() const {
  std::ifstream in(m_out + "/bridge.log");
  return {(std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()};
}

SilPair::~SilPair() {
  stop();
  m_fsw.reset();
  m_sim.reset();
  m_bridge.reset();
  if (std::getenv("SYNCARM_KEEP_SIL") != nullptr) return;  // logs for a post-mortem
  std::error_code ec;
  fs::remove_all(m_out, ec);
}

void SilPair::start(std::uint64_t seed, sim::Campaign c, std::uint32_t steps) {
  const syncarm_msg_TelecommandAck a =
      m_ground->command(static_cast<std::uint8_t>(io::TcKind::kMode), 1);
  ASSERT_EQ(a.accepted, 1) << a.reason;
  m_ground->startEpisode(seed, static_cast<std::uint8_t>(c), steps);
}

syncarm_msg_EpisodeStatus SilPair::finish(
    const std::function<void(const syncarm_msg_EpisodeStatus&)>& onStatus) {
  return m_ground->waitEpisode(onStatus, {}, 900.0);
}

std::mt19937_64 restartRng(std::uint64_t salt) {
  const char* s = std::getenv("SYNCARM_RESTART_SEED");
  const std::uint64_t seed = s != nullptr ? std::strtoull(s, nullptr, 10) : 15;
  std::printf("restart seed %llu + %llu (SYNCARM_RESTART_SEED)\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(salt));
  ::testing::Test::RecordProperty("restart_seed", std::to_string(seed));
  return std::mt19937_64(seed + salt);
}

std::uint32_t staleTicksBetween(const syncarm_msg_Telemetry& start,
                                const syncarm_msg_Telemetry& to) {
  EXPECT_EQ(to.episode, start.episode) << "frames of two episodes";
  EXPECT_GE(to.exec_tick, start.exec_tick);
  EXPECT_GE(to.episode_tick, start.episode_tick);
  const std::uint64_t exec = to.exec_tick - start.exec_tick;
  const std::uint64_t fresh = to.episode_tick - start.episode_tick;
  EXPECT_GE(exec, fresh) << "more episode ticks than executive ticks";
  return static_cast<std::uint32_t>(exec - fresh);
}

KillPoint killInEpisode(SilPair& p, SilPair::Proc proc, std::mt19937_64& rng,
                        syncarm_msg_EpisodeStatus* end) {
  KillPoint k;
  k.after = 100 * std::uniform_int_distribution<std::uint32_t>(1, 30)(rng);
  k.delayMs = std::uniform_int_distribution<int>(0, 50)(rng);
  const syncarm_msg_EpisodeStatus s = p.ground().waitEpisode(
      [&](const syncarm_msg_EpisodeStatus& st) {
        if (k.seenTick == 0 && st.tick >= k.after) {
          k.seenTick = st.tick;
          std::this_thread::sleep_for(std::chrono::milliseconds(k.delayMs));
          p.kill(proc);
          k.killedAtS = nowS();
        }
      },
      [&] { return end != nullptr || k.seenTick == 0; }, 300.0);
  if (end != nullptr) *end = s;
  return k;
}

std::uint64_t SilPair::telemetryHash() const {
  std::uint64_t h = ground::kHashSeed;
  for (const syncarm_msg_Telemetry& t : m_ground->telemetry()) h = ground::hashTelemetry(h, t);
  return h;
}

sim::EpisodeResult referenceRun(std::uint64_t seed, sim::Campaign c, std::uint32_t steps,
                                const std::vector<std::uint8_t>& policyImage,
                                const sim::JointPathModel& joints, std::uint32_t guidanceDeadline) {
  const sim::ScenarioConfig cfg =
      sim::loadScenarioConfig(SYNCARM_SOURCE_DIR "/sim/models/scenario.json");
  model::RobotModel robot;
  EXPECT_TRUE(model::loadUrdfFile(cfg.urdfPath.c_str(), robot).ok());
  sim::EpisodeConfig ec =
      sim::makeEpisodeConfig(cfg, robot, c, exec::flightRateGroups(guidanceDeadline));
  if (steps > 0) ec.stepsPerEpisode = static_cast<int>(steps);
  ec.jointPath = joints;
  std::unique_ptr<gnc::GuidanceLaw> g;
  if (!policyImage.empty()) {
    const fs::path p =
        fs::temp_directory_path() / ("syncarm-ref-" + std::to_string(getpid()) + ".img");
    image::writeFile(p, policyImage);
    const nn::TrustedKeys keys = trustedKeys();
    g = sim::makePolicyLaw(sim::loadPolicy(p.string(), &keys));
    fs::remove(p);
  } else {
    auto d = std::make_unique<gnc::DlsGuidance>();
    gnc::DlsParams prm;
    prm.rateLimit = ec.limits.jointRateCmd;
    EXPECT_EQ(d->configure(ec.model, prm), gnc::Status::kOk);
    g = std::move(d);
  }
  sim::EpisodeRunner runner(ec);
  return runner.run(sim::sampleEpisode(cfg, c, seed, 0), *g);
}

void expectStatusEqualsReference(const syncarm_msg_EpisodeStatus& s, const sim::EpisodeResult& r) {
  const auto diff = tools::compareWithReference(s, r);  // the launcher's verdict agrees
  EXPECT_TRUE(diff.empty()) << tools::verdictText(diff, false);
  EXPECT_EQ(s.hash, r.hash);
  EXPECT_EQ(static_cast<int>(s.steps), r.steps);
  EXPECT_EQ(s.success != 0, r.success.success);
  EXPECT_EQ(s.entered != 0, r.success.entered);
  EXPECT_EQ(s.first_entry, r.success.firstEntryTime);
  EXPECT_EQ(s.longest_inside, r.success.longestInside);
  EXPECT_EQ(s.total_inside, r.success.totalInside);
  EXPECT_EQ(s.reward_sum, r.rewardSum);
  EXPECT_EQ(s.min_sigma, r.minSigma);
  EXPECT_EQ(s.final_r_ax, r.success.final.rAx);
  EXPECT_EQ(s.final_r_tx, r.success.final.rTx);
  EXPECT_EQ(s.final_theta, r.success.final.theta);
  EXPECT_EQ(s.singular != 0, r.terminatedSingular);
}

sim::JointPathModel canJointQuantization() {
  return tools::canJointQuantization();  // the launcher's, defined once
}

image::PolicySpec gentleSpec(std::uint32_t version) {
  image::PolicySpec spec = defaultSpec(17 + version, version);
  const std::size_t last = 14 * 300 + 14;  // the output layer's W and b (the last parameters)
  for (std::size_t i = spec.params.size() - last; i < spec.params.size(); ++i)
    spec.params[i] *= 0.05f;
  return spec;
}

std::vector<std::uint8_t> gentlePolicy(std::uint32_t version) {
  return signedImage(gentleSpec(version));
}

}  // namespace syncarm::test
