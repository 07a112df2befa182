// syncarm-sil: the SIL mission launcher (issue 7), reached as `toolchain/syncarm sil`.
//   syncarm sil --seed S --campaign C [--image IMAGE] [--guidance dls|policy]
//               [--out DIR] [--domain D] [--trust KEY.pub] [--steps N] [--no-reference]
//               [--free-run] [--joint-bus can|dds] [--can-transport udp|socketcan] [--can-if IF]
//               [--run-id R] [--source S]
//               [--fsw-arch x86_64|aarch64] [--fsw-bin PATH] [--stale-timeout-ms MS]
//               [--view [--view-port P]]   (the read-only live page: toolchain/view/live.py)
//   syncarm upload IMAGE [--domain D] [--run-id R] [--source S]
// `sil` writes a loopback-only Cyclone config, starts syncarm-fsw,
// syncarm-sim and (joint bus over CAN, the default) syncarm-bridge on a private domain, uploads the image (if any), commands
// SYNC, runs one episode in lockstep with a progress bar, prints the success
// table (beside the in-process reference runner's result for the same seed),
// writes the telemetry CSV and its hash, OUT/result.json and the replay
// (OUT/replay.csv from syncarm-sim, OUT/replay.json here), then shuts
// the processes down. --fsw-arch aarch64: the flight binary
// (build/aarch64/bin/syncarm-fsw) under qemu-user, sim and bridge native
// (fsw_launch.hpp).
// Ground tool: exceptions are caught here and turned into a message + exit 1.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/io/telecommand.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "fsw/nn/key_file.hpp"
#include "sim/mc/campaign.hpp"
#include "sim/mc/policy_law.hpp"
#include "sim/mc/replay_file.hpp"
#include "toolchain/cli/image/image_writer.hpp"
#include "toolchain/cli/sil/child.hpp"
#include "toolchain/cli/sil/fsw_launch.hpp"
#include "toolchain/cli/sil/ground.hpp"
#include "toolchain/cli/sil/joint_path.hpp"
#include "toolchain/cli/sil/loopback_config.hpp"
#include "toolchain/cli/sil/report.hpp"
#include "toolchain/cli/sil/result_file.hpp"
#include "toolchain/cli/sil/sil_options.hpp"
#include "toolchain/cli/sil/verdict.hpp"

namespace {

using namespace syncarm;
using tools::Options;
namespace fs = std::filesystem;


/// The FSW's stale timeout under qemu-user (as the TCG guest's tests/sil/vcan/
/// guest_sil.sh): an emulated FSW's slow pass is not a silent sim. Only the
/// launcher's choice for this run; the flight default (250 ms) is unchanged.
constexpr std::uint32_t kEmulatedStaleMs = 5000;
/// How long the launcher waits for the first PING ack: qemu-user starts slowly.
constexpr double kNativeStartS = 20.0, kEmulatedStartS = 120.0;

fs::path binDir() {
  return fs::read_symlink("/proc/self/exe").parent_path();
}

/// --view: the live page's server (toolchain/view/live.py with bin/syncarm-tap, read-only
/// on this run's domain and run id), started before the FSW so that it sees the first
/// frame; log OUT/live.log. Throws when it does not come up within 10 s.
void startLiveView(const Options& o, const std::string& out, std::optional<ground::Child>& live) {
  if (!o.view) return;
  live.emplace("/usr/bin/python3",
               std::vector<std::string>{SYNCARM_SOURCE_DIR "/toolchain/view/live.py", "--domain",
                                        std::to_string(o.domain), "--run-id",
                                        std::to_string(o.runId), "--port",
                                        std::to_string(o.viewPort), "--tap",
                                        (binDir() / "syncarm-tap").string(), "--scenario",
                                        o.config},
               out + "/live.log");
  ground::waitForLine(out + "/live.log", "serving http://", *live, 10.0);
  std::fprintf(stderr, "syncarm sil: live page (read-only) on http://127.0.0.1:%u/ (log %s/live.log)\n",
               o.viewPort, out.c_str());
}

/// Stops the live page's server (SIGTERM: it stops its tap and exits 0).
void stopLiveView(std::optional<ground::Child>& live) {
  if (!live) return;
  (void)::kill(live->pid(), SIGTERM);
  (void)live->wait(5.0);  // the destructor kills it if it did not exit
}

/// The in-process reference runner's result for the same seed and guidance.
sim::EpisodeResult reference(const Options& o, sim::Campaign campaign) {
  const sim::ScenarioConfig cfg = sim::loadScenarioConfig(o.config);
  model::RobotModel robot;
  if (!model::loadUrdfFile(cfg.urdfPath.c_str(), robot).ok())
    throw std::runtime_error("URDF load failed");
  sim::EpisodeConfig ec = sim::makeEpisodeConfig(cfg, robot, campaign);
  // Over CAN the SIL equals the quantized reference to the bit (tests/sil/can).
  if (o.joints.can) ec.jointPath = tools::canJointQuantization();
  if (o.steps > 0) ec.stepsPerEpisode = static_cast<int>(o.steps);
  std::unique_ptr<gnc::GuidanceLaw> g;
  if (o.guidance == "policy") {
    nn::TrustedKeys keys;
    keys.keys[0] = image::readPublicKey(o.trust);
    keys.count = 1;
    g = sim::guardLaw(sim::makePolicyLaw(sim::loadPolicy(o.image, &keys)), ec);
  } else {
    auto d = std::make_unique<gnc::DlsGuidance>();
    gnc::DlsParams p;
    p.rateLimit = ec.limits.jointRateCmd;
    if (d->configure(ec.model, p) != gnc::Status::kOk) throw std::runtime_error("DLS configure");
    g = std::move(d);
  }
  sim::EpisodeRunner runner(ec);
  return runner.run(sim::sampleEpisode(cfg, campaign, o.seed, 0), *g);
}

/// Parses the campaign and fills the default that follows from the other
/// options (policy guidance with --image, else DLS).
sim::Campaign resolveOptions(Options& o) {
  sim::Campaign campaign;
  if (!sim::parseCampaign(o.campaign, campaign))
    throw std::runtime_error("unknown campaign " + o.campaign);
  if (o.guidance.empty()) o.guidance = o.image.empty() ? "dls" : "policy";
  if (o.guidance == "policy" && o.image.empty())
    throw std::runtime_error("--guidance policy needs --image");
  return campaign;
}

/// Readies the output folder: a loopback-only Cyclone config, the domain
/// (picked from the pid when not given; `syncarm upload` reads it back) and
/// no stale files of an earlier run. Returns the folder's absolute path.
std::string prepareOut(Options& o) {
  fs::create_directories(o.out);
  const std::string out = fs::absolute(o.out).string();
  if (o.domain == 0) o.domain = 1 + static_cast<std::uint32_t>(getpid()) % 232;
  ground::useLoopbackConfig(out + "/cyclonedds.xml");
  std::ofstream(out + "/domain") << o.domain << "\n";
  fs::remove(out + "/policy.img");
  fs::remove(out + "/bridge.log");  // a DDS run has no bridge: no stale log
  fs::remove(out + "/replay.csv");
  fs::remove(out + "/replay.json");
  fs::remove(out + "/timeline.csv");
  return out;
}

/// syncarm-fsw's command line: (qemu's prefix,) domain, guidance, trusted
/// key, image store, flight configuration (the scenario's), joint bus and,
/// when chosen, the stale timeout.
std::vector<std::string> fswArgs(const Options& o, const tools::FswLaunch& fsw,
                                 const std::string& out) {
  std::vector<std::string> args = fsw.prefix;
  args.insert(args.end(), {"--domain", std::to_string(o.domain), "--run-id",
                                   std::to_string(o.runId), "--guidance", o.guidance,
                                   "--trust", o.trust, "--store", out + "/policy.img",
                                   "--flight-config",
                                   sim::loadScenarioConfig(o.config).flightConfigPath});
  for (const std::string& a : ground::fswJointArgs(o.joints, o.domain)) args.push_back(a);
  const std::uint32_t stale = o.staleMs != 0 ? o.staleMs : fsw.emulated ? kEmulatedStaleMs : 0;
  if (stale != 0) args.insert(args.end(), {"--stale-timeout-ms", std::to_string(stale)});
  if (o.spinUs != 0) args.insert(args.end(), {"--io-spin-us", std::to_string(o.spinUs)});
  if (o.cpu >= 0) args.insert(args.end(), {"--cpu", std::to_string(o.cpu)});
  return args;
}

/// Uploads --image (if any) before the episode; throws when the FSW rejects it.
void uploadImage(ground::Ground& g, const Options& o) {
  if (o.image.empty()) return;
  const syncarm_msg_TelecommandAck a = g.upload(image::readFile(o.image));
  std::fprintf(stderr, "syncarm sil: upload %s: %s (active version %u; a committed image swaps in at the next guidance boundary)\n", o.image.c_str(),
               a.reason, a.image_version);
  if (!a.accepted) throw std::runtime_error("policy image rejected: " + std::string(a.reason));
}

/// Commands SYNC and runs one episode under the progress bar; returns its final status.
syncarm_msg_EpisodeStatus runEpisode(ground::Ground& g, const Options& o, sim::Campaign campaign) {
  const syncarm_msg_TelecommandAck m = g.command(static_cast<std::uint8_t>(io::TcKind::kMode), 1);
  if (!m.accepted) throw std::runtime_error("SYNC refused: " + std::string(m.reason));
  const auto t0 = std::chrono::steady_clock::now();
  g.startEpisode(o.seed, static_cast<std::uint8_t>(campaign), o.steps, !o.freeRun);
  const syncarm_msg_EpisodeStatus r = g.waitEpisode([&](const syncarm_msg_EpisodeStatus& s) {
    tools::progressBar(
        s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
  std::fprintf(stderr, "\n");
  return r;
}

/// The telemetry CSV, the success table beside the in-process reference
/// (unless --no-reference) and the plots.
void report(const ground::Ground& g, const syncarm_msg_EpisodeStatus& r, const Options& o,
            const tools::FswLaunch& fsw, sim::Campaign campaign, const std::string& out) {
  const std::uint64_t tmHash = tools::writeTelemetryCsv(out + "/telemetry.csv", g.telemetry());
  std::optional<sim::EpisodeResult> ref;
  if (o.reference) ref = reference(o, campaign);
  const std::string label =
      "SIL, joints " +
      (o.joints.can ? std::string(o.joints.udp ? "CAN/UDP" : "vcan") : std::string("DDS")) +
      (fsw.emulated ? ", FSW " + fsw.arch : std::string());
  tools::printTable(stdout, r, g.telemetry(), tmHash, ref ? &*ref : nullptr, label, o.joints.can);
  std::fflush(stdout);
  const tools::RunInfo info{fsw.arch, fsw.emulated, fsw.commandLine(), ground::describe(o.joints),
                            o.seed, o.campaign, o.guidance};
  tools::writeResultJson(out + "/result.json", info, r, tmHash, g.telemetry().size(),
                         ref ? &*ref : nullptr);
  tools::plot(out);
}

/// OUT/replay.json beside the sim's OUT/replay.csv: the scenario is episode 0
/// of --seed (as the sim draws it), success and first entry the sim's result.
void writeReplayInfo(const Options& o, sim::Campaign campaign, const syncarm_msg_EpisodeStatus& r,
                     const std::string& out) {
  const sim::ScenarioConfig cfg = sim::loadScenarioConfig(o.config);
  const sim::ScenarioSample s = sim::sampleEpisode(cfg, campaign, o.seed, 0);
  const sim::ReplayEpisode e{0, s.seed, s.graspPointT, r.first_entry, r.success != 0};
  sim::writeReplayJson(out + "/replay.json", cfg, o.config, {&e, 1});
}

int runSil(Options o) {
  const sim::Campaign campaign = resolveOptions(o);
  const tools::FswLaunch fswRun =
      tools::resolveFsw(o.fswArch, o.fswBin, binDir().string(), SYNCARM_SOURCE_DIR);
  const std::string out = prepareOut(o);
  if (o.freeRun && o.joints.can)
    throw std::runtime_error("--free-run needs --joint-bus dds (the CAN path is lockstep)");
  std::fprintf(stderr,
               "syncarm sil: domain %u (loopback only), seed %llu, campaign %s, guidance %s, "
               "joint bus %s, %s\nsyncarm sil: FSW %s%s: %s\n",
               o.domain, static_cast<unsigned long long>(o.seed), o.campaign.c_str(),
               o.guidance.c_str(), ground::describe(o.joints).c_str(),
               o.cpu >= 0 ? ("all on CPU " + std::to_string(o.cpu)).c_str() : "not pinned",
               fswRun.arch.c_str(), fswRun.emulated ? " (qemu-user)" : "",
               fswRun.commandLine().c_str());
  {  // Key custody (docs/key-custody.md): name the trusted key, warn on a committed test key.
    const std::array<std::uint8_t, nn::kPublicKeySize> k = image::readPublicKey(o.trust);
    const nn::CommittedTestKey* t = nn::findCommittedTestKey(k);
    std::fprintf(stderr, "syncarm sil: the FSW trusts key %s (%s)\n", nn::keyIdHex(k).data(),
                 o.trust.c_str());
    if (t != nullptr)
      std::fprintf(stderr, "syncarm sil: WARNING: %s is the committed TEST key: its secret key is "
                   "public, anyone can sign an image it accepts; never for flight "
                   "(docs/key-custody.md)\n", t->name);
  }
  std::optional<ground::Child> live;
  startLiveView(o, out, live);
  // The children are killed and reaped when they go out of scope: bridge, sim, then FSW.
  ground::Child fsw(fswRun.exe, fswArgs(o, fswRun, out), out + "/fsw.log");
  ground::Child simp((binDir() / "syncarm-sim").string(),
                     {"--domain", std::to_string(o.domain), "--run-id", std::to_string(o.runId),
                      "--config", o.config, "--replay", out + "/replay.csv", "--timeline",
                      out + "/timeline.csv", "--spin-us", std::to_string(o.spinUs), "--cpu",
                      std::to_string(o.cpu)},
                     out + "/sim.log");
  std::optional<ground::Child> bridge;
  if (o.joints.can) {
    std::vector<std::string> b = ground::bridgeArgs(o.joints, o.domain);
    b.insert(b.end(), {"--run-id", std::to_string(o.runId), "--config", o.config, "--spin-us",
                       std::to_string(o.spinUs), "--cpu", std::to_string(o.cpu)});
    bridge.emplace((binDir() / "syncarm-bridge").string(), b, out + "/bridge.log");
    ground::waitForLine(out + "/bridge.log", "syncarm-bridge: up", *bridge);
  }
  ground::Ground g(o.domain, o.runId, o.source);
  std::fprintf(stderr, "syncarm sil: run id %u, telecommand source %u\n", o.runId, g.source());
  g.waitFsw(fswRun.emulated ? kEmulatedStartS : kNativeStartS);
  uploadImage(g, o);
  const syncarm_msg_EpisodeStatus r = runEpisode(g, o, campaign);
  g.shutdown();
  report(g, r, o, fswRun, campaign, out);
  writeReplayInfo(o, campaign, r, out);
  (void)fsw.wait(5.0);
  (void)simp.wait(5.0);
  if (bridge) (void)bridge->wait(5.0);
  stopLiveView(live);
  return r.state == 2 ? 0 : 1;
}

int runUpload(const std::string& imagePath, std::uint32_t domain, std::uint32_t runId,
              std::uint32_t source, const std::string& out) {
  if (domain == 0) {
    std::ifstream in(out + "/domain");
    if (!(in >> domain))
      throw std::runtime_error("no --domain and no " + out + "/domain (is `syncarm sil` running?)");
  }
  ground::useLoopbackConfig(fs::absolute(out).string() + "/cyclonedds.xml");
  ground::Ground g(domain, runId, source);
  g.waitFsw(10.0);
  const syncarm_msg_TelecommandAck a = g.upload(image::readFile(imagePath));
  std::printf(
      "upload %s to domain %u: %s, status %u (%s), table status %u, active image version %u\n",
      imagePath.c_str(), domain, a.accepted ? "ACCEPTED" : "REJECTED", a.status, a.reason,
      a.table_status, a.image_version);
  return a.accepted ? 0 : 1;
}

/// --run-id and --source (docs/icd/dds.md § Several ground clients), both
/// uint32: CLI11 refuses a negative or too large value, and a source of 0.
void addRunIdAndSource(CLI::App& app, std::uint32_t& runId, std::uint32_t& source) {
  app.add_option("--run-id", runId, "run id 0..4294967295, the key of every topic (the FSW's, "
                                    "the sim's and the bridge's)")
      ->check(CLI::Range(0u, 0xFFFFFFFFu))
      ->capture_default_str();
  app.add_option("--source", source,
                 "telecommand source id 1..4294967295 (default: pid * 256 + 1, distinct for "
                 "two launchers)")
      ->check(CLI::Range(1u, 0xFFFFFFFFu));
}


}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc > 1 && std::string(argv[1]) == "upload") {
      CLI::App app{"syncarm upload: send a signed policy image to a running syncarm-fsw"};
      std::string imagePath, out = "out/sil";
      std::uint32_t domain = 0, runId = 1, source = 0;
      app.add_option("image", imagePath, "policy image")->required();
      app.add_option("--domain", domain, "DDS domain of the running SIL (default: OUT/domain)")
          ->check(CLI::Range(1, 232));
      addRunIdAndSource(app, runId, source);
      app.add_option("--out", out, "the SIL's output folder")->capture_default_str();
      CLI11_PARSE(app, argc - 1, argv + 1);
      return runUpload(imagePath, domain, runId, source, out);
    }
    CLI::App app{"syncarm sil: one SIL episode (syncarm-sim + syncarm-fsw + syncarm-bridge)"};
    Options o;
    app.add_option("--seed", o.seed, "scenario seed (episode 0 of syncarm mc --seed S)")
        ->capture_default_str();
    app.add_option("--campaign", o.campaign, "nominal|spin-error|large-target|mismatch|nav-noise")
        ->capture_default_str();
    app.add_option("--image", o.image, "signed policy image to upload before the episode");
    app.add_option("--guidance", o.guidance,
                   "dls or policy (default: policy with --image, else dls)");
    app.add_option("--out", o.out, "output folder")->capture_default_str();
    app.add_option("--domain", o.domain, "DDS domain 1..232 (default: from the pid)")
        ->check(CLI::Range(1, 232));
    app.add_option("--trust", o.trust, "public key the FSW trusts")->capture_default_str();
    app.add_option("--config", o.config, "scenario file")->capture_default_str();
    app.add_option("--steps", o.steps, "agent steps (default: one whole episode of the campaign)");
    app.add_flag("!--no-reference", o.reference, "skip the in-process reference run");
    app.add_flag("--free-run", o.freeRun,
                 "free-running real time (sim ticks every 10 ms, commands held)");
    std::string jointBus = "can", transport = "udp";
    app.add_option("--joint-bus", jointBus, "joint path: can (through syncarm-bridge) or dds")
        ->check(CLI::IsMember({"can", "dds"}))
        ->capture_default_str();
    app.add_option("--can-transport", transport,
                   "udp (CAN-over-UDP on loopback) or socketcan (needs --can-if)")
        ->check(CLI::IsMember({"udp", "socketcan"}))
        ->capture_default_str();
    app.add_option("--can-if", o.joints.canIf, "SocketCAN interface")->capture_default_str();
    addRunIdAndSource(app, o.runId, o.source);
    addFswOptions(app, o);
    app.add_flag("--view", o.view,
                 "serve the read-only live page during the episode (toolchain/view/live.py)");
    app.add_option("--view-port", o.viewPort, "the live page's HTTP port")
        ->check(CLI::Range(1, 65535))
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    o.joints.can = jointBus == "can";
    o.joints.udp = transport == "udp";
    return runSil(o);
  } catch (const tools::MissingTool& e) {
    std::fprintf(stderr, "\nsyncarm sil: %s\n", e.what());
    return tools::kMissingToolExit;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nsyncarm sil: %s\n", e.what());
    return 1;
  }
}
