#pragma once
// A task: one step of work run once per release of its rate group.

#include <cstdint>

#include "fsw/exec/status.hpp"

namespace syncarm::exec {

/// What a task sees of its release. Built by the executive at the release,
/// passed to every task of the job; valid during step() only.
class TaskContext {
 public:
  /// A context for release `releaseIndex` (0, 1, ...) of a group at `tick` in `mode`.
  TaskContext(std::uint64_t tick, std::uint64_t releaseIndex, Mode mode) noexcept
      : m_tick(tick), m_release(releaseIndex), m_mode(mode) {}

  /// Release tick (minor frames since start; 10 ms each).
  std::uint64_t tick() const noexcept { return m_tick; }
  /// Index of this release of the group (0 for its first).
  std::uint64_t releaseIndex() const noexcept { return m_release; }
  /// Mode latched at the release (changes take effect at tick boundaries).
  Mode mode() const noexcept { return m_mode; }
  /// Asks for a mode change; applied at this job's LET deadline
  /// (RateGroupSpec::deadline), so it is deterministic. The last request of a job wins.
  void requestMode(Mode m) noexcept {
    m_requested = m;
    m_hasRequest = true;
  }
  /// True when a task of this job called requestMode. Executive only.
  bool hasModeRequest() const noexcept { return m_hasRequest; }
  /// The requested mode (valid when hasModeRequest()). Executive only.
  Mode requestedMode() const noexcept { return m_requested; }

 private:
  std::uint64_t m_tick;
  std::uint64_t m_release;
  Mode m_mode;
  Mode m_requested = Mode::kStandby;
  bool m_hasRequest = false;
};

/// Interface of a task. A task reads only its Inputs and writes only its
/// Ports' pending buffers; it must not block on other tasks, allocate or throw.
class Task {
 public:
  /// Task name for health telemetry (static string).
  virtual const char* name() const noexcept = 0;
  /// Runs one release. Thread: its rate group's thread (or the driver in
  /// Threading::kSingle).
  virtual void step(TaskContext& ctx) noexcept = 0;

 protected:
  ~Task() = default;
};

}  // namespace syncarm::exec
