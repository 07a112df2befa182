#pragma once
// Where a job's execution time is read (SPEC §7 health, budget overruns).
// Flight leaves ExecConfig::jobTimer null: CLOCK_MONOTONIC, read exactly as
// without this hook. Tests plug in a clock that tasks advance by a declared
// cost, so an overrun count is a fact of the test, not of the host's load.

#include <cstdint>

namespace syncarm::exec {

/// Source of job execution time. A job's readings (before its first task,
/// after each task) are all taken on the thread that runs the job: its group's
/// thread (Threading::kPerGroup) or the driver (Threading::kSingle).
class JobTimer {
 public:
  /// Time now, ns, on the calling thread's job clock (any origin; only
  /// differences between readings on one thread are used). Must not block.
  virtual std::int64_t nowNs() const noexcept = 0;

 protected:
  ~JobTimer() = default;
};

}  // namespace syncarm::exec
