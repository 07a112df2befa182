#include "fsw/exec/executive.hpp"

#include <cstdio>
#include <cstring>

#include "fsw/core/assert.hpp"
#include "fsw/exec/exec_events.hpp"
#include "fsw/exec/rt_thread.hpp"

namespace syncarm::exec {

/// Writer index marking a port written by the executive itself.
constexpr int kExecutiveWriter = static_cast<int>(kMaxRateGroups);
/// Writer index marking a port written from outside (external input).
constexpr int kExternalWriter = static_cast<int>(kMaxRateGroups) + 1;

Executive::Executive(EventLog& events) noexcept : m_events(events), m_modes(events) {
  (void)m_telemetry.bindWriter(kExecutiveWriter);  // fresh port: cannot already have one
}

Executive::~Executive() {
  if (m_state == State::kRunning) (void)stop();  // best effort on teardown
}

Status Executive::configure(const ExecConfig& config, TimeSource& time) noexcept {
  if (m_state == State::kRunning) return Status::kWrongState;
  if (!isValidTable(config.table) || config.watchdogMisses == 0) return Status::kBadConfig;
  if (const Status s = checkCpus(config); s != Status::kOk) return s;
  m_config = config;
  m_time = &time;
  m_groupCount = config.table.size();
  for (std::size_t g = 0; g < m_groupCount; ++g) {
    m_groups[g].init(config.table[g], g, config.jobTimer);
    m_order[g] = g;
  }
  // Insertion sort by priority, highest first (at most kMaxRateGroups rows).
  for (std::size_t i = 1; i < m_groupCount; ++i) {
    for (std::size_t j = i;
         j > 0 && config.table[m_order[j]].priority > config.table[m_order[j - 1]].priority; --j) {
      const std::size_t t = m_order[j];
      m_order[j] = m_order[j - 1];
      m_order[j - 1] = t;
    }
  }
  m_driverPriority = maxPriority(config.table) + 1;
  m_state = State::kConfigured;
  return Status::kOk;
}

/// Thread index of the driver in kCpuRefused events (groups: their index).
constexpr std::int32_t kDriverThread = -1;

Status Executive::checkCpus(const ExecConfig& config) noexcept {
  Status s = Status::kOk;
  if (!cpuAllowed(config.cpus.driver)) {
    m_events.report(events::kCpuRefused, Severity::kWarningHi, kDriverThread, config.cpus.driver);
    s = Status::kBadCpu;
  }
  for (std::size_t g = 0; g < config.table.size(); ++g) {
    const int cpu = config.cpus.groups[g];
    if (cpuAllowed(cpu)) continue;
    m_events.report(events::kCpuRefused, Severity::kWarningHi, static_cast<std::int32_t>(g), cpu);
    s = Status::kBadCpu;
  }
  return s;
}

bool Executive::pinned(int thread, int cpu, const ThreadStart& info) noexcept {
  if (info.cpuErrno == 0) return true;
  const char* name = thread == kDriverThread ? "exec-driver" : m_groups[thread].spec().name;
  std::fprintf(stderr, "syncarm-exec: %s not pinned to CPU %d (%s); not started\n", name, cpu,
               std::strerror(info.cpuErrno));
  m_events.report(events::kCpuRefused, Severity::kWarningHi, thread, cpu);
  return false;
}

Status Executive::checkGroup(std::size_t group) const noexcept {
  if (m_state != State::kConfigured) return Status::kWrongState;
  return group < m_groupCount ? Status::kOk : Status::kBadConfig;
}

Status Executive::addTask(std::size_t group, Task& task) noexcept {
  const Status s = checkGroup(group);
  return s != Status::kOk ? s : m_groups[group].addTask(task);
}

Status Executive::addInput(std::size_t group, InputBase& input) noexcept {
  const Status s = checkGroup(group);
  return s != Status::kOk ? s : m_groups[group].addInput(input);
}

Status Executive::addOutput(std::size_t group, PortBase& port) noexcept {
  const Status s = checkGroup(group);
  if (s != Status::kOk) return s;
  if (port.writer() >= 0) return Status::kBadConfig;  // one writer per port
  const Status a = m_groups[group].addOutput(port);
  if (a == Status::kOk) (void)port.bindWriter(static_cast<int>(group));  // unbound: checked above
  return a;
}

Status Executive::addExternalInput(PortBase& port) noexcept {
  if (m_state != State::kConfigured) return Status::kWrongState;
  if (port.writer() >= 0) return Status::kBadConfig;
  if (m_externalCount == m_external.size()) return Status::kFull;
  (void)port.bindWriter(kExternalWriter);  // unbound: checked above
  m_external[m_externalCount++] = &port;
  return Status::kOk;
}

Status Executive::waitForJob(std::size_t group, std::int64_t timeoutNs) noexcept {
  if (m_state != State::kRunning || !m_time->isLockstep() || group >= m_groupCount) {
    return Status::kWrongState;
  }
  if (m_groups[group].health().releases == 0) return Status::kWrongState;
  return m_groups[group].waitDone(timeoutNs) ? Status::kOk : Status::kStopped;
}

Status Executive::startThreads() noexcept {
  const bool perGroup = m_config.threading == Threading::kPerGroup;
  m_fifoGranted = m_config.realtimePriority;
  ThreadStart info{};
  int refusedErrno = 0;
  for (std::size_t g = 0; perGroup && g < m_groupCount; ++g) {
    const int prio = m_config.realtimePriority ? m_groups[g].spec().priority : 0;
    const int cpu = m_config.cpus.groups[g];
    if (m_groups[g].startWorker(prio, cpu, info) != Status::kOk) return Status::kOsError;
    if (!pinned(static_cast<int>(g), cpu, info)) return Status::kBadCpu;
    if (!info.fifo) refusedErrno = info.fifoErrno;
    m_fifoGranted = m_fifoGranted && info.fifo;
  }
  const int prio = m_config.realtimePriority ? m_driverPriority : 0;
  if (createThread(m_driver, &Executive::driverMain, this, prio, "exec-driver", info,
                   m_config.cpus.driver) != Status::kOk) {
    return Status::kOsError;
  }
  m_hasDriver = true;
  if (!pinned(kDriverThread, m_config.cpus.driver, info)) return Status::kBadCpu;
  if (!info.fifo) refusedErrno = info.fifoErrno;
  m_fifoGranted = m_fifoGranted && info.fifo;
  if (m_config.realtimePriority && !m_fifoGranted) {
    // The one log line of the fallback; the event carries it to telemetry.
    std::fprintf(stderr,
                 "syncarm-exec: SCHED_FIFO not permitted (%s); rate groups run SCHED_OTHER, "
                 "release jitter is not bounded\n",
                 std::strerror(refusedErrno));
    m_events.report(events::kNoRealtimePriority, Severity::kWarningLo, refusedErrno, prio);
  }
  return Status::kOk;
}

Status Executive::start() noexcept {
  if (m_state != State::kConfigured) return Status::kWrongState;
  m_modes.reset();
  m_ticks.store(0, std::memory_order_release);
  m_command.store(-1, std::memory_order_relaxed);
  if (m_time->prepare() != Status::kOk) return Status::kOsError;
  m_state = State::kRunning;
  const Status s = startThreads();
  if (s != Status::kOk) {
    (void)stop();  // joins whatever started; the start failure is what we report
    return s;
  }
  m_events.report(events::kStarted, Severity::kActivityLo,
                  static_cast<std::int32_t>(m_config.threading), m_time->isLockstep() ? 1 : 0);
  return Status::kOk;
}

Status Executive::stop() noexcept {
  if (m_state != State::kRunning) return Status::kWrongState;
  m_time->requestStop();
  if (m_hasDriver) (void)pthread_join(m_driver, nullptr);
  m_hasDriver = false;
  for (std::size_t g = 0; g < m_groupCount; ++g) m_groups[g].stopWorker();
  m_state = State::kConfigured;
  return Status::kOk;
}

Status Executive::commandMode(Mode m) noexcept {
  m_command.store(static_cast<int>(m), std::memory_order_release);
  return Status::kOk;
}

const GroupHealth& Executive::health(std::size_t g) const noexcept {
  SYNCARM_ASSERT(g < m_groupCount);
  return m_groups[g].health();
}

const JitterHistogram& Executive::releaseJitter(std::size_t g) const noexcept {
  SYNCARM_ASSERT(g < m_groupCount);
  return m_groups[g].jitter();
}

void* Executive::driverMain(void* self) noexcept {
  auto& ex = *static_cast<Executive*>(self);
  TickRelease rel{};
  while (ex.m_time->waitNextTick(rel) == Status::kOk) {
    ex.onTick(rel);
    ex.m_time->tickDone(rel.tick);
  }
  return nullptr;
}

void Executive::applyCommand() noexcept {
  const int cmd = m_command.exchange(-1, std::memory_order_acq_rel);
  if (cmd < 0) return;
  // A refused command is logged as kModeRejected by the mode manager.
  (void)m_modes.request(static_cast<Mode>(cmd), ModeCause::kCommand);
}

void Executive::onTick(const TickRelease& rel) noexcept {
  m_driverJitter.add(monotonicNs() - rel.nominalNs);
  m_events.setTick(rel.tick);
  applyCommand();
  for (std::size_t i = 0; i < m_externalCount; ++i) m_external[i]->publish();
  // Retire before release: outputs due at k are visible to every job released at k.
  for (std::size_t g = 0; g < m_groupCount; ++g) {
    const RateGroup& grp = m_groups[g];
    if (grp.jobActive() && isDeadlineTick(grp.spec(), grp.job().tick, rel.tick)) retireGroup(g);
  }
  publishTelemetry(rel.tick);
  std::size_t inlineCount = 0;
  for (std::size_t i = 0; i < m_groupCount; ++i) {
    const std::size_t g = m_order[i];
    if (!isReleaseTick(m_groups[g].spec(), rel.tick)) continue;
    releaseGroup(g, rel);
    if (m_groups[g].jobActive() && m_config.threading == Threading::kSingle) {
      m_inline[inlineCount++] = g;
    }
  }
  for (std::size_t i = 0; i < inlineCount; ++i) m_groups[m_inline[i]].runInline();
  m_ticks.store(rel.tick + 1, std::memory_order_release);
}

void Executive::publishTelemetry(std::uint64_t tick) noexcept {
  ExecTelemetry& t = m_telemetry.out();
  const EventLogCounters c = m_events.counters();
  t.tick = tick;
  t.mode = static_cast<std::uint32_t>(m_modes.mode());
  t.groupCount = static_cast<std::uint32_t>(m_groupCount);
  t.eventsStored = static_cast<std::uint32_t>(c.stored);
  t.eventsSuppressed = static_cast<std::uint32_t>(c.suppressed);
  for (std::size_t g = 0; g < m_groupCount; ++g) t.groups[g] = toTelemetry(m_groups[g].health());
  m_telemetry.publish();
}

void Executive::retireGroup(std::size_t g) noexcept {
  RateGroup& grp = m_groups[g];
  const bool wait = m_time->isLockstep() && m_config.threading == Threading::kPerGroup;
  if (!grp.waitDone(wait ? m_config.lockstepWaitNs : 0)) {
    missDeadline(g);
    return;
  }
  const std::int64_t execNs = grp.retire();
  const JobRecord& job = grp.job();
  if (job.hasModeRequest) {
    // Refusals are logged by the mode manager; the task learns from ctx.mode().
    (void)m_modes.request(job.requestedMode, ModeCause::kTask, static_cast<std::uint16_t>(g));
  }
  if (execNs > grp.budgetNs()) {
    ++grp.health().budgetOverruns;
    m_events.report(events::kBudgetOverrun, Severity::kWarningHi, static_cast<std::int32_t>(g),
                    static_cast<std::int32_t>(execNs / 1000));
    if (grp.spec().policy == OverrunPolicy::kSkipNext) grp.skipNext = true;
    applyPolicy(g, ModeCause::kOverrun);
  }
}

void Executive::missDeadline(std::size_t g) noexcept {
  RateGroup& grp = m_groups[g];
  GroupHealth& h = grp.health();
  ++h.deadlineMisses;
  ++h.consecutiveMisses;
  m_events.report(events::kDeadlineMiss, Severity::kWarningHi, static_cast<std::int32_t>(g),
                  static_cast<std::int32_t>(grp.job().tick));
  // The release at this tick is lost anyway (the job still runs): kSkipNext has nothing more to do.
  applyPolicy(g, ModeCause::kDeadlineMiss);
  if (h.consecutiveMisses == m_config.watchdogMisses) {
    ++h.watchdogTrips;
    m_events.report(events::kWatchdog, Severity::kWarningHi, static_cast<std::int32_t>(g),
                    static_cast<std::int32_t>(h.consecutiveMisses));
    // HOLD is always an allowed target, so this cannot be refused.
    (void)m_modes.request(Mode::kHold, ModeCause::kWatchdog, static_cast<std::uint16_t>(g));
  }
}

void Executive::applyPolicy(std::size_t g, ModeCause cause) noexcept {
  if (m_groups[g].spec().policy != OverrunPolicy::kHold) return;
  // HOLD is always an allowed target, so this cannot be refused.
  (void)m_modes.request(Mode::kHold, cause, static_cast<std::uint16_t>(g));
}

void Executive::releaseGroup(std::size_t g, const TickRelease& rel) noexcept {
  RateGroup& grp = m_groups[g];
  if (grp.jobActive()) return;  // late job still running: counted as a deadline miss
  if (grp.skipNext) {
    grp.skipNext = false;
    ++grp.health().skippedReleases;
    m_events.report(events::kReleaseSkipped, Severity::kWarningLo, static_cast<std::int32_t>(g),
                    static_cast<std::int32_t>(rel.tick));
    return;
  }
  grp.latchInputs();
  grp.beginJob(rel.tick, rel.nominalNs, m_modes.mode());
  if (m_config.threading == Threading::kPerGroup) grp.post();
}

}  // namespace syncarm::exec
