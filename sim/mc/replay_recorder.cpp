#include "sim/mc/replay_recorder.hpp"

namespace syncarm::sim {

ReplayRow makeReplayRow(const model::RobotModel& model, model::RobotData& data,
                        const ScenarioSample& sample, const PlantState& s, std::int64_t tick) {
  gnc::RobotState x;
  x.q = s.q;
  x.u = s.u;
  const gnc::EeState measured = gnc::measureEe(model, data, x);
  const gnc::EeState desired = desiredEeState(sample, s.target);
  const gnc::EeErrors e = gnc::eeErrors(x.q.q0, measured, desired);
  ReplayRow row;
  row.tick = tick;
  row.r0 = s.q.r0;
  row.qIB = s.q.q0;
  row.qm = s.q.qm.head<gnc::kArmJoints>();
  row.qIT = s.target.q;
  row.goal = desired.p;
  row.qIG = Eigen::Quaterniond(desired.R);
  row.ee = measured.p;
  row.qIEE = Eigen::Quaterniond(measured.R);
  row.rAx = e.rAx;
  row.rTx = e.rTx;
  row.theta = e.theta;
  return row;
}

void putClearance(const ClearanceTracker& tracker, ReplayRow& row) {
  if (!tracker.configured()) return;
  row.clearance = tracker.lastDistance();
  tracker.lastPlace(row.clearancePart, row.clearanceBody);
}

ReplayRecorder::ReplayRecorder(const EpisodeRunner& runner, std::vector<ReplayRow>& rows)
    : m_runner(runner), m_data(runner.config().model), m_rows(rows) {}

void ReplayRecorder::onTick(std::int64_t tick, const PlantState& s) {
  if (tick % kReplayTicks != 0) return;
  ReplayRow row = makeReplayRow(m_runner.config().model, m_data, m_runner.sample(), s, tick);
  row.saturationKnown = true;
  row.saturation = m_runner.controller().counters();
  putClearance(m_runner.clearanceTracker(), row);
  m_rows.push_back(row);
}

}  // namespace syncarm::sim
