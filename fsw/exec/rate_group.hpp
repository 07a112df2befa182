#pragma once
// One rate group: its table row, tasks, LET ports, job state, worker thread
// and health. Owned and driven by the Executive; not used on its own.
//
// Job life cycle (driver thread unless noted):
//   release:  latchInputs() -> beginJob() -> post() (or runInline())
//   worker:   execute(): runs the tasks, times them      (group thread)
//             (execution time: the JobTimer, null = CLOCK_MONOTONIC; start
//             time for release jitter: always CLOCK_MONOTONIC)
//   deadline: waitDone() -> retire(): publishOutputs(), fold health
// Two FutexWords (futex_word.hpp), go and done, hand the job over and back:
// their seq_cst store/load pairs give the happens-before edges between
// driver and worker, so latches, pending buffers and the job record need no
// atomics of their own.

#include <pthread.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/exec/exec_config.hpp"
#include "fsw/exec/futex_word.hpp"
#include "fsw/exec/health.hpp"
#include "fsw/exec/job_timer.hpp"
#include "fsw/exec/port.hpp"
#include "fsw/exec/rate_group_table.hpp"
#include "fsw/exec/rt_thread.hpp"
#include "fsw/exec/task.hpp"

namespace syncarm::exec {

/// What one job did; written by whoever executes it, read by the driver once done.
struct JobRecord {
  std::uint64_t tick = 0;          ///< release tick
  std::uint64_t releaseIndex = 0;  ///< 0 for the group's first release
  std::int64_t nominalNs = 0;      ///< when the tick was due, CLOCK_MONOTONIC ns
  Mode mode = Mode::kStandby;      ///< mode latched at release
  std::int64_t startNs = 0;        ///< first task started, CLOCK_MONOTONIC ns (release jitter)
  std::int64_t execNs = 0;         ///< first task start to last task end, job-timer ns
  std::array<std::int64_t, kMaxTasksPerGroup> taskNs{};  ///< per-task execution time, job-timer ns
  bool hasModeRequest = false;                           ///< a task called requestMode
  Mode requestedMode = Mode::kStandby;
};

/// A rate group of the executive. Non-copyable; lives inside the Executive.
class RateGroup {
 public:
  RateGroup() noexcept;
  ~RateGroup();
  RateGroup(const RateGroup&) = delete;
  RateGroup& operator=(const RateGroup&) = delete;

  /// Sets the table row, index and job timer (nullptr: CLOCK_MONOTONIC; must
  /// outlive the group); clears tasks, ports and health. Configure time.
  void init(const RateGroupSpec& spec, std::size_t index, const JobTimer* timer) noexcept;
  /// Appends a task (run in insertion order). Configure time. kOk or kFull.
  Status addTask(Task& task) noexcept;
  /// Adds an input latched at each release. Configure time. kOk or kFull.
  Status addInput(InputBase& input) noexcept;
  /// Adds an output published at each retire. Configure time. kOk or kFull.
  Status addOutput(PortBase& port) noexcept;

  /// The table row. Any thread.
  const RateGroupSpec& spec() const noexcept { return m_spec; }
  /// Budget, ns. Any thread.
  std::int64_t budgetNs() const noexcept {
    return static_cast<std::int64_t>(m_spec.budgetUs) * 1000;
  }

  /// Latches every input. Driver; job not running.
  void latchInputs() noexcept;
  /// Records a new job (not yet running). Driver.
  void beginJob(std::uint64_t tick, std::int64_t nominalNs, Mode mode) noexcept;
  /// Runs the begun job in the calling thread (Threading::kSingle). Driver.
  void runInline() noexcept;
  /// Wakes the worker to run the begun job (Threading::kPerGroup). Driver.
  void post() noexcept;
  /// True once the job is done; waits up to `timeoutNs` (0: just look). Driver.
  bool waitDone(std::int64_t timeoutNs) noexcept;
  /// True while a job was released and not retired. Driver.
  bool jobActive() const noexcept { return m_active; }
  /// The last job's record; complete once waitDone() returned true. Driver.
  const JobRecord& job() const noexcept { return m_job; }
  /// Publishes outputs, folds the job into health; returns its execution
  /// time, ns. Driver; job done.
  std::int64_t retire() noexcept;

  /// Starts the worker thread at `priority` (SCHED_FIFO if permitted), on
  /// CPU `cpu` (kAnyCpu: not pinned; a refused pin is in `info`, the thread
  /// runs anyway). Start time. kOk or kOsError.
  Status startWorker(int priority, int cpu, ThreadStart& info) noexcept;
  /// Waits for the current job, then ends and joins the worker. Stop time.
  void stopWorker() noexcept;

  /// Health, driver-owned: read between ticks or after stop.
  GroupHealth& health() noexcept { return m_health; }
  const GroupHealth& health() const noexcept { return m_health; }
  /// Release-jitter histogram (job start - nominal), driver-owned like health().
  const JitterHistogram& jitter() const noexcept { return m_jitter; }

  /// Set by policy kSkipNext: the next release is skipped. Driver.
  bool skipNext = false;

 private:
  static void* workerMain(void* self) noexcept;
  void execute() noexcept;                 // the job itself: runs every task, fills m_job
  std::int64_t jobNowNs() const noexcept;  // the job timer, or CLOCK_MONOTONIC

  RateGroupSpec m_spec{};
  std::size_t m_index = 0;
  const JobTimer* m_timer = nullptr;
  std::array<Task*, kMaxTasksPerGroup> m_tasks{};
  std::size_t m_taskCount = 0;
  std::array<InputBase*, kMaxInputsPerGroup> m_inputs{};
  std::size_t m_inputCount = 0;
  std::array<PortBase*, kMaxOutputsPerGroup> m_outputs{};
  std::size_t m_outputCount = 0;

  JobRecord m_job{};
  bool m_active = false;
  std::uint64_t m_releases = 0;
  GroupHealth m_health{};
  JitterHistogram m_jitter{};

  /// Values of m_go: the worker waits while kIdle.
  static constexpr std::uint32_t kIdle = 0, kGo = 1, kQuit = 2;
  FutexWord m_go{kIdle};  ///< driver -> worker: a job is posted, or quit
  FutexWord m_done{1};    ///< worker -> driver: 1 once the begun job is done
  bool m_hasWorker = false;
  pthread_t m_thread{};
};

}  // namespace syncarm::exec
