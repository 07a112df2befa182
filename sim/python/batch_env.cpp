#include "sim/python/batch_env.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"

namespace syncarm::sim {
namespace {

void writeObs(const gnc::Observation& o, float* dst) {
  // Rounded to float exactly as PolicyGuidance does before the flight engine.
  for (int k = 0; k < BatchEnv::kObs; ++k) dst[k] = static_cast<float>(o(k));
}

}  // namespace

BatchEnv::BatchEnv(const std::string& config, const std::string& campaign, int n, int threads,
                   int substeps) {
  if (n < 1) throw std::invalid_argument("BatchEnv: n must be >= 1");
  if (threads < 1 || threads > 2) throw std::invalid_argument("BatchEnv: threads must be 1 or 2");
  if (substeps < 1) throw std::invalid_argument("BatchEnv: substeps must be >= 1");
  if (!parseCampaign(campaign, m_campaign)) {
    throw std::invalid_argument("BatchEnv: unknown campaign '" + campaign +
                                "' (nominal, spin-error, large-target, mismatch)");
  }
  m_scenario = std::make_unique<ScenarioConfig>(loadScenarioConfig(config));
  model::RobotModel robot;
  const model::LoadResult lr = model::loadUrdfFile(m_scenario->urdfPath.c_str(), robot);
  if (!lr.ok()) {
    throw std::invalid_argument("BatchEnv: " + m_scenario->urdfPath + ": " + lr.message.data());
  }
  m_config = std::make_unique<EpisodeConfig>(makeEpisodeConfig(*m_scenario, robot, m_campaign));
  m_config->plantSubsteps = substeps;
  m_n = n;
  m_threads = threads;
  const auto un = static_cast<std::size_t>(n);
  m_runners.reserve(un);
  gnc::DlsParams dls;
  dls.rateLimit = m_config->limits.jointRateCmd;  // as syncarm mc --guidance dls
  for (int i = 0; i < n; ++i) {
    m_runners.push_back(std::make_unique<EpisodeRunner>(*m_config));
    m_experts.push_back(std::make_unique<gnc::DlsGuidance>());
    if (m_experts.back()->configure(m_config->model, dls) != gnc::Status::kOk) {
      throw std::invalid_argument("BatchEnv: DLS expert configure failed");
    }
  }
  m_lastObs.assign(un, gnc::Observation::Zero());
  m_ends.resize(un);
  m_errors.resize(un);
  m_inside.assign(un, 0);
  m_pendingReset.assign(un, 0);
  m_index.assign(un, 0);
  m_return.assign(un, 0.0);
  m_length.assign(un, 0);
}

BatchEnv::~BatchEnv() = default;

void BatchEnv::startEpisode(int i, std::uint64_t index, float* obs) {
  const auto k = static_cast<std::size_t>(i);
  m_index[k] = index;
  m_return[k] = 0.0;
  m_length[k] = 0;
  const ScenarioSample s = sampleEpisode(*m_scenario, m_campaign, m_seed, index);
  const StepRecord& r = m_runners[k]->reset(s);
  writeObs(r.observation, obs + static_cast<std::ptrdiff_t>(i) * kObs);
  m_lastObs[k] = r.observation;
  m_experts[k]->reset();
  m_errors[k] = r.errors;
  m_inside[k] = 0;
}

void BatchEnv::reset(std::uint64_t seed, float* obs) {
  m_seed = seed;
  for (int i = 0; i < m_n; ++i) startEpisode(i, static_cast<std::uint64_t>(i), obs);
  m_next = static_cast<std::uint64_t>(m_n);
}

void BatchEnv::stepRange(int begin, int end, const float* actions, float* obs, float* reward,
                         bool* terminated, bool* truncated, float* finalObs) {
  const double scale = m_config->limits.jointRateCmd;
  for (int i = begin; i < end; ++i) {
    const auto k = static_cast<std::size_t>(i);
    gnc::ArmVector cmd;
    for (int j = 0; j < kAct; ++j) {
      const double a = static_cast<double>(actions[i * kAct + j]);
      cmd(j) = std::clamp(a, -1.0, 1.0) * scale;
    }
    const StepRecord& r = m_runners[k]->step(cmd);
    writeObs(r.observation, obs + static_cast<std::ptrdiff_t>(i) * kObs);
    m_lastObs[k] = r.observation;
    std::copy_n(obs + static_cast<std::ptrdiff_t>(i) * kObs, kObs,
                finalObs + static_cast<std::ptrdiff_t>(i) * kObs);
    reward[i] = static_cast<float>(r.reward);
    terminated[i] = r.singular;
    truncated[i] = r.done && !r.singular;
    m_errors[k] = r.errors;
    m_inside[k] = r.inside ? 1 : 0;
    m_return[k] += r.reward;
    m_length[k] = r.step;
    m_pendingReset[k] = r.done ? 1 : 0;
  }
}

void BatchEnv::step(const float* actions, float* obs, float* reward, bool* terminated,
                    bool* truncated, float* finalObs) {
  if (m_threads == 2 && m_n >= 2) {
    const int half = m_n / 2;
    std::thread worker([&]() {
      stepRange(half, m_n, actions, obs, reward, terminated, truncated, finalObs);
    });
    stepRange(0, half, actions, obs, reward, terminated, truncated, finalObs);
    worker.join();
  } else {
    stepRange(0, m_n, actions, obs, reward, terminated, truncated, finalObs);
  }
  m_totalSteps += static_cast<std::uint64_t>(m_n);
  // Auto-reset in env order so episode indices never depend on the threads.
  for (int i = 0; i < m_n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (m_pendingReset[k] == 0) continue;
    const EpisodeRunner& run = *m_runners[k];
    const gnc::SuccessReport& rep = run.success();
    EpisodeEnd& e = m_ends[k];
    e.rewardSum = m_return[k];
    e.length = m_length[k];
    e.singular = terminated[i];
    e.success = rep.success;
    e.firstEntryTime = rep.firstEntryTime;
    e.longestInside = rep.longestInside;
    e.episodeIndex = m_index[k];
    m_pendingReset[k] = 0;
    startEpisode(i, m_next++, obs);
  }
}

void BatchEnv::expertActions(float* actions) {
  const double scale = m_config->limits.jointRateCmd;
  for (int i = 0; i < m_n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const EpisodeRunner& run = *m_runners[k];
    const double t = static_cast<double>(m_length[k]) * m_config->controlPeriod * m_config->ticksPerStep;
    const gnc::GuidanceInput in{m_lastObs[k], run.measuredState(), run.desiredEe(), run.measuredEe(), t};
    gnc::ArmVector cmd;
    if (m_experts[k]->step(in, cmd) != gnc::Status::kOk) cmd.setZero();
    for (int j = 0; j < kAct; ++j) actions[i * kAct + j] = static_cast<float>(cmd(j) / scale);
  }
}

}  // namespace syncarm::sim
