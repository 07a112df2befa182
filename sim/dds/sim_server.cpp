#include "sim/dds/sim_server.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "fsw/exec/rt_thread.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"
#include "sim/mc/episode_truth.hpp"
#include "sim/mc/replay_file.hpp"

namespace syncarm::sim {
namespace {

constexpr std::int64_t kIdleWaitNs = 100'000'000;

// O(n) (nth_element); only the final status computes it: a sort of the
// growing series every 100 ticks cost the lockstep about 10 us per tick.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const auto i = std::min(static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5),
                          v.size() - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
}

}  // namespace

SimServer::SimServer(const SimOptions& o) : m_options(o), m_cfg(loadScenarioConfig(o.config)) {
  const model::LoadResult lr = model::loadUrdfFile(m_cfg.urdfPath.c_str(), m_robot);
  if (!lr.ok()) throw std::runtime_error(m_cfg.urdfPath + ": " + lr.message.data());
  using io::IoStatus;
  using io::QosProfile;
  // DDS entities, in the ICD's order (docs/icd/dds.md).
  if (m_dds.prepare(o.domainId, nullptr) != IoStatus::kOk || m_dds.setSpin(o.spinNs) != IoStatus::kOk ||
      m_topics.create(m_dds) != IoStatus::kOk ||
      m_navW.prepare(m_dds, m_topics.nav, QosProfile::kStream) != IoStatus::kOk ||
      m_jointW.prepare(m_dds, m_topics.joint, QosProfile::kStream) != IoStatus::kOk ||
      m_wrenchR.prepare(m_dds, m_topics.wrench, QosProfile::kStream, true) != IoStatus::kOk ||
      m_torqueR.prepare(m_dds, m_topics.torques, QosProfile::kStream, true) != IoStatus::kOk ||
      m_cmdR.prepare(m_dds, m_topics.episodeCmd, QosProfile::kCommand, true) != IoStatus::kOk ||
      m_statusW.prepare(m_dds, m_topics.episodeStatus, QosProfile::kCommand) != IoStatus::kOk) {
    throw std::runtime_error("DDS set-up failed on domain " + std::to_string(o.domainId));
  }
  if (!o.replayPath.empty()) {
    m_replay.reset(std::fopen(o.replayPath.c_str(), "w"));
    if (!m_replay) throw std::runtime_error("cannot write " + o.replayPath);
    writeReplayHeader(m_replay.get());
  }
  if (!o.timelinePath.empty()) {
    m_timeline.reset(std::fopen(o.timelinePath.c_str(), "w"));
    if (!m_timeline) throw std::runtime_error("cannot write " + o.timelinePath);
    std::fputs("episode,tick,published_ns,wrench_us,torques_us,exchange_us,resends\n",
               m_timeline.get());
  }
}

// One row per lockstep tick of the episode just flown (its ticks from 0).
void SimServer::writeTimeline() {
  if (!m_timeline) return;
  for (std::size_t k = 0; k < m_tickTimes.size(); ++k) {
    const TickTimes& t = m_tickTimes[k];
    std::fprintf(m_timeline.get(), "%u,%zu,%lld,%.1f,%.1f,%.1f,%u\n", m_episode - 1, k,
                 static_cast<long long>(t.publishedNs),
                 static_cast<double>(t.wrenchNs) * 1e-3, static_cast<double>(t.torquesNs) * 1e-3,
                 static_cast<double>(std::max(t.wrenchNs, t.torquesNs)) * 1e-3, t.resends);
  }
  std::fflush(m_timeline.get());
}

// The runner's episode index is the launcher's (episode 0 of --seed); the sim
// numbers the episodes it ran from 0 (docs/icd/replay.md).
void SimServer::replayRow(const model::RobotModel& model, model::RobotData& data,
                          const EpisodeTruth& truth, std::uint32_t tick) {
  if (!m_replay || tick % kReplayTicks != 0) return;
  ReplayRow row = makeReplayRow(model, data, m_sample, m_plant.state(), tick);
  putClearance(truth.clearanceTracker(), row);
  writeReplayRow(m_replay.get(), m_episode - 1, row);
}

SimServer::Command SimServer::pollCommands() {
  Command c;
  (void)m_cmdR.take([&](const syncarm_msg_EpisodeCommand& s) {
    if (s.run_id != m_options.runId || s.seq == 0) return;
    if (s.seq == m_lastSeq) {  // a resend: answer with our current state
      status(m_episode > 0 && !c.start ? 1 : 0, 0, nullptr);
      return;
    }
    m_lastSeq = s.seq;
    if (s.action == 1) {
      m_cmd = s;
      c.start = true;
    } else if (s.action == 2) {
      m_stop = true;
    } else if (s.action == 3) {
      c.shutdown = true;
      m_stop = true;
    }
  });
  return c;
}

void SimServer::status(std::uint8_t state, std::uint32_t tick, const EpisodeResult* r) {
  syncarm_msg_EpisodeStatus s{};
  s.run_id = m_options.runId;
  s.seq = m_lastSeq;
  s.episode = m_episode;
  s.state = state;
  s.tick = tick;
  s.total_steps = m_totalSteps;
  if (r != nullptr) {
    s.success = r->success.success;
    s.entered = r->success.entered;
    s.singular = r->terminatedSingular;
    s.collision = r->terminatedCollision;
    s.min_clearance = r->clearance.minClearance;
    s.steps = static_cast<std::uint32_t>(r->steps);
    s.hash = r->hash;
    s.first_entry = r->success.firstEntryTime;
    s.longest_inside = r->success.longestInside;
    s.total_inside = r->success.totalInside;
    s.reward_sum = r->rewardSum;
    s.min_sigma = r->minSigma;
    s.final_r_ax = r->success.final.rAx;
    s.final_r_tx = r->success.final.rTx;
    s.final_theta = r->success.final.theta;
  }
  if (state >= 2) {  // done or aborted: the episode's figures (running: 0, not yet known)
    s.exchange_median_us = percentile(m_exchangeUs, 0.5);
    s.exchange_p99_us = percentile(m_exchangeUs, 0.99);
  }
  s.wall_s = m_wallS;
  s.resends = m_resends;
  (void)m_statusW.write(s);  // a lost status is resent on the next one / command resend
}

// The nav state carries the estimator's target and desired EE state (the
// truth without nav noise); EpisodeTruth scores on the true state.
void SimServer::publishTick(std::uint32_t tick, bool last) {
  const PlantState& x = m_plant.state();
  m_desired = m_nav.desired(m_sample);
  const model::TargetState& target = m_nav.estimate().target;
  syncarm_msg_NavState n{};
  n.run_id = m_options.runId;
  n.episode = m_episode;
  n.tick = tick;
  n.flags = last ? 1U : 0U;
  for (int i = 0; i < 3; ++i) {
    n.r0[i] = x.q.r0(i);
    n.w0[i] = x.u(i);
    n.r0dot[i] = x.u(3 + i);
    n.target_w[i] = target.w(i);
    n.ee_p[i] = m_desired.p(i);
    n.ee_w[i] = m_desired.w(i);
    n.ee_v[i] = m_desired.v(i);
    for (int j = 0; j < 3; ++j) n.ee_R[3 * i + j] = m_desired.R(i, j);
  }
  const Eigen::Quaterniond& q = x.q.q0;
  n.q0[0] = q.w();
  n.q0[1] = q.x();
  n.q0[2] = q.y();
  n.q0[3] = q.z();
  const Eigen::Quaterniond& qt = target.q;
  n.target_q[0] = qt.w();
  n.target_q[1] = qt.x();
  n.target_q[2] = qt.y();
  n.target_q[3] = qt.z();
  syncarm_msg_JointState j{};
  j.run_id = m_options.runId;
  j.episode = m_episode;
  j.tick = tick;
  j.flags = last ? 1U : 0U;
  for (int i = 0; i < 7; ++i) {
    j.qm[i] = x.q.qm(i);
    j.qmdot[i] = x.u(6 + i);
  }
  (void)m_jointW.write(j);  // losses are recovered by the resend
  (void)m_navW.write(n);
}

void SimServer::takeCommands(std::uint32_t tick, bool anyTick, model::VectorU& tau, bool& gotW,
                             bool& gotT) {
  (void)m_wrenchR.take([&](const syncarm_msg_BaseWrench& w) {
    if (w.run_id != m_options.runId || w.episode != m_episode || (!anyTick && w.tick != tick)) return;
    if (!io::allFinite(w.n0, 3) || !io::allFinite(w.f0, 3)) return;
    for (int i = 0; i < 3; ++i) {
      tau(i) = w.n0[i];
      tau(3 + i) = w.f0[i];
    }
    gotW = true;
  });
  (void)m_torqueR.take([&](const syncarm_msg_JointTorques& t) {
    if (t.run_id != m_options.runId || t.episode != m_episode || (!anyTick && t.tick != tick)) return;
    if (!io::allFinite(t.tau, 7)) return;
    for (int i = 0; i < 7; ++i) tau(6 + i) = t.tau[i];
    gotT = true;
  });
}

bool SimServer::awaitCommands(std::uint32_t tick, model::VectorU& tau) {
  bool gotW = false, gotT = false;
  const std::int64_t t0 = exec::monotonicNs();
  std::int64_t lastSend = t0;
  TickTimes times;
  times.publishedNs = t0;
  while (!(gotW && gotT)) {
    if (m_dds.wait(m_options.resendNs) == io::IoStatus::kDdsError) return false;
    takeCommands(tick, false, tau, gotW, gotT);
    if (pollCommands().shutdown) m_shutdown = true;
    if (m_stop) return false;
    const std::int64_t now = exec::monotonicNs();
    if (gotW && times.wrenchNs < 0) times.wrenchNs = now - t0;
    if (gotT && times.torquesNs < 0) times.torquesNs = now - t0;
    if (gotW && gotT) {
      if (!m_options.timelinePath.empty()) m_tickTimes.push_back(times);
      m_exchangeUs.push_back(static_cast<double>(now - t0) * 1e-3);
      break;
    }
    if (now - t0 > m_options.abortNs) return false;
    if (now - lastSend >= m_options.resendNs) {  // the first samples after discovery can be lost
      publishTick(tick, false);
      ++m_resends;
      ++times.resends;
      lastSend = now;
    }
  }
  return true;
}

void SimServer::runEpisode(const syncarm_msg_EpisodeCommand& cmd) {
  Campaign campaign = static_cast<Campaign>(std::min<int>(cmd.campaign, kLastCampaign));
  const EpisodeConfig ec = makeEpisodeConfig(m_cfg, m_robot, campaign);
  m_sample = sampleEpisode(m_cfg, campaign, cmd.seed, 0);
  m_plant.configure(ec.model, ec.targetInertia, ec.plantSubsteps);
  if (ec.mismatch) perturbInertias(m_plant.model(), m_sample.massFactor, m_sample.inertiaFactor);
  m_plant.reset(initialState(m_sample, ec.model.n));
  EpisodeConfig run = ec;
  if (cmd.steps > 0) run.stepsPerEpisode = static_cast<int>(cmd.steps);
  m_totalSteps = static_cast<std::uint32_t>(run.stepsPerEpisode);
  EpisodeTruth truth(run);
  truth.reset(m_sample, m_plant.state());
  m_nav.configure(run.navNoise, run.controlPeriod);
  m_nav.reset(m_sample);
  model::RobotData navData(run.model);  // the estimator's range (FK) workspace
  m_nav.observe(0, run.model, navData, m_plant.state());
  ++m_episode;
  m_stop = false;
  clearExchange(static_cast<std::size_t>(run.stepsPerEpisode * run.ticksPerStep + 1));
  const bool lockstep = cmd.lockstep != 0;
  const auto wall0 = std::chrono::steady_clock::now();
  model::VectorU tau = model::VectorU::Zero(6 + m_robot.n);
  std::uint32_t k = 0;
  bool last = false;
  std::int64_t due = exec::monotonicNs();
  model::RobotData replayData(run.model);
  status(1, 0, &truth.result());
  while (true) {
    publishTick(k, last);
    replayRow(run.model, replayData, truth, k);
    if (lockstep) {
      if (!awaitCommands(k, tau)) return finishEpisode(wall0, 3, k, truth.result());
    } else {
      due += static_cast<std::int64_t>(run.controlPeriod * 1e9);
      exec::sleepUntilNs(due);
      bool gotW = false, gotT = false;
      takeCommands(k, true, tau, gotW, gotT);
      if (pollCommands().shutdown) m_shutdown = true;
      if (m_stop) break;
    }
    if (last) break;
    m_plant.step(tau, run.controlPeriod);
    ++k;
    m_nav.observe(k, run.model, navData, m_plant.state());  // once per tick: resends reuse it
    truth.tick(m_plant.state(), static_cast<double>(k) * run.controlPeriod);  // collision truth
    if (k % static_cast<std::uint32_t>(run.ticksPerStep) == 0)
      last = truth.endOfStep(m_plant.state());
    if (k % 100 == 0) status(1, k, &truth.result());
  }
  finishEpisode(wall0, m_stop ? 3 : 2, k, truth.result());
}

void SimServer::clearExchange(std::size_t ticks) {
  m_exchangeUs.clear();
  m_tickTimes.clear();
  m_resends = 0;
  m_exchangeUs.reserve(ticks);
  m_tickTimes.reserve(ticks);
}

void SimServer::finishEpisode(std::chrono::steady_clock::time_point wall0, std::uint8_t state,
                              std::uint32_t tick, const EpisodeResult& r) {
  m_wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (m_replay) std::fflush(m_replay.get());  // complete rows before the result is out
  writeTimeline();
  status(state, tick, &r);
}

int SimServer::run() {
  while (!m_shutdown) {
    if (m_dds.wait(kIdleWaitNs) == io::IoStatus::kDdsError) return 3;
    const Command c = pollCommands();
    if (c.shutdown) break;
    if (c.start) runEpisode(m_cmd);
  }
  return 0;
}

}  // namespace syncarm::sim
