#include "fsw/exec/rate_group.hpp"

#include "fsw/core/assert.hpp"

namespace syncarm::exec {

RateGroup::RateGroup() noexcept = default;

RateGroup::~RateGroup() {
  stopWorker();
}

void RateGroup::init(const RateGroupSpec& spec, std::size_t index, const JobTimer* timer) noexcept {
  m_spec = spec;
  m_index = index;
  m_timer = timer;
  m_taskCount = m_inputCount = m_outputCount = 0;
  m_health = GroupHealth{};
  m_jitter = JitterHistogram{};
  m_active = false;
  m_releases = 0;
  skipNext = false;
}

Status RateGroup::addTask(Task& task) noexcept {
  if (m_taskCount == m_tasks.size()) return Status::kFull;
  m_health.tasks[m_taskCount].name = task.name();
  m_tasks[m_taskCount++] = &task;
  m_health.taskCount = m_taskCount;
  return Status::kOk;
}

Status RateGroup::addInput(InputBase& input) noexcept {
  if (m_inputCount == m_inputs.size()) return Status::kFull;
  m_inputs[m_inputCount++] = &input;
  return Status::kOk;
}

Status RateGroup::addOutput(PortBase& port) noexcept {
  if (m_outputCount == m_outputs.size()) return Status::kFull;
  m_outputs[m_outputCount++] = &port;
  return Status::kOk;
}

void RateGroup::latchInputs() noexcept {
  for (std::size_t i = 0; i < m_inputCount; ++i) m_inputs[i]->latch();
}

void RateGroup::beginJob(std::uint64_t tick, std::int64_t nominalNs, Mode mode) noexcept {
  // The previous job is done (seen through m_done) and the worker idles on
  // m_go, so the driver owns the record until post().
  m_job = JobRecord{};
  m_job.tick = tick;
  m_job.releaseIndex = m_releases++;
  m_job.nominalNs = nominalNs;
  m_job.mode = mode;
  m_done.store(0);  // nobody waits on it now: no system call
  m_active = true;
  ++m_health.releases;
}

std::int64_t RateGroup::jobNowNs() const noexcept {
  return m_timer == nullptr ? monotonicNs() : m_timer->nowNs();
}

void RateGroup::execute() noexcept {
  TaskContext ctx(m_job.tick, m_job.releaseIndex, m_job.mode);
  m_job.startNs = monotonicNs();
  // Without a job timer the start stamp doubles as the first reading: flight
  // takes exactly the clock reads it always did.
  const std::int64_t t0 = m_timer == nullptr ? m_job.startNs : m_timer->nowNs();
  std::int64_t t = t0;
  for (std::size_t i = 0; i < m_taskCount; ++i) {
    m_tasks[i]->step(ctx);
    const std::int64_t now = jobNowNs();
    m_job.taskNs[i] = now - t;
    t = now;
  }
  m_job.execNs = t - t0;
  m_job.hasModeRequest = ctx.hasModeRequest();
  m_job.requestedMode = ctx.requestedMode();
}

void RateGroup::runInline() noexcept {
  execute();
  m_done.store(1);
}

void RateGroup::post() noexcept {
  // One store; one FUTEX_WAKE as the worker waits (the condvar it replaced
  // also paid a PI unlock of the re-taken mutex, issue 30).
  m_go.store(kGo);
}

bool RateGroup::waitDone(std::int64_t timeoutNs) noexcept {
  if (m_done.load() == 0 && timeoutNs > 0) {
    const std::int64_t now = monotonicNs();
    const std::int64_t deadline =
        timeoutNs < FutexWord::kForever - now ? now + timeoutNs : FutexWord::kForever;
    (void)m_done.waitWhile(0, deadline);  // the load below decides
  }
  return m_done.load() == 1;
}

std::int64_t RateGroup::retire() noexcept {
  SYNCARM_ASSERT(m_active);
  for (std::size_t i = 0; i < m_outputCount; ++i) m_outputs[i]->publish();
  m_active = false;
  const std::int64_t execNs = m_job.execNs;
  m_health.exec.add(execNs);
  m_health.releaseJitter.add(m_job.startNs - m_job.nominalNs);
  m_jitter.add(m_job.startNs - m_job.nominalNs);
  for (std::size_t i = 0; i < m_taskCount; ++i) m_health.tasks[i].exec.add(m_job.taskNs[i]);
  ++m_health.completions;
  m_health.consecutiveMisses = 0;
  return execNs;
}

void* RateGroup::workerMain(void* self) noexcept {
  auto& g = *static_cast<RateGroup*>(self);
  // One pass per job; ends at kQuit, which stopWorker() stores only while no
  // job is posted, so a posted job always runs first.
  for (;;) {
    const std::uint32_t v = g.m_go.waitWhile(kIdle, FutexWord::kForever);
    if (v == kQuit) break;
    // kGo -> kIdle cannot fail: only the worker leaves kGo.
    const bool taken = g.m_go.compareExchange(kGo, kIdle);
    SYNCARM_ASSERT(taken);
    g.execute();
    g.m_done.store(1);  // wakes the driver only if it waits (lockstep)
  }
  return nullptr;
}

Status RateGroup::startWorker(int priority, int cpu, ThreadStart& info) noexcept {
  m_go.store(kIdle);
  const Status s =
      createThread(m_thread, &RateGroup::workerMain, this, priority, m_spec.name, info, cpu);
  m_hasWorker = s == Status::kOk;
  return s;
}

void RateGroup::stopWorker() noexcept {
  if (!m_hasWorker) return;
  // Let the worker take a posted job before it is told to quit (it runs it).
  (void)m_go.waitWhile(kGo, FutexWord::kForever);
  m_go.store(kQuit);
  const int rc = pthread_join(m_thread, nullptr);
  SYNCARM_ASSERT(rc == 0);  // EDEADLK, EINVAL, ESRCH: not our thread, a programming error
  m_hasWorker = false;
}

}  // namespace syncarm::exec
