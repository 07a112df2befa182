// syncarm-mc: Monte Carlo campaigns of the in-process closed loop (issues 3, 17).
//   syncarm mc --guidance dls|policy --campaign C --episodes N --seed S
//              --jobs J --out DIR [--series K] [--series-stride M] [--config F]
//              [--image POLICY.img [--public KEY.pub]]   (for --guidance policy)
//              [--resume | --shard I/T | --merge] [--rta table|on|off] [--policy-noise S]
// Under mpirun or srun every rank runs J threads and rank 0 hands out the
// episodes (episode_dispatch.hpp). Finished episodes stream to DIR/journal
// (journal.hpp), which --resume, --shard and --merge read back.
// Ground tool: exceptions are caught here and turned into a message + exit 1
// (under MPI: every rank is stopped).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <thread>

#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"
#include "toolchain/cli/mc/campaign_manifest.hpp"
#include "toolchain/cli/mc/episode_dispatch.hpp"
#include "toolchain/cli/mc/guidance_factory.hpp"
#include "toolchain/cli/mc/journal.hpp"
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
  bool resume = false;                  ///< continue the campaign in --out
  bool noCollisionTruth = false;        ///< skip the per-tick collision truth (cost measurement)
  bool fclEveryPair = false;  ///< collision truth: FCL on every pair (the reference)
  bool merge = false;                   ///< run nothing: write the files from the journal
  std::string shard;                    ///< "I/T": only episodes i with i % T == I
  std::string rta = "table";  ///< run-time assurance: the flight table's rta_enabled, on or off
  double policyNoise = 0.0;   ///< a faulty policy: output noise sigma (sim/mc/output_noise.hpp)
};

/// One task of a job array: episodes i with i % count == index.
struct Shard {
  bool on = false;
  int index = 0;
  int count = 1;
};

/// Parses "I/T" with 0 <= I < T.
bool parseShard(const std::string& text, Shard& shard) {
  int i = -1, t = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &t, &tail) != 2 || t < 1 || i < 0 || i >= t) {
    return false;
  }
  shard = {true, i, t};
  return true;
}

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
bool validOptions(const Options& o, sim::Campaign& campaign, Shard& shard) {
  if (static_cast<int>(o.resume) + static_cast<int>(o.merge) + static_cast<int>(!o.shard.empty()) > 1) {
    std::fprintf(stderr, "syncarm mc: --resume, --shard and --merge exclude each other\n");
    return false;
  }
  if (!o.shard.empty() && !parseShard(o.shard, shard)) {
    std::fprintf(stderr, "syncarm mc: --shard wants I/T with 0 <= I < T, not '%s'\n",
                 o.shard.c_str());
    return false;
  }
  if (!sim::parseCampaign(o.campaign, campaign)) {
    std::fprintf(stderr,
                 "syncarm mc: unknown campaign '%s' (nominal, spin-error, large-target, mismatch, "
                 "nav-noise)\n",
                 o.campaign.c_str());
    return false;
  }
  if (o.guidance != "dls" && o.guidance != "policy") {
    std::fprintf(stderr, "syncarm mc: unknown guidance '%s' (dls, policy)\n", o.guidance.c_str());
    return false;
  }
  if (o.rta != "table" && o.rta != "on" && o.rta != "off") {
    std::fprintf(stderr, "syncarm mc: --rta wants table, on or off, not '%s'\n", o.rta.c_str());
    return false;
  }
  if (o.policyNoise > 0.0 && o.guidance != "policy") {
    std::fprintf(stderr, "syncarm mc: --policy-noise needs --guidance policy\n");
    return false;
  }
  if (o.guidance == "policy" && o.image.empty()) {
    std::fprintf(stderr,
                 "syncarm mc: --guidance policy needs --image FILE (a policy image, "
                 "e.g. the shipped one, named by policy/images/DEFAULT)\n");
    return false;
  }
  return true;
}

/// Runs `work` with the progress bar drawn beside it (rank 0 only); returns its wall time [s].
template <typename Work>
double withProgress(bool show, const std::atomic<int>& done, int total, Work&& work) {
  std::atomic<bool> finished{false};
  std::thread bar;
  if (show) bar = std::thread(progress, std::cref(done), total, std::cref(finished));
  const auto t0 = std::chrono::steady_clock::now();
  try {
    work();
  } catch (...) {
    // Stop the bar's thread before the exception leaves: a joinable thread would terminate.
    finished = true;
    if (bar.joinable()) bar.join();
    throw;
  }
  finished = true;
  if (bar.joinable()) bar.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// What defines this campaign's results (checked against DIR/campaign.json).
tools::CampaignManifest manifestOf(const Options& o, const sim::ScenarioConfig& cfg,
                                   const sim::EpisodeConfig& ec) {
  tools::CampaignManifest m{o.guidance, o.campaign, o.seed,
                            o.episodes, o.series,   o.seriesStride,
                            o.substeps, tools::fileCrc(o.config), 0};
  if (o.guidance == "policy") m.imageCrc = tools::fileCrc(o.image);
  m.flightCrc = tools::fileCrc(cfg.flightConfigPath);
  m.rta = ec.rta.params.enabled;
  m.policyNoise = o.policyNoise;
  return m;
}

/// Rank 0: readies DIR for this mode and returns the episodes already done.
std::vector<tools::EpisodeRecord> prepareFolder(const Options& o, const Shard& shard,
                                                const sim::ScenarioConfig& cfg,
                                                const sim::EpisodeConfig& ec) {
  const tools::CampaignManifest m = manifestOf(o, cfg, ec);
  if (o.merge || o.resume) {
    tools::checkManifest(o.out, m);
  } else if (shard.on) {
    tools::claimManifest(o.out, m);  // every array task: the first creates it
  } else {
    tools::clearJournal(o.out);  // a fresh campaign in an old folder
    tools::writeManifest(o.out, m);
  }
  if (!o.merge && !o.resume && shard.count <= 1) return {};
  tools::JournalContents j = tools::readJournal(o.out);
  std::fprintf(stderr,
               "syncarm mc: journal of %s: %zu episodes in %d file(s), %d torn tail(s) dropped, "
               "%d duplicate(s)\n",
               o.out.c_str(), j.records.size(), j.files, j.tornTails, j.duplicates);
  return std::move(j.records);
}

/// The indices of this shard not yet in `have` (sorted by index), ascending.
std::vector<int> pendingEpisodes(const Options& o, const Shard& shard,
                                 const std::vector<tools::EpisodeRecord>& have) {
  std::vector<bool> done(static_cast<std::size_t>(o.episodes), false);
  for (const tools::EpisodeRecord& r : have) {
    if (r.index < done.size()) done[r.index] = true;
  }
  std::vector<int> pending;
  for (int i = 0; i < o.episodes; ++i) {
    if (!done[static_cast<std::size_t>(i)] && i % shard.count == shard.index) pending.push_back(i);
  }
  return pending;
}

/// Rank 0 after the run: the final files, or (incomplete) exit 1 naming what is missing.
int writeOutputs(const Options& o, std::vector<tools::EpisodeRecord>& all,
                 const sim::ScenarioConfig& cfg, const sim::EpisodeConfig& ec,
                 tools::McRun& info) {
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  const std::vector<int> missing = pendingEpisodes(o, Shard{}, all);
  if (!missing.empty() || all.size() != static_cast<std::size_t>(o.episodes)) {
    std::fprintf(stderr, "syncarm mc: %s is incomplete: %zu of %d episodes missing (first: %d)\n",
                 o.out.c_str(), missing.size(), o.episodes, missing.empty() ? -1 : missing[0]);
    return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  tools::writeEpisodes(o.out + "/episodes.csv", all);
  tools::writeSeries(o.out + "/series.csv", all);
  tools::writeReplay(o.out + "/replay.csv", o.out + "/replay.json", all, cfg, o.config);
  tools::writeSummary(o.out + "/summary.json", all, ec, info);
  info.writeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  tools::writeRunInfo(o.out + "/run.json", info);
  std::fprintf(stderr,
               "syncarm mc: wrote %s/{episodes.csv,series.csv,replay.csv,replay.json,summary.json,"
               "run.json}\n",
               o.out.c_str());
  return 0;
}

int run(const Options& o, const tools::World& world) {
  sim::Campaign campaign;
  Shard shard;
  if (!validOptions(o, campaign, shard)) return 2;
  const sim::ScenarioConfig cfg = sim::loadScenarioConfig(o.config);
  model::RobotModel robot;
  const model::LoadResult lr = model::loadUrdfFile(cfg.urdfPath.c_str(), robot);
  if (!lr.ok()) {
    std::fprintf(stderr, "syncarm mc: %s: %s\n", cfg.urdfPath.c_str(), lr.message.data());
    return 1;
  }
  sim::EpisodeConfig ec = sim::makeEpisodeConfig(cfg, robot, campaign);
  ec.plantSubsteps = o.substeps;
  ec.collisionTruth = !o.noCollisionTruth;
  if (o.fclEveryPair) ec.truthSearch = sim::TruthSearch::kEveryPair;
  if (o.rta != "table") ec.rta.params.enabled = o.rta == "on";
  const sim::CampaignSpec spec{campaign, o.seed, o.episodes, o.jobs, o.series, o.seriesStride};
  const bool lead = world.rank == 0;
  std::vector<tools::EpisodeRecord> all;
  std::vector<int> pending;
  if (lead) {
    all = prepareFolder(o, shard, cfg, ec);
    pending = pendingEpisodes(o, shard, all);
  }
  tools::McRun info{o.guidance, o.campaign, o.seed, world.size, o.jobs};
  info.episodesResumed = static_cast<int>(all.size());
  if (!o.merge) {
    const sim::GuidanceFactory factory = o.guidance == "policy"
                                             ? tools::policyFactory(o.image, o.publicKeys, o.policyNoise)
                                             : tools::dlsFactory();
    std::optional<tools::JournalWriter> journal;
    if (lead) journal.emplace(o.out, shard.on ? "shard-" + std::to_string(shard.index) : "run");
    std::atomic<int> done{static_cast<int>(all.size())};
    const tools::RecordSink sink = [&](tools::EpisodeRecord&& r) {
      journal->append(r);
      info.stepsRun += r.summary.steps;
      ++info.episodesRun;
      all.push_back(std::move(r));
      ++done;
    };
    const int total = static_cast<int>(all.size() + pending.size());
    tools::DispatchStats stats;
    info.wallSeconds = withProgress(lead, done, total, [&] {
      stats = tools::dispatchEpisodes(world, cfg, ec, spec, factory, pending, sink);
    });
    info.remoteRecords = stats.remoteRecords;
    info.remoteBytes = stats.bytesReceived;
    info.serviceSeconds = stats.serviceSeconds;
  }
  if (!lead) return 0;
  if (shard.on) {
    std::fprintf(stderr, "syncarm mc: shard %d/%d done: %d episodes run; the journal held %d before\n",
                 shard.index, shard.count, info.episodesRun, info.episodesResumed);
    return 0;
  }
  return writeOutputs(o, all, cfg, ec, info);
}

/// The plant's and the collision truth's options (sim/collision/README.md).
void addPlantOptions(CLI::App& app, Options& o) {
  app.add_option("--plant-substeps", o.substeps, "RK4 steps per 10 ms control tick")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--no-collision-truth", o.noCollisionTruth,
               "skip the collision truth (FCL, every tick): no contact termination, clearance columns 1e+300");
  app.add_flag("--fcl-every-pair", o.fclEveryPair,
               "collision truth: FCL on every pair, every tick (the reference of the branch and bound)");
}

/// The run-time assurance campaigns' options (docs/results/rta).
void addRtaOptions(CLI::App& app, Options& o) {
  app.add_option("--rta", o.rta,
                 "run-time assurance: table (the flight table's rta_enabled), on or off; "
                 "its parameters are the table's")
      ->capture_default_str();
  app.add_option("--policy-noise", o.policyNoise,
                 "a faulty policy: N(0, sigma^2) added to the network's output, then the flight's clip "
                 "(sigma in units of the rate limit; RTA campaigns)")
      ->check(CLI::NonNegativeNumber);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"syncarm mc: Monte Carlo campaigns of the in-process closed loop"};
  Options o;
  app.add_option("--guidance", o.guidance, "dls (classical baseline) or policy")
      ->capture_default_str();
  app.add_option("--campaign", o.campaign, "nominal, spin-error, large-target, mismatch, nav-noise")
      ->capture_default_str();
  app.add_option("--episodes", o.episodes, "number of episodes")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seed", o.seed, "64-bit master seed")->capture_default_str();
  app.add_option("--jobs", o.jobs, "worker threads (per rank under MPI)")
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
  addPlantOptions(app, o);
  addRtaOptions(app, o);
  app.add_flag("--resume", o.resume,
               "continue the campaign in --out: keep the journal's episodes, run the rest");
  app.add_option("--shard", o.shard,
                 "I/T: run only episodes i with i % T == I into the journal (a job-array task)");
  app.add_flag("--merge", o.merge, "run nothing: write the output files from the journal");
  tools::World world;
  try {
    world = tools::joinWorld(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm mc: %s\n", e.what());
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = world.rank == 0 ? app.exit(e) : 2;
    if (world.mpi && code != 0) tools::abortWorld(world, code);
    tools::leaveWorld(world);
    return code;
  }
  int code = 1;
  try {
    code = run(o, world);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nsyncarm mc (rank %d of %d): %s\n", world.rank, world.size, e.what());
    tools::abortWorld(world, 1);
  }
  // A refusal on rank 0 (bad options, incomplete merge) must not leave other ranks waiting.
  if (code != 0 && world.size > 1) tools::abortWorld(world, code);
  tools::leaveWorld(world);
  return code;
}
