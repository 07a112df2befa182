#pragma once
// The replay data of an episode (issue 18; docs/icd/replay.md): the state a
// 3D replay needs, sampled every kReplayTicks control ticks (10 Hz) from the
// true plant state, t = 0 included. The goal (desired EE pose), the measured
// EE pose and the errors are computed as the runner's sense() computes them
// (same functions, same model), so a row at an agent-step end carries the
// step's errors to the bit. Ground side: may allocate.

#include <cstdint>
#include <vector>

#include "sim/mc/episode.hpp"

namespace syncarm::sim {

/// Control ticks between two replay rows (0.1 s at the 10 ms tick).
inline constexpr std::int64_t kReplayTicks = 10;

/// One replay row, SI units, frames of docs/conventions.md.
struct ReplayRow {
  std::int64_t tick = 0;  ///< control ticks since the episode start (t = tick * 10 ms)
  Eigen::Vector3d r0 = Eigen::Vector3d::Zero();                ///< m, base CoM in I
  Eigen::Quaterniond qIB = Eigen::Quaterniond::Identity();     ///< base attitude
  gnc::ArmVector qm = gnc::ArmVector::Zero();                  ///< rad
  Eigen::Quaterniond qIT = Eigen::Quaterniond::Identity();     ///< target attitude
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();              ///< m, desired EE origin in I
  Eigen::Quaterniond qIG = Eigen::Quaterniond::Identity();     ///< desired EE attitude
  Eigen::Vector3d ee = Eigen::Vector3d::Zero();                ///< m, measured EE origin in I
  Eigen::Quaterniond qIEE = Eigen::Quaterniond::Identity();    ///< measured EE attitude
  double rAx = 0.0, rTx = 0.0, theta = 0.0;                    ///< m, m, rad
  bool saturationKnown = false;  ///< false in the SIL's sim: the FSW's controller clamps
  gnc::SaturationCounters saturation;  ///< cumulative since the episode start
  /// The collision truth at this tick (sim/collision): the smallest distance
  /// over the pairs, m (1e300: truth off), and its place.
  double clearance = 1e300;
  PlaceName clearancePart{}, clearanceBody{};
};

/// The row's clearance from the tracker's check of the same tick (a no-op
/// when the tracker is not configured).
void putClearance(const ClearanceTracker& tracker, ReplayRow& row);

/// The row of plant state `s` at `tick`: goal from the sample's capture
/// pose, EE by FK of the true state on `model` (the controller's, as sense()).
ReplayRow makeReplayRow(const model::RobotModel& model, model::RobotData& data,
                        const ScenarioSample& sample, const PlantState& s, std::int64_t tick);

/// Keeps a row every kReplayTicks ticks of one EpisodeRunner::run, with the
/// runner's saturation counters.
class ReplayRecorder final : public EpisodeObserver {
 public:
  ReplayRecorder(const EpisodeRunner& runner, std::vector<ReplayRow>& rows);
  void onStep(const StepRecord&, const PlantState&) override {}
  void onTick(std::int64_t tick, const PlantState& s) override;

 private:
  const EpisodeRunner& m_runner;
  model::RobotData m_data;
  std::vector<ReplayRow>& m_rows;
};

}  // namespace syncarm::sim
