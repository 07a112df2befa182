// syncarm-lockstep: one SIL motion-synchronization episode in lockstep
// through the executive (control, guidance, plant), with progress and a final
// table; --check also runs the reference runner (sim/mc, the same timing
// rule) and compares the trajectory hashes. The policy image is accepted
// only as flight accepts it: CRC and Ed25519 signature by a trusted key.
//
//   syncarm-lockstep [--seed S] [--episode I] [--campaign C]
//                       [--threading single|per-group] [--steps N] [--config F] [--check]
//                       [--guidance dls|policy --image POLICY.img --trust KEY.pub]
//
// Ground-side entry point: exceptions from the config loaders are caught here.
// Exit: 0 ok (and hashes equal with --check), 1 failure, 2 bad arguments.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "fsw/config/flight_keys.hpp"
#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"
#include "sim/mc/policy_law.hpp"
#include "toolchain/cli/lockstep/lockstep_run.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace {

using namespace syncarm;

struct Options {
  std::uint64_t seed = 1;
  int episode = 0;
  std::string campaign = "nominal";
  exec::Threading threading = exec::Threading::kPerGroup;
  int steps = static_cast<int>(config::kEpisodeSteps);  ///< one SPEC §4 episode (1400)
  std::string config = SYNCARM_SOURCE_DIR "/sim/models/scenario.json";
  bool check = false;
  std::string guidance = "dls";
  std::string image;  ///< policy image (--guidance policy), verified with the key
  std::string trust;  ///< public key file the image must be signed by
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool v = i + 1 < argc;
    if (a == "--seed" && v) {
      o.seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--episode" && v) {
      o.episode = std::atoi(argv[++i]);
    } else if (a == "--campaign" && v) {
      o.campaign = argv[++i];
    } else if (a == "--steps" && v) {
      o.steps = std::atoi(argv[++i]);
    } else if (a == "--config" && v) {
      o.config = argv[++i];
    } else if (a == "--check") {
      o.check = true;
    } else if (a == "--guidance" && v) {
      o.guidance = argv[++i];
    } else if (a == "--image" && v) {
      o.image = argv[++i];
    } else if (a == "--trust" && v) {
      o.trust = argv[++i];
    } else if (a == "--threading" && v) {
      const std::string t = argv[++i];
      if (t == "single") {
        o.threading = exec::Threading::kSingle;
      } else if (t == "per-group") {
        o.threading = exec::Threading::kPerGroup;
      } else {
        return false;
      }
    } else {
      return false;
    }
  }
  return o.steps > 0 &&
         (o.guidance == "dls" || (o.guidance == "policy" && !o.image.empty() && !o.trust.empty()));
}

/// The selected guidance law: the network `net` (loaded once by the caller), or
/// the DLS baseline when `net` is null. Null when DLS refuses the model.
std::unique_ptr<gnc::GuidanceLaw> makeLaw(const std::shared_ptr<const nn::MlpModel>& net,
                                          const sim::EpisodeConfig& ec) {
  if (net) return sim::guardLaw(sim::makePolicyLaw(net), ec);  // the flight table's rta_enabled
  auto g = std::make_unique<gnc::DlsGuidance>();
  gnc::DlsParams p;
  p.rateLimit = ec.limits.jointRateCmd;
  if (g->configure(ec.model, p) != gnc::Status::kOk) return nullptr;
  return g;
}

/// The final table (markdown) of a lockstep run.
void printTable(const Options& o, const sim::EpisodeConfig& ec, const lockstep::LockstepResult& r) {
  std::printf("| quantity | value |\n| --- | --- |\n");
  std::printf("| campaign / seed / episode | %s / %llu / %d |\n", o.campaign.c_str(),
              static_cast<unsigned long long>(o.seed), o.episode);
  std::printf("| guidance / LET deadline D | %s / %d ticks |\n", o.guidance.c_str(),
              ec.guidanceDeadline);
  std::printf("| threading | %s |\n",
              o.threading == exec::Threading::kSingle ? "single" : "per-group");
  std::printf("| agent steps / ticks | %d / %llu |\n", r.steps,
              static_cast<unsigned long long>(r.ticks));
  std::printf("| success (>= 30 s inside) | %s |\n", r.success.success ? "yes" : "no");
  std::printf("| first entry / longest inside | %.1f s / %.1f s |\n", r.success.firstEntryTime,
              r.success.longestInside);
  std::printf("| final r_ax / r_tx / theta | %.2e m / %.2e m / %.2e deg |\n", r.success.final.rAx,
              r.success.final.rTx, r.success.final.theta * 180.0 / 3.141592653589793);
  std::printf("| min sigma / singular stop | %.3f / %s |\n", r.minSigma,
              r.terminatedSingular ? "yes" : "no");
  std::printf("| final mode | %s |\n", exec::toString(r.finalMode));
  std::printf("| trajectory hash | %016llx |\n", static_cast<unsigned long long>(r.hash));
}

int run(const Options& o) {
  sim::Campaign campaign;
  if (!sim::parseCampaign(o.campaign, campaign)) {
    std::fprintf(stderr, "syncarm-lockstep: unknown campaign '%s'\n", o.campaign.c_str());
    return 2;
  }
  const sim::ScenarioConfig cfg = sim::loadScenarioConfig(o.config);
  model::RobotModel robot;
  const model::LoadResult lr = model::loadUrdfFile(cfg.urdfPath.c_str(), robot);
  if (!lr.ok()) {
    std::fprintf(stderr, "syncarm-lockstep: %s: %s\n", cfg.urdfPath.c_str(), lr.message.data());
    return 1;
  }
  const sim::EpisodeConfig ec = sim::makeEpisodeConfig(cfg, robot, campaign);
  const sim::ScenarioSample sample = sim::sampleEpisode(cfg, campaign, o.seed, o.episode);
  nn::TrustedKeys keys;
  if (o.guidance == "policy") keys.keys[keys.count++] = image::readPublicKey(o.trust);
  const std::shared_ptr<const nn::MlpModel> net =
      o.guidance == "policy" ? sim::loadPolicy(o.image, &keys) : nullptr;
  auto law = makeLaw(net, ec);
  auto refLaw = o.check ? makeLaw(net, ec) : nullptr;
  if (!law || (o.check && !refLaw)) {
    std::fprintf(stderr, "syncarm-lockstep: DLS guidance refused the model\n");
    return 1;
  }
  auto run = std::make_unique<lockstep::LockstepRun>(ec, *law);
  if (run->configure(o.threading) != exec::Status::kOk ||
      run->start(sample) != exec::Status::kOk) {
    std::fprintf(stderr, "syncarm-lockstep: executive failed to configure/start\n");
    return 1;
  }
  for (int done = 0; done < o.steps; done += 100) {
    run->runSteps(std::min(100, o.steps - done));
    std::fprintf(stderr, "\r[fsw] t = %6.1f s  mode %s",
                 run->executive().ticks() * exec::kMinorFrameS,
                 exec::toString(run->executive().mode()));
  }
  const lockstep::LockstepResult r = run->finish();
  std::fprintf(stderr, "\n");
  printTable(o, ec, r);
  if (!o.check) return 0;
  sim::EpisodeConfig refConfig = ec;
  refConfig.stepsPerEpisode = std::min(ec.stepsPerEpisode, o.steps);
  sim::EpisodeRunner runner(refConfig);
  const sim::EpisodeResult ref = runner.run(sample, *refLaw);
  const bool same = ref.hash == r.hash && ref.steps == r.steps;
  std::printf("| reference runner (D = %d) hash | %016llx (%s) |\n", ec.guidanceDeadline,
              static_cast<unsigned long long>(ref.hash), same ? "equal" : "DIFFERENT");
  return same ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: syncarm-lockstep [--seed S] [--episode I] [--campaign C] "
                 "[--threading single|per-group] [--steps N] [--config F] [--check] "
                 "[--guidance dls|policy --image F --trust KEY.pub]\n");
    return 2;
  }
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm-lockstep: %s\n", e.what());
    return 1;
  }
}
