#include "fsw/exec/rate_group.hpp"

#include <cerrno>
#include <ctime>

#include "fsw/core/assert.hpp"

namespace syncarm::exec {

RateGroup::RateGroup() noexcept {
  pthread_mutexattr_t ma;
  SYNCARM_ASSERT(pthread_mutexattr_init(&ma) == 0);
  (void)pthread_mutexattr_setprotocol(&ma, PTHREAD_PRIO_INHERIT);
  SYNCARM_ASSERT(pthread_mutex_init(&m_mutex, &ma) == 0);
  (void)pthread_mutexattr_destroy(&ma);
  pthread_condattr_t ca;
  SYNCARM_ASSERT(pthread_condattr_init(&ca) == 0);
  // Timed waits are against CLOCK_MONOTONIC, like everything else here.
  SYNCARM_ASSERT(pthread_condattr_setclock(&ca, CLOCK_MONOTONIC) == 0);
  SYNCARM_ASSERT(pthread_cond_init(&m_goCond, &ca) == 0);
  SYNCARM_ASSERT(pthread_cond_init(&m_doneCond, &ca) == 0);
  (void)pthread_condattr_destroy(&ca);
}

RateGroup::~RateGroup() {
  stopWorker();
  (void)pthread_cond_destroy(&m_doneCond);
  (void)pthread_cond_destroy(&m_goCond);
  (void)pthread_mutex_destroy(&m_mutex);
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
  (void)pthread_mutex_lock(&m_mutex);
  m_job = JobRecord{};
  m_job.tick = tick;
  m_job.releaseIndex = m_releases++;
  m_job.nominalNs = nominalNs;
  m_job.mode = mode;
  m_done = false;
  m_active = true;
  ++m_health.releases;
  (void)pthread_mutex_unlock(&m_mutex);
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
  (void)pthread_mutex_lock(&m_mutex);
  m_done = true;
  (void)pthread_mutex_unlock(&m_mutex);
}

void RateGroup::post() noexcept {
  (void)pthread_mutex_lock(&m_mutex);
  m_go = true;
  (void)pthread_mutex_unlock(&m_mutex);
  // Signalled after the unlock (the worker rechecks m_go under the mutex, so
  // no wake-up is lost): a worker woken on another CPU then finds the mutex
  // free instead of blocking on it at once (a PI futex round trip).
  (void)pthread_cond_signal(&m_goCond);
}

bool RateGroup::waitDone(std::int64_t timeoutNs) noexcept {
  (void)pthread_mutex_lock(&m_mutex);
  if (!m_done && timeoutNs > 0) {
    const std::int64_t deadline = monotonicNs() + timeoutNs;
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline / 1'000'000'000);
    ts.tv_nsec = static_cast<long>(deadline % 1'000'000'000);
    while (!m_done) {
      if (pthread_cond_timedwait(&m_doneCond, &m_mutex, &ts) == ETIMEDOUT) break;
    }
  }
  const bool done = m_done;
  (void)pthread_mutex_unlock(&m_mutex);
  return done;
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
  for (;;) {
    (void)pthread_mutex_lock(&g.m_mutex);
    while (!g.m_go && !g.m_quit) (void)pthread_cond_wait(&g.m_goCond, &g.m_mutex);
    const bool go = g.m_go;
    g.m_go = false;
    (void)pthread_mutex_unlock(&g.m_mutex);
    if (!go) break;  // quit with no job pending
    g.execute();
    (void)pthread_mutex_lock(&g.m_mutex);
    g.m_done = true;
    (void)pthread_mutex_unlock(&g.m_mutex);
    // After the unlock, as in post(): a waiting driver wakes to a free mutex.
    (void)pthread_cond_signal(&g.m_doneCond);
  }
  return nullptr;
}

Status RateGroup::startWorker(int priority, ThreadStart& info) noexcept {
  m_quit = false;
  m_go = false;
  const Status s =
      createThread(m_thread, &RateGroup::workerMain, this, priority, m_spec.name, info);
  m_hasWorker = s == Status::kOk;
  return s;
}

void RateGroup::stopWorker() noexcept {
  if (!m_hasWorker) return;
  (void)pthread_mutex_lock(&m_mutex);
  m_quit = true;
  (void)pthread_cond_signal(&m_goCond);
  (void)pthread_mutex_unlock(&m_mutex);
  (void)pthread_join(m_thread, nullptr);
  m_hasWorker = false;
}

}  // namespace syncarm::exec
