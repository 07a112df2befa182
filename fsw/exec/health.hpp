#pragma once
// Health records of the executive: per-task execution time, per-group release
// jitter, overruns, deadline misses, skipped releases (SPEC §7).
// Written by the tick driver when it retires a job; read between ticks
// (lockstep), after stop(), or by a telemetry task through a copy.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "fsw/exec/exec_config.hpp"

namespace syncarm::exec {

/// Running min / mean / max of a duration, ns.
struct DurationStats {
  std::int64_t minNs = std::numeric_limits<std::int64_t>::max();  ///< max() while empty
  std::int64_t maxNs = 0;
  std::int64_t sumNs = 0;
  std::uint64_t count = 0;

  /// Adds one sample, ns.
  void add(std::int64_t ns) noexcept {
    minNs = ns < minNs ? ns : minNs;
    maxNs = ns > maxNs ? ns : maxNs;
    sumNs += ns;
    ++count;
  }
  /// Mean, ns (0 while empty).
  double meanNs() const noexcept {
    return count == 0 ? 0.0 : static_cast<double>(sumNs) / static_cast<double>(count);
  }
};

/// Histogram of release jitter with kJitterBinNs bins; samples past the last
/// bin land in the overflow count (the exact maximum is kept too).
class JitterHistogram {
 public:
  /// Adds one sample, ns (negative samples count as 0: early is not late).
  void add(std::int64_t ns) noexcept;
  /// Smallest value v, ns, such that at least fraction p of samples are <= v
  /// (bin upper edge; the exact max for p == 1 or in the overflow). 0 if empty.
  std::int64_t percentileNs(double p) const noexcept;
  /// Largest sample, ns.
  std::int64_t maxNs() const noexcept { return m_max; }
  /// Number of samples.
  std::uint64_t count() const noexcept { return m_count; }
  /// Samples beyond the last bin.
  std::uint64_t overflow() const noexcept { return m_overflow; }

 private:
  std::array<std::uint32_t, kJitterBins> m_bins{};
  std::uint64_t m_overflow = 0;
  std::uint64_t m_count = 0;
  std::int64_t m_max = 0;
};

/// Health of one task.
struct TaskHealth {
  const char* name = nullptr;  ///< the task's name
  DurationStats exec;          ///< execution time of its step(), ns
};

/// Health of one rate group.
struct GroupHealth {
  DurationStats exec;                   ///< execution time of whole jobs, ns
  DurationStats releaseJitter;          ///< job start - nominal release time, ns
  std::uint64_t releases = 0;           ///< jobs released
  std::uint64_t completions = 0;        ///< jobs retired done
  std::uint64_t budgetOverruns = 0;     ///< jobs done but over budget
  std::uint64_t deadlineMisses = 0;     ///< release points at which the job was not done
  std::uint64_t skippedReleases = 0;    ///< releases skipped by policy kSkipNext
  std::uint32_t consecutiveMisses = 0;  ///< current run of deadline misses
  std::uint64_t watchdogTrips = 0;      ///< times this group tripped the watchdog
  std::array<TaskHealth, kMaxTasksPerGroup> tasks{};
  std::size_t taskCount = 0;
};

/// Per-group health as published for telemetry (4-byte fields: no padding).
struct GroupTelemetry {
  std::uint32_t releases;
  std::uint32_t completions;
  std::uint32_t budgetOverruns;
  std::uint32_t deadlineMisses;
  std::uint32_t skippedReleases;
  std::uint32_t watchdogTrips;
  std::int32_t execMeanUs;   ///< mean job execution time, µs
  std::int32_t execMaxUs;    ///< max job execution time, µs
  std::int32_t jitterMaxUs;  ///< max release jitter, µs
};

/// The executive's health, published every tick on Executive::telemetryPort()
/// (a LET port whose writer is the executive itself). Trivially copyable.
struct ExecTelemetry {
  std::uint64_t tick;              ///< tick at which it was published
  std::uint32_t mode;              ///< Mode value
  std::uint32_t groupCount;        ///< valid entries in groups
  std::uint32_t eventsStored;      ///< EventLogCounters::stored (low 32 bits)
  std::uint32_t eventsSuppressed;  ///< EventLogCounters::suppressed (low 32 bits)
  std::array<GroupTelemetry, kMaxRateGroups> groups;
};

/// Folds a group's health into its telemetry record.
GroupTelemetry toTelemetry(const GroupHealth& h) noexcept;

}  // namespace syncarm::exec
