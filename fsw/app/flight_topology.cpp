// The connections of syncarm-fsw (instances: flight_topology.hpp): who
// holds which port, which task, input and output goes in which rate group,
// and what each edge component is given. Init time only.
#include "fsw/app/flight_topology.hpp"

#include <cstdio>
#include <cstring>

#include "fsw/io/dds_warmup.hpp"

namespace syncarm::app {

// ---- the core: ports into the components ----------------------------------

FlightCore::FlightCore() noexcept
    : lockstepClock(eventLog),
      executive(eventLog),
      tableEvents(eventLog),
      activeImage(tableService),
      policyLaw(activeImage),
      controlTask(nav, rates, actuators, controlStatus),
      guidanceTask(nav, rates, guidanceStatus),
      telemetryTask(controlStatus, guidanceStatus, executive.telemetryPort(), telemetry) {}

// ---- the core: rate groups ------------------------------------------------

// Each task with the inputs its group latches at release and the ports it
// publishes at its deadline (the GNC groups: gnc_wiring.cpp, shared with the
// lockstep run); `nav` is written by the I/O thread (CoreLink).
exec::Status FlightCore::connectRateGroups(int cpu) noexcept {
  exec::ExecConfig ec{rateGroups, exec::Threading::kSingle, false};
  ec.cpus = exec::pinAllTo(cpu);
  if (const exec::Status s = executive.configure(ec, lockstepClock); s != exec::Status::kOk) {
    return s;
  }
  exec::Executive& ex = executive;
  using exec::kTelemetry;
  return exec::firstError({
      connectGncGroups(ex, controlTask, guidanceTask,
                       {nav, rates, actuators, controlStatus, guidanceStatus}),
      ex.addTask(kTelemetry, telemetryTask),
      ex.addInput(kTelemetry, telemetryTask.controlIn),
      ex.addInput(kTelemetry, telemetryTask.guidanceIn),
      ex.addInput(kTelemetry, telemetryTask.healthIn),
      ex.addOutput(kTelemetry, telemetry),
  });
}

// ---- the core: configuration (the law, the table service, the event log) --

int FlightCore::configureGnc(const FlightOptions& o) noexcept {
  gnc::DlsParams d = o.dls;
  d.rateLimit = o.table.limits.jointRateCmd;
  if (o.model == nullptr || dlsLaw.configure(*o.model, d) != gnc::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: DLS guidance: bad model\n");
    return 2;
  }
  const ControlConfig cc{
      o.model,  o.table.gains, o.table.limits, exec::kMinorFrameS, o.table.navStaleLimitTicks,
      &eventLog};
  gnc::ScorerConfig sc;
  sc.thresholds = o.table.thresholds;
  sc.reward.bonusThresholds = o.table.thresholds;
  sc.controlPeriod = exec::kMinorFrameS;
  sc.ticksPerStep = rateGroups[exec::kGuidance].divisor;
  sc.stepsPerEpisode = 0x7FFFFFFF;  // flight does not end episodes; the simulator does
  sc.singularityThreshold = o.table.singularityThreshold;
  // The network's place: the network, or a test's stub law.
  gnc::GuidanceLaw* policy = o.lawOverride != nullptr ? o.lawOverride : &policyLaw;
  if (o.table.rta.enabled) {  // the guard over the policy, DLS the recovery
    gnc::RtaSetup rs;
    rs.clearance = o.table.clearance;
    rs.params = o.table.rta;
    rs.singularityThreshold = o.table.singularityThreshold;
    rs.rateLimit = o.table.limits.jointRateCmd;
    rs.stepS = exec::periodS(rateGroups[exec::kGuidance].divisor);
    rtaLaw.emplace(*policy, dlsLaw);
    if (rtaLaw->configure(*o.model, rs) != gnc::Status::kOk) {
      std::fprintf(stderr, "syncarm-fsw: run-time assurance: rta_* parameters refused\n");
      return 2;
    }
  }
  const gnc::RtaGuidance* guard = o.policy && rtaLaw ? &*rtaLaw : nullptr;  // DLS flies unguarded
  gnc::GuidanceLaw* law = guard != nullptr                       ? &*rtaLaw
                          : o.policy || o.lawOverride != nullptr ? policy
                                                                 : &dlsLaw;
  const GuidanceConfig gc{o.model, law, o.policy, &tableService, sc, &eventLog, guard};
  if (controlTask.configure(cc) != gnc::Status::kOk ||
      guidanceTask.configure(gc) != gnc::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: GNC components: bad configuration\n");
    return 2;
  }
  return 0;
}

int FlightCore::configure(const FlightOptions& o) noexcept {
  options = o;
  if (o.table.guidanceDeadlineTicks < 1 ||
      o.table.guidanceDeadlineTicks > exec::kGuidancePeriodTicks) {
    std::fprintf(stderr, "syncarm-fsw: guidance deadline %u outside 1..%u ticks\n",
                 o.table.guidanceDeadlineTicks, exec::kGuidancePeriodTicks);
    return 2;
  }
  rateGroups = exec::withPolicy(exec::flightRateGroups(o.table.guidanceDeadlineTicks),
                                exec::OverrunPolicy::kLog);
  const tables::TableService::Config tc{o.keys, o.storePath, &tableEvents};
  if (tableService.configure(tc) != tables::TableStatus::kOk) {
    std::fprintf(stderr, "syncarm-fsw: table service: no trusted key or bad store path\n");
    return 2;
  }
  const tables::TableStatus boot = tableService.boot();
  std::fprintf(stderr, "syncarm-fsw: boot image: %s (active version %u)\n", tables::toString(boot),
               tableService.activeVersion());
  if (const int rc = configureGnc(o); rc != 0) return rc;
  if (connectRateGroups(o.cpu) != exec::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: executive configuration refused (see its events)\n");
    return 2;
  }
  return 0;
}

// ---- the edge -------------------------------------------------------------

FlightTopology::FlightTopology() noexcept
    : navInput(core.eventLog),
      telecommandInput(core.executive, core.tableService, core.eventLog),
      coreLink({.rateGroups = core.rateGroups,
                .clock = core.lockstepClock,
                .executive = core.executive,
                .nav = core.nav,
                .actuators = core.actuators,
                .controlStatus = core.controlStatus,
                .guidanceStatus = core.guidanceStatus,
                .telemetry = core.telemetry,
                .navInput = navInput,
                .telecommandInput = telecommandInput}),
      loop({.core = coreLink,
            .dds = dds,
            .navInput = navInput,
            .commandOutput = commandOutput,
            .telemetryOutput = telemetryOutput,
            .telecommandInput = telecommandInput}) {}

// The CAN port (CAN-over-UDP on 127.0.0.1, or SocketCAN), the CANopen master
// on it and the joint bus over the master. Returns 0 or 3 (message on stderr).
int FlightTopology::openCanBus(const JointBusOptions& b) noexcept {
  can::CanPort* port = nullptr;
  can::Status s;
  if (b.canUdp) {
    s = canUdp.open("127.0.0.1", b.canLocalPort, b.canRemotePort);
    if (s == can::Status::kOk) s = canUdp.setTxBatching(true);  // a tick's frames: 1 datagram
    if (s == can::Status::kOk) s = canUdp.setRxSpin(b.rxSpinUs);
    port = &canUdp;
  } else {
    s = canSocket.open(b.canIf);
    port = &canSocket;
  }
  if (s != can::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: CAN %s open failed: %s (%s)%s\n",
                 b.canUdp ? "CAN-over-UDP" : b.canIf, can::toString(s),
                 std::strerror(port->stats().lastErrno),
                 b.canUdp ? "" : "; without CAN in the kernel use --can-transport udp");
    return 3;
  }
  canMaster.emplace(*port);
  canJointBus.emplace(*canMaster, b.tpdoWaitUs);
  jointBus = &*canJointBus;
  return 0;
}

// Every DDS entity, in the ICD's order (docs/icd/dds.md), each edge
// component given the domain, its topics and the joint bus in use.
bool FlightTopology::connectEdge(const FlightOptions& o) noexcept {
  // Joint states beyond the controller's URDF limits: HOLD (docs/icd/inputs.md).
  if (o.model != nullptr) {
    ddsJointBus.setRange(jointRangeOf(*o.model), io::BadSample::kAnswerFaulted);
  }
  return dds.prepare(o.domainId, &core.eventLog) == io::IoStatus::kOk &&
         dds.setSpin(o.ioSpinNs) == io::IoStatus::kOk && topics.create(dds) == io::IoStatus::kOk &&
         navInput.prepare(dds, topics, o.runId, *jointBus) == io::IoStatus::kOk &&
         (o.jointBus.can || ddsJointBus.prepare(dds, topics, o.runId) == io::IoStatus::kOk) &&
         commandOutput.prepare(dds, topics, o.runId, *jointBus) == io::IoStatus::kOk &&
         telecommandInput.prepare(dds, topics, o.runId) == io::IoStatus::kOk &&
         telemetryOutput.prepare(dds, topics, o.runId) == io::IoStatus::kOk &&
         reserveWhcNodes(o.runId);
}

// Cyclone's writer-history nodes, taken at init so that a RELIABLE write
// finds one in the freelist (fsw/io/dds_warmup.hpp). After the writers: the
// freelist lives while a writer does. On a key no flight writer uses.
bool FlightTopology::reserveWhcNodes(std::uint32_t runId) noexcept {
  syncarm_msg_BaseWrench s{};
  s.run_id = ~runId;
  return io::reserveWhcNodes(dds.participant(), topics.wrench, &s, io::kWhcNodeReserve,
                             &core.eventLog) == io::IoStatus::kOk;
}

int FlightTopology::init(const FlightOptions& o) noexcept {
  // The I/O thread first: every thread created after it (Cyclone's too)
  // inherits the pin; the executive pins its own (ExecConfig::cpus).
  if (o.cpu != exec::kAnyCpu && (!exec::cpuAllowed(o.cpu) || exec::pinSelf(o.cpu) != 0)) {
    std::fprintf(stderr, "syncarm-fsw: cannot pin to CPU %d (not in this process's mask)\n", o.cpu);
    return 2;
  }
  if (o.jointBus.can) {
    if (const int rc = openCanBus(o.jointBus); rc != 0) return rc;
  }
  if (const int rc = core.configure(o); rc != 0) return rc;
  if (!connectEdge(o)) {
    std::fprintf(stderr, "syncarm-fsw: DDS set-up failed on domain %u (see Cyclone's message)\n",
                 o.domainId);
    return 3;
  }
  if (core.executive.start() != exec::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: executive start failed\n");
    return 2;
  }
  return 0;
}

int FlightTopology::run() noexcept {
  return loop.run(core.options.staleTimeoutNs);
}

}  // namespace syncarm::app
