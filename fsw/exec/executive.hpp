#pragma once
// The executive (SPEC §7): a tick driver releasing the rate groups of one
// constexpr table, with LET ports, health, overrun policies, a watchdog,
// modes and the event log.
//
// Construct -> configure -> add tasks/ports -> start -> (ticks) -> stop.
// Each tick k, in the driver thread:
//   1. apply a pending mode command;
//   2. retire every group due at k: wait for (lockstep) or check (realtime)
//      its job, publish its outputs, check its budget, apply its mode request;
//      a job not done is a deadline miss (and, repeated, a watchdog trip);
//   3. release every group due at k, highest priority first: latch inputs,
//      then run inline (kSingle) or wake its thread (kPerGroup).
// Overruns are detected at the job's LET deadline (release tick + the
// group's deadline, RateGroupSpec::deadline), so detection ticks are
// deterministic in lockstep. Execution time is read
// from ExecConfig::jobTimer (null: CLOCK_MONOTONIC) so tests can declare it.

#include <pthread.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>

#include "fsw/exec/event_log.hpp"
#include "fsw/exec/exec_config.hpp"
#include "fsw/exec/job_timer.hpp"
#include "fsw/exec/mode_manager.hpp"
#include "fsw/exec/rate_group.hpp"
#include "fsw/exec/rate_group_table.hpp"
#include "fsw/exec/rt_thread.hpp"
#include "fsw/exec/time_source.hpp"

namespace syncarm::exec {

/// The CPU each executive thread runs on: pinned by the thread itself when it
/// starts (createThread, pthread_setaffinity_np), before its first tick or
/// job. kAnyCpu (the default everywhere): not pinned, the scheduler's choice.
/// A CPU outside the process's affinity mask is refused (kBadCpu, event
/// kCpuRefused). Why pin: unpinned, a woken group thread is moved to another
/// CPU and the hand-off costs several times more (docs/executive.md).
struct CpuPinning {
  int driver = kAnyCpu;  ///< the tick driver; in Threading::kSingle it runs every group
  /// Group g's worker thread (Threading::kPerGroup; unused, but still checked, in kSingle).
  std::array<int, kMaxRateGroups> groups = [] {
    std::array<int, kMaxRateGroups> a{};
    a.fill(kAnyCpu);
    return a;
  }();
};

/// Every executive thread, driver and groups, on `cpu` (what jitter.sh's
/// taskset does from outside: one CPU, priorities decide).
constexpr CpuPinning pinAllTo(int cpu) noexcept {
  CpuPinning p;
  p.driver = cpu;
  p.groups.fill(cpu);
  return p;
}

/// Configuration chosen at init.
struct ExecConfig {
  std::span<const RateGroupSpec> table{kFlightRateGroups};  ///< must outlive the executive
  Threading threading = Threading::kSingle;
  bool realtimePriority = true;  ///< ask for SCHED_FIFO (falls back when refused)
  std::int64_t lockstepWaitNs = kDefaultLockstepWaitNs;   ///< lockstep bound on a job wait
  std::uint32_t watchdogMisses = kDefaultWatchdogMisses;  ///< consecutive misses that trip it
  /// Clock of job execution times (health, budgets); must outlive the
  /// executive. nullptr (flight): CLOCK_MONOTONIC. Release jitter is always monotonic.
  const JobTimer* jobTimer = nullptr;
  CpuPinning cpus{};  ///< CPU of each thread; default: none pinned (behaviour as before)
};

/// The fixed-rate executive. Large (health histograms): give it static storage
/// or allocate it before start().
class Executive {
 public:
  /// An unconfigured executive reporting to `events`. Init time.
  explicit Executive(EventLog& events) noexcept;
  /// Stops it if running.
  ~Executive();
  Executive(const Executive&) = delete;
  Executive& operator=(const Executive&) = delete;

  /// Takes the table, threading and time source. Before start().
  /// Returns kOk, kBadConfig (invalid table or watchdogMisses 0), kWrongState
  /// (running), kBadCpu (a `cpus` entry of the driver or of a table row is not
  /// a CPU this process may use; one kCpuRefused event per such entry).
  Status configure(const ExecConfig& config, TimeSource& time) noexcept;
  /// Adds `task` to group `group`. After configure(), before start().
  /// Returns kOk, kBadConfig (no such group), kFull, kWrongState.
  Status addTask(std::size_t group, Task& task) noexcept;
  /// Latches `input` at each release of `group`. Same lifecycle and statuses as addTask.
  Status addInput(std::size_t group, InputBase& input) noexcept;
  /// Makes `group` the writer of `port` (published at its releases). Same
  /// lifecycle; also kBadConfig when the port already has a writer.
  Status addOutput(std::size_t group, PortBase& port) noexcept;
  /// Makes `port` an external input: written from outside the executive (in
  /// lockstep, the clock's thread fills `out()` between release() calls, e.g.
  /// the simulator's sensor data for tick k) and published at the start of
  /// every tick, before any retire or release, so jobs released at k latch
  /// what was written before release(k). Same lifecycle as addTask.
  /// Returns kOk, kBadConfig (port already has a writer), kFull, kWrongState.
  Status addExternalInput(PortBase& port) noexcept;

  /// Enters STANDBY, prepares the time source, starts the group threads and
  /// the driver, each pinned to its `cpus` entry. Nothing allocates after it
  /// returns. Returns kOk, kWrongState (not configured / already running),
  /// kOsError, kBadCpu (a pin refused at thread start, e.g. the CPU went
  /// offline since configure(); event kCpuRefused; nothing left running).
  Status start() noexcept;
  /// Stops the time source, joins the driver and the group threads. Any thread
  /// but a task's. Returns kOk or kWrongState (not running).
  Status stop() noexcept;

  /// Lockstep egress: waits until the job of `group` released by the last
  /// release() is done, so the external clock may read its outputs' pending
  /// values (`Port::pending()`) before release(k + 1) — e.g. the torque of
  /// tick k that the simulator applies over [k, k + 1). Tasks still see those
  /// values only at the group's LET deadline. External clock thread,
  /// between release() calls. Returns kOk; kWrongState (not running, not
  /// lockstep, or no job released yet); kStopped (not done within `timeoutNs`).
  Status waitForJob(std::size_t group, std::int64_t timeoutNs) noexcept;

  /// Asks for mode `m` (cause kCommand), applied at the start of the next
  /// tick; the latest command wins. Any thread. Returns kOk.
  Status commandMode(Mode m) noexcept;
  /// Current mode. Any thread.
  Mode mode() const noexcept { return m_modes.mode(); }
  /// Mode transitions since construction (startup included). Any thread.
  std::uint32_t modeTransitions() const noexcept { return m_modes.transitions(); }

  /// Number of rate groups. Any thread after configure().
  std::size_t groupCount() const noexcept { return m_groupCount; }
  /// Health of group `g`. Between ticks (lockstep) or after stop().
  const GroupHealth& health(std::size_t g) const noexcept;
  /// Release-jitter histogram of group `g`. Between ticks or after stop().
  const JitterHistogram& releaseJitter(std::size_t g) const noexcept;
  /// Driver wake-up jitter (tick processing start - nominal). Between ticks / after stop().
  const JitterHistogram& driverJitter() const noexcept { return m_driverJitter; }
  /// Ticks processed. Any thread.
  std::uint64_t ticks() const noexcept { return m_ticks.load(std::memory_order_acquire); }
  /// True when every thread got SCHED_FIFO. After start().
  bool realtimePriorityGranted() const noexcept { return m_fifoGranted; }
  /// Priority of the driver thread (one above the table's highest). After configure().
  int driverPriority() const noexcept { return m_driverPriority; }
  /// The executive's health, published at every tick after the retires and
  /// before the releases. Bind an Input<ExecTelemetry> to it on any group
  /// (typically telemetry). It cannot be added as a group's output.
  const Port<ExecTelemetry>& telemetryPort() const noexcept { return m_telemetry; }

 private:
  enum class State : std::uint8_t { kUnconfigured, kConfigured, kRunning };
  static void* driverMain(void* self) noexcept;
  Status startThreads() noexcept;
  void onTick(const TickRelease& rel) noexcept;
  void applyCommand() noexcept;
  void retireGroup(std::size_t g) noexcept;
  void missDeadline(std::size_t g) noexcept;
  void releaseGroup(std::size_t g, const TickRelease& rel) noexcept;
  void applyPolicy(std::size_t g, ModeCause cause) noexcept;
  void publishTelemetry(std::uint64_t tick) noexcept;
  Status checkGroup(std::size_t group) const noexcept;
  Status checkCpus(const ExecConfig& config) noexcept;
  bool pinned(int thread, int cpu, const ThreadStart& info) noexcept;

  EventLog& m_events;
  ModeManager m_modes;
  ExecConfig m_config{};
  TimeSource* m_time = nullptr;
  State m_state = State::kUnconfigured;
  std::array<RateGroup, kMaxRateGroups> m_groups;
  std::size_t m_groupCount = 0;
  std::array<std::size_t, kMaxRateGroups> m_order{};  ///< group indices by priority, highest first
  std::array<PortBase*, kMaxExternalInputs> m_external{};
  std::size_t m_externalCount = 0;
  std::array<std::size_t, kMaxRateGroups> m_inline{};  ///< kSingle: released this tick, in order
  JitterHistogram m_driverJitter{};
  Port<ExecTelemetry> m_telemetry{"exec.health"};
  std::atomic<int> m_command{-1};  ///< pending commanded Mode, or -1
  std::atomic<std::uint64_t> m_ticks{0};
  int m_driverPriority = 0;
  bool m_fifoGranted = false;
  pthread_t m_driver{};
  bool m_hasDriver = false;
};

}  // namespace syncarm::exec
