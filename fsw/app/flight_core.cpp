#include "fsw/app/flight_core.hpp"

#include <cstdio>

namespace syncarm::app {

FlightCore::FlightCore() noexcept
    : clock(log),
      exec(log),
      tableEvents(log),
      activeImage(tables),
      policy(activeImage),
      control(nav, rates, actuators, controlStatus),
      guidance(nav, rates, guidanceStatus),
      telemetryTask(controlStatus, guidanceStatus, exec.telemetryPort(), telemetry) {}

int FlightCore::configureGnc(const FlightOptions& o) noexcept {
  gnc::DlsParams d = o.dls;
  d.rateLimit = o.limits.jointRateCmd;
  if (o.model == nullptr || dls.configure(*o.model, d) != gnc::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: DLS guidance: bad model\n");
    return 2;
  }
  const ControlConfig cc{o.model, o.gains, o.limits, exec::kMinorFrameS, o.staleLimit, &log};
  gnc::ScorerConfig sc;
  sc.thresholds = o.thresholds;
  sc.reward.bonusThresholds = o.thresholds;
  sc.controlPeriod = exec::kMinorFrameS;
  sc.ticksPerStep = table[exec::kGuidance].divisor;
  sc.stepsPerEpisode = 0x7FFFFFFF;  // flight does not end episodes; the simulator does
  sc.singularityThreshold = o.singularityThreshold;
  gnc::GuidanceLaw* law = o.lawOverride != nullptr ? o.lawOverride
                          : o.policy ? static_cast<gnc::GuidanceLaw*>(&policy)
                                     : &dls;
  const GuidanceConfig gc{o.model, law, o.policy, &tables, sc, &log};
  if (control.configure(cc) != gnc::Status::kOk || guidance.configure(gc) != gnc::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: GNC components: bad configuration\n");
    return 2;
  }
  return 0;
}

// Each task with the inputs its group latches at release and the ports it
// publishes at its deadline; `nav` is written by the I/O thread.
bool FlightCore::wireExecutive() noexcept {
  const exec::ExecConfig ec{table, exec::Threading::kSingle, false};
  if (exec.configure(ec, clock) != exec::Status::kOk) return false;
  using exec::kControl, exec::kGuidance, exec::kTelemetry;
  return exec::firstError({
             exec.addExternalInput(nav),
             exec.addTask(kControl, control),
             exec.addInput(kControl, control.navIn),
             exec.addInput(kControl, control.ratesIn),
             exec.addOutput(kControl, actuators),
             exec.addOutput(kControl, controlStatus),
             exec.addTask(kGuidance, guidance),
             exec.addInput(kGuidance, guidance.navIn),
             exec.addOutput(kGuidance, rates),
             exec.addOutput(kGuidance, guidanceStatus),
             exec.addTask(kTelemetry, telemetryTask),
             exec.addInput(kTelemetry, telemetryTask.controlIn),
             exec.addInput(kTelemetry, telemetryTask.guidanceIn),
             exec.addInput(kTelemetry, telemetryTask.healthIn),
             exec.addOutput(kTelemetry, telemetry),
         }) == exec::Status::kOk;
}

int FlightCore::configure(const FlightOptions& o) noexcept {
  options = o;
  if (o.guidanceDeadline < 1 || o.guidanceDeadline > exec::kGuidancePeriodTicks) {
    std::fprintf(stderr, "syncarm-fsw: guidance deadline %u outside 1..%u ticks\n",
                 o.guidanceDeadline, exec::kGuidancePeriodTicks);
    return 2;
  }
  table = exec::withPolicy(exec::flightRateGroups(o.guidanceDeadline), exec::OverrunPolicy::kLog);
  const tables::TableService::Config tc{o.keys, o.storePath, &tableEvents};
  if (tables.configure(tc) != tables::TableStatus::kOk) {
    std::fprintf(stderr, "syncarm-fsw: table service: no trusted key or bad store path\n");
    return 2;
  }
  const tables::TableStatus boot = tables.boot();
  std::fprintf(stderr, "syncarm-fsw: boot image: %s (active version %u)\n", tables::toString(boot),
               tables.activeVersion());
  if (const int rc = configureGnc(o); rc != 0) return rc;
  if (!wireExecutive()) {
    std::fprintf(stderr, "syncarm-fsw: executive configuration refused\n");
    return 2;
  }
  return 0;
}

}  // namespace syncarm::app
