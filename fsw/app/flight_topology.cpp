#include "fsw/app/flight_topology.hpp"

#include <cstdio>

namespace syncarm::app {

FlightTopology::FlightTopology() noexcept
    : navInput(core.log), telecommands(core.exec, core.tables, core.log) {}

bool FlightTopology::prepareDds(const FlightOptions& o) noexcept {
  // Joint states beyond the controller's URDF limits: HOLD (docs/icd/inputs.md).
  if (o.model != nullptr) ddsBus.setRange(jointRangeOf(*o.model), io::BadSample::kAnswerFaulted);
  // DDS entities, in the ICD's order (docs/icd/dds.md).
  return dds.prepare(o.domainId, &core.log) == io::IoStatus::kOk &&
         topics.create(dds) == io::IoStatus::kOk &&
         navInput.prepare(dds, topics, o.runId, *bus) == io::IoStatus::kOk &&
         (o.jointBus != nullptr || ddsBus.prepare(dds, topics, o.runId) == io::IoStatus::kOk) &&
         commandOutput.prepare(dds, topics, o.runId, *bus) == io::IoStatus::kOk &&
         telecommands.prepare(dds, topics, o.runId) == io::IoStatus::kOk &&
         telemetryOutput.prepare(dds, topics, o.runId) == io::IoStatus::kOk;
}

int FlightTopology::init(const FlightOptions& o) noexcept {
  if (o.jointBus != nullptr) bus = o.jointBus;
  if (const int rc = core.configure(o); rc != 0) return rc;
  if (!prepareDds(o)) {
    std::fprintf(stderr, "syncarm-fsw: DDS set-up failed on domain %u (see Cyclone's message)\n",
                 o.domainId);
    return 3;
  }
  if (core.exec.start() != exec::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: executive start failed\n");
    return 2;
  }
  return 0;
}

}  // namespace syncarm::app
