// syncarm-mc: Monte Carlo campaigns of the in-process closed loop (issue 3).
//   syncarm mc --guidance dls|policy --campaign C --episodes N --seed S
//              --jobs J --out DIR [--series K] [--series-stride M] [--config F]
//              [--image POLICY.img [--public KEY.pub]]   (for --guidance policy)
// Ground tool: exceptions are caught here and turned into a message + exit 1.

#include <sodium.h>
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <thread>

#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"
#include "sim/mc/policy_guidance.hpp"
#include "toolchain/cli/image/image_writer.hpp"
#include "toolchain/cli/mc/mc_output.hpp"

namespace {

using namespace syncarm;

struct Options {
  std::string guidance = "dls";
  std::string campaign = "nominal";
  int episodes = 100;
  std::uint64_t seed = 1;
  int jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::string out = "out/mc";
  std::string config = SYNCARM_SOURCE_DIR "/sim/models/scenario.json";
  int series = 5;
  int seriesStride = 1;
  int substeps = 1;
  std::string image;                    ///< policy image (--guidance policy)
  std::vector<std::string> publicKeys;  ///< trusted keys: full acceptance check
};

/// Redraws the progress bar on stderr until every episode is done.
void progress(const std::atomic<int>& done, int total, const std::atomic<bool>& finished) {
  int shown = -1;
  const auto t0 = std::chrono::steady_clock::now();
  while (true) {
    const int d = done.load();
    if (d != shown) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const int width = 40, fill = total > 0 ? d * width / total : width;
      std::fprintf(stderr, "\r[%.*s%*s] %d/%d episodes, %.0f s", fill,
                   "========================================", width - fill, "", d, total, s);
      std::fflush(stderr);
      shown = d;
    }
    if (finished.load()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  std::fprintf(stderr, "\n");
}

/// Checks the options CLI11 cannot (names, the image a policy needs) and
/// parses the campaign; false (with a message on stderr) means exit code 2.
bool validOptions(const Options& o, sim::Campaign& campaign) {
  if (!sim::parseCampaign(o.campaign, campaign)) {
    std::fprintf(
        stderr, "syncarm mc: unknown campaign '%s' (nominal, spin-error, large-target, mismatch)\n",
        o.campaign.c_str());
    return false;
  }
  if (o.guidance != "dls" && o.guidance != "policy") {
    std::fprintf(stderr, "syncarm mc: unknown guidance '%s' (dls, policy)\n", o.guidance.c_str());
    return false;
  }
  if (o.guidance == "policy" && o.image.empty()) {
    std::fprintf(stderr,
                 "syncarm mc: --guidance policy needs --image FILE (a policy image, "
                 "e.g. the shipped policy/images/ppo-s1.img)\n");
    return false;
  }
  return true;
}

/// A fresh DLS baseline (issue 3) per episode, rate-limited as the episode's joints.
sim::GuidanceFactory dlsFactory() {
  return [](const sim::EpisodeConfig& c) {
    auto g = std::make_unique<gnc::DlsGuidance>();
    gnc::DlsParams p;
    p.rateLimit = c.limits.jointRateCmd;
    if (g->configure(c.model, p) != gnc::Status::kOk) throw std::runtime_error("DLS configure");
    return std::unique_ptr<gnc::GuidanceLaw>(std::move(g));
  };
}

/// The policy image, loaded once (with the acceptance check against the
/// --public keys, if any) and shared read-only by every episode's guidance.
sim::GuidanceFactory policyFactory(const Options& o) {
  nn::TrustedKeys keys;
  if (!o.publicKeys.empty() && sodium_init() < 0) throw std::runtime_error("sodium_init failed");
  for (const std::string& k : o.publicKeys) {
    if (keys.count == nn::TrustedKeys::kCapacity) throw std::runtime_error("too many --public keys");
    keys.keys[keys.count++] = image::readPublicKey(k);
  }
  if (keys.count == 0) {
    std::fprintf(stderr, "syncarm mc: no --public key: image structure checked, signature not\n");
  }
  const std::shared_ptr<const nn::MlpModel> net = sim::loadPolicy(o.image, &keys);
  return [net](const sim::EpisodeConfig&) {
    return std::unique_ptr<gnc::GuidanceLaw>(std::make_unique<sim::PolicyGuidance>(net));
  };
}

/// Runs the campaign with the progress bar drawn beside it; wallS is its wall time [s].
sim::CampaignResult runWithProgress(const sim::ScenarioConfig& cfg, const sim::EpisodeConfig& ec,
                                    const sim::CampaignSpec& spec,
                                    const sim::GuidanceFactory& factory, double& wallS) {
  std::atomic<int> done{0};
  std::atomic<bool> finished{false};
  std::thread bar(progress, std::cref(done), spec.episodes, std::cref(finished));
  const auto t0 = std::chrono::steady_clock::now();
  sim::CampaignResult result;
  try {
    result = sim::runCampaign(cfg, ec, spec, factory, &done);
  } catch (...) {
    // Stop the bar's thread before the exception leaves: a joinable thread would terminate.
    finished = true;
    bar.join();
    throw;
  }
  wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  finished = true;
  bar.join();
  return result;
}

int run(const Options& o) {
  sim::Campaign campaign;
  if (!validOptions(o, campaign)) return 2;
  const sim::ScenarioConfig cfg = sim::loadScenarioConfig(o.config);
  model::RobotModel robot;
  const model::LoadResult lr = model::loadUrdfFile(cfg.urdfPath.c_str(), robot);
  if (!lr.ok()) {
    std::fprintf(stderr, "syncarm mc: %s: %s\n", cfg.urdfPath.c_str(), lr.message.data());
    return 1;
  }
  sim::EpisodeConfig ec = sim::makeEpisodeConfig(cfg, robot, campaign);
  ec.plantSubsteps = o.substeps;
  const sim::CampaignSpec spec{campaign, o.seed, o.episodes, o.jobs, o.series, o.seriesStride};
  const sim::GuidanceFactory factory = o.guidance == "policy" ? policyFactory(o) : dlsFactory();
  std::filesystem::create_directories(o.out);
  double wall = 0.0;
  const sim::CampaignResult result = runWithProgress(cfg, ec, spec, factory, wall);
  tools::writeEpisodes(o.out + "/episodes.csv", result, ec);
  tools::writeSeries(o.out + "/series.csv", result);
  tools::writeSummary(o.out + "/summary.json", result, ec,
                      {o.guidance, o.campaign, o.seed, o.jobs, wall});
  std::fprintf(stderr, "syncarm mc: wrote %s/{episodes.csv,series.csv,summary.json}\n",
               o.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"syncarm mc: Monte Carlo campaigns of the in-process closed loop"};
  Options o;
  app.add_option("--guidance", o.guidance, "dls (classical baseline) or policy")
      ->capture_default_str();
  app.add_option("--campaign", o.campaign, "nominal, spin-error, large-target, mismatch")
      ->capture_default_str();
  app.add_option("--episodes", o.episodes, "number of episodes")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seed", o.seed, "64-bit master seed")->capture_default_str();
  app.add_option("--jobs", o.jobs, "worker threads")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--out", o.out, "output folder")->capture_default_str();
  app.add_option("--config", o.config, "scenario file")->capture_default_str();
  app.add_option("--series", o.series, "episodes 0..K-1 get a time series")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--series-stride", o.seriesStride, "keep every M-th agent step")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--image", o.image, "policy image file (--guidance policy)");
  app.add_option("--public", o.publicKeys,
                 "trusted public key file(s): full image acceptance check");
  app.add_option("--plant-substeps", o.substeps, "RK4 steps per 10 ms control tick")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nsyncarm mc: %s\n", e.what());
    return 1;
  }
}
