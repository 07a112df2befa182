#pragma once
// syncarm-sim, the simulator process of the SIL (SPEC §8): plant, target and
// scenario from sim/, on DDS. Idle until an EpisodeCommand START (seed,
// campaign, lockstep or free-running); then, per tick k:
//   lockstep:  publish NavState(k) + JointState(k), wait for BaseWrench(k)
//              and JointTorques(k) (resending tick k every `resendNs` until
//              both arrive), integrate to k + 1 with them;
//   free-run:  every 10 ms of CLOCK_MONOTONIC publish tick k and integrate
//              with the newest commands received (held; zero at first).
// At the end of every agent step the episode is scored as the reference
// runner scores it (episode_truth.hpp); the last tick (end or singular) is
// published with flags bit 0 and answered but not integrated. Progress is an
// EpisodeStatus every 100 ticks, the result one with state done. With
// `replayPath`, every 10th tick's plant state also goes to a replay.csv
// (docs/icd/replay.md; saturation columns empty: the FSW clamps, not the
// sim). With `timelinePath`, every lockstep tick's arrival times of the
// BaseWrench and the JointTorques after the tick's publication go to a
// timeline.csv (docs/sil.md, "Where a tick's time goes"). Ground side: may
// allocate.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/topics.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/mc/episode.hpp"
#include "sim/mc/episode_truth.hpp"
#include "sim/mc/nav_noise.hpp"

namespace syncarm::sim {

struct SimOptions {
  std::uint32_t domainId = 0;
  std::uint32_t runId = 1;
  std::string config;                     ///< scenario file
  std::int64_t resendNs = 50'000'000;     ///< lockstep: resend a tick not answered within this
  std::int64_t abortNs = 20'000'000'000;  ///< lockstep: give up a tick after this
  std::string replayPath;                 ///< replay.csv to write (empty: none)
  std::string timelinePath;               ///< lockstep timeline.csv to write (empty: none)
  std::int64_t spinNs = 0;                ///< the DDS wait polls this long before blocking
};

class SimServer {
 public:
  /// Loads the scenario file and URDF, creates the DDS entities. Throws on error.
  explicit SimServer(const SimOptions& o);
  /// Serves episodes until a SHUTDOWN command. Returns the exit code.
  int run();

 private:
  struct Command {
    bool start = false;
    bool shutdown = false;
  };
  Command pollCommands();
  void runEpisode(const syncarm_msg_EpisodeCommand& cmd);
  void publishTick(std::uint32_t tick, bool last);
  bool awaitCommands(std::uint32_t tick, model::VectorU& tau);
  void takeCommands(std::uint32_t tick, bool anyTick, model::VectorU& tau, bool& gotW, bool& gotT);
  void status(std::uint8_t state, std::uint32_t tick, const EpisodeResult* r);
  void replayRow(const model::RobotModel& model, model::RobotData& data, const EpisodeTruth& truth,
                 std::uint32_t tick);

  SimOptions m_options;
  ScenarioConfig m_cfg;
  model::RobotModel m_robot;
  io::DdsDomain m_dds;
  io::Topics m_topics;
  io::Writer<syncarm_msg_NavState> m_navW;
  io::Writer<syncarm_msg_JointState> m_jointW;
  io::Reader<syncarm_msg_BaseWrench, 8> m_wrenchR;
  io::Reader<syncarm_msg_JointTorques, 8> m_torqueR;
  io::Reader<syncarm_msg_EpisodeCommand> m_cmdR;
  io::Writer<syncarm_msg_EpisodeStatus> m_statusW;
  syncarm_msg_EpisodeCommand m_cmd{};
  std::uint32_t m_lastSeq = 0;
  std::uint32_t m_episode = 0;
  bool m_stop = false;
  bool m_shutdown = false;
  // Episode state.
  Plant m_plant;
  gnc::EeState m_desired;  ///< the nav estimate's (NavState ee_*)
  NavEstimator m_nav;      ///< the nav frame's target state (nav-noise campaign)
  ScenarioSample m_sample;
  std::uint32_t m_totalSteps = 0;
  std::vector<double> m_exchangeUs;
  /// Per lockstep tick of the episode, ns after its publication: when the
  /// BaseWrench and the JointTorques arrived (-1: not in this tick).
  struct TickTimes {
    std::int64_t publishedNs = 0;  ///< CLOCK_MONOTONIC at the tick's publication
    std::int64_t wrenchNs = -1, torquesNs = -1;
    std::uint32_t resends = 0;
  };
  std::vector<TickTimes> m_tickTimes;
  void writeTimeline();
  /// A new episode's exchange series (and timeline), room for `ticks`.
  void clearExchange(std::size_t ticks);
  /// The episode's end: wall time, replay and timeline flushed, the final status.
  void finishEpisode(std::chrono::steady_clock::time_point wall0, std::uint8_t state,
                     std::uint32_t tick, const EpisodeResult& r);
  double m_wallS = 0.0;
  std::uint32_t m_resends = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> m_replay{nullptr, &std::fclose};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> m_timeline{nullptr, &std::fclose};
};

}  // namespace syncarm::sim
