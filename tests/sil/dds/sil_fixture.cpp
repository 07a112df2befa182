#include "tests/sil/dds/sil_fixture.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fsw/canopen/codec.hpp"
#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "fsw/nn/mlp.hpp"
#include "sim/mc/campaign.hpp"
#include "sim/mc/policy_guidance.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace syncarm::test {
namespace fs = std::filesystem;

std::string currentTestName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

namespace {

/// A copy of the flight table in `dir` with guidance deadline `d` (and the
/// URDF path made absolute); returns its path.
std::string flightTableWithDeadline(const std::string& dir, std::uint32_t d) {
  std::ifstream in(SYNCARM_SOURCE_DIR "/fsw/config/flight.cfg");
  const std::string path = dir + "/flight.cfg";
  std::ofstream out(path);
  bool replaced = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("guidance_deadline_ticks", 0) == 0) {
      line = "guidance_deadline_ticks " + std::to_string(d);
      replaced = true;
    } else if (line.rfind("urdf ", 0) == 0) {
      line = "urdf " SYNCARM_SOURCE_DIR "/fsw/config/" + line.substr(5);
    }
    out << line << "\n";
  }
  EXPECT_TRUE(replaced) << "fsw/config/flight.cfg has no guidance_deadline_ticks line";
  return path;
}

}  // namespace

SilPair::SilPair(const std::string& guidance, const std::string& tag,
                 const ground::JointPath& joints, int staleTimeoutMs,
                 std::uint32_t guidanceDeadline) {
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
  const std::string bin = SYNCARM_BIN_DIR;
  std::vector<std::string> fswArgs = {"--domain", d, "--run-id", run, "--guidance", guidance, "--trust",
                                      SYNCARM_SOURCE_DIR "/tests/data/keys/policy_test.pub",
                                      "--store", m_out + "/policy.img", "--flight-config",
                                      flightTableWithDeadline(m_out, guidanceDeadline)};
  for (const std::string& a : ground::fswJointArgs(joints, m_domain)) fswArgs.push_back(a);
  // SYNCARM_SIL_STALE_MS overrides the test's choice (the emulated vcan guest).
  const char* envMs = std::getenv("SYNCARM_SIL_STALE_MS");
  fswArgs.insert(fswArgs.end(), {"--stale-timeout-ms", envMs != nullptr
                                                           ? std::string(envMs)
                                                           : std::to_string(staleTimeoutMs)});
  m_fsw = std::make_unique<ground::Child>(bin + "/syncarm-fsw", fswArgs, m_out + "/fsw.log");
  m_sim = std::make_unique<ground::Child>(
      bin + "/syncarm-sim", std::vector<std::string>{"--domain", d, "--run-id", run},
      m_out + "/sim.log");
  if (joints.can) {
    std::vector<std::string> bridgeArgs = ground::bridgeArgs(joints, m_domain);
    bridgeArgs.insert(bridgeArgs.end(), {"--run-id", run});
    m_bridge = std::make_unique<ground::Child>(bin + "/syncarm-bridge", bridgeArgs,
                                               m_out + "/bridge.log");
    ground::waitForLine(m_out + "/bridge.log", "syncarm-bridge: up", *m_bridge);
  }
  m_ground = std::make_unique<ground::Ground>(m_domain, m_slot->runId());
  m_ground->waitFsw();
}

void SilPair::stop() {
  if (m_stopped) return;
  m_stopped = true;
  m_ground->shutdown();
  for (ground::Child* c : {m_fsw.get(), m_sim.get(), m_bridge.get()})
    if (c != nullptr) (void)c->wait(20.0);  // sanitizer builds shut down slowly
  // A sanitizer report in a child (ASan, UBSan, TSan print to its stderr,
  // which is its log) fails the test, whatever the episode's outcome.
  for (const char* log : {"/fsw.log", "/sim.log", "/bridge.log"}) {
    std::ifstream in(m_out + log);
    for (std::string line; std::getline(in, line);) {
      const bool report = line.find("Sanitizer") != std::string::npos ||
                          line.find("runtime error:") != std::string::npos;
      EXPECT_FALSE(report) << m_out << log << ": " << line;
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
    g = std::make_unique<sim::PolicyGuidance>(sim::loadPolicy(p.string(), &keys));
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

namespace {
double roundTrip(double v, double countsPerUnit) {
  std::int32_t c = 0;
  (void)canopen::toCounts(v, countsPerUnit, c);  // saturation: as the drives do
  return canopen::fromCounts(c, countsPerUnit);
}
}  // namespace

sim::JointPathModel canJointQuantization() {
  namespace co = canopen;
  sim::JointPathModel m;
  m.measure = [](double& q, double& qdot) {
    q = roundTrip(q, co::kPositionCountsPerRad);
    qdot = roundTrip(qdot, co::kVelocityCountsPerRadPerSec);
  };
  m.actuate = [](double tau) { return roundTrip(tau, co::kTorqueCountsPerNm); };
  return m;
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
