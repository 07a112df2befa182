#include "fsw/app/let_reference.hpp"

namespace syncarm::app {

ReferenceResult runLetReference(const sim::EpisodeConfig& config, gnc::GuidanceLaw& law,
                                const sim::ScenarioSample& sample, int steps) {
  sim::EpisodeRunner runner(config);
  const sim::StepRecord* rec = &runner.reset(sample);
  law.reset();
  gnc::ArmVector previous =
      gnc::ArmVector::Zero();  // nothing published before the first guidance job
  ReferenceResult r;
  for (int n = 0; n < steps && !rec->done; ++n) {
    const gnc::GuidanceInput in{rec->observation, runner.measuredState(), runner.desiredEe(),
                                runner.measuredEe(), rec->t};
    gnc::ArmVector cmd;
    if (law.step(in, cmd) != gnc::Status::kOk) cmd.setZero();  // as the flight task: hold
    rec = &runner.step(previous);
    previous = cmd;
  }
  r.steps = rec->step;
  r.hash = runner.hash();
  r.terminatedSingular = rec->singular;
  r.success = runner.monitor().report();
  return r;
}

}  // namespace syncarm::app
