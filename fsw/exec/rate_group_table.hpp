#pragma once
// The rate-group table (STYLE §6: "the executive is a table"; SPEC §7).
//
// One constexpr row per rate group. A group is released at ticks
// offset, offset + divisor, offset + 2 divisor, ...; its tasks run once per
// release; their outputs become visible `deadline` ticks after the release
// (logical execution time; the default deadline is the next release).
// The flight table is the one source of every rate: the guidance period
// (the agent step) and the guidance deadline D are read from it by the
// executive, the reference runner, the training env and both SIL processes.

#include <array>
#include <cstdint>
#include <span>

#include "fsw/exec/exec_config.hpp"
#include "fsw/exec/status.hpp"

namespace syncarm::exec {

/// One rate group: `{name, divisor, offset, priority, budget_us, policy, deadline}`.
struct RateGroupSpec {
  const char* name;        ///< short name for logs and telemetry (static string)
  std::uint32_t divisor;   ///< period in minor frames (ticks), >= 1
  std::uint32_t offset;    ///< first release tick, 0 <= offset < divisor (spreads load)
  int priority;            ///< SCHED_FIFO priority 1..89, unique; higher runs first
  std::uint32_t budgetUs;  ///< execution budget per release, µs; 0 < budget <= period
  OverrunPolicy policy;    ///< what an overrun or deadline miss triggers
  /// LET deadline, ticks after a release, 1..divisor: when the job's outputs
  /// become visible (and its mode request applies). 0 means divisor.
  std::uint32_t deadline = 0;
};

/// The deadline of `g` in ticks (0 stands for the divisor). Any thread.
constexpr std::uint32_t deadlineTicks(const RateGroupSpec& g) noexcept {
  return g.deadline == 0 ? g.divisor : g.deadline;
}

/// True when a table is consistent: 1..kMaxRateGroups rows, divisor >= 1,
/// offset < divisor, deadline <= divisor, 0 < budget <= deadline x minor
/// frame, priorities in 1..89 and unique, names non-null. Used by
/// static_assert and at configure time.
constexpr bool isValidTable(std::span<const RateGroupSpec> table) noexcept {
  if (table.empty() || table.size() > kMaxRateGroups) return false;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const RateGroupSpec& g = table[i];
    if (g.name == nullptr || g.divisor == 0 || g.offset >= g.divisor) return false;
    if (g.deadline > g.divisor) return false;
    const std::int64_t windowUs = static_cast<std::int64_t>(deadlineTicks(g)) * kMinorFrameNs / 1000;
    if (g.budgetUs == 0 || static_cast<std::int64_t>(g.budgetUs) > windowUs) return false;
    if (g.priority < 1 || g.priority > 89) return false;
    for (std::size_t j = 0; j < i; ++j) {
      if (table[j].priority == g.priority) return false;
    }
  }
  return true;
}

/// Index of each flight rate group in kFlightRateGroups.
enum FlightGroup : std::uint8_t { kControl = 0, kGuidance = 1, kHealth = 2, kTelemetry = 3 };

/// Guidance LET deadline D of the flight table, ticks: the command computed
/// from the observation of tick 30n drives the arm from tick 30n + D on.
inline constexpr std::uint32_t kDefaultGuidanceDeadline = 1;

/// The flight rate groups (SPEC §7) with guidance deadline `d` (1..30):
/// control every tick (100 Hz), guidance every 30 (0.3 s, the agent step),
/// health every 10, telemetry every 100. Priorities are rate-monotonic.
/// Offsets keep health and telemetry off the guidance ticks. The guidance
/// budget fits its deadline; control keeps most of its frame free.
constexpr std::array<RateGroupSpec, 4> flightRateGroups(std::uint32_t d) noexcept {
  const std::uint32_t guidanceBudgetUs = d == 1 ? 8'000 : 20'000;
  return {{
      {"control", 1, 0, 80, 2'000, OverrunPolicy::kHold, 1},
      {"guidance", 30, 0, 60, guidanceBudgetUs, OverrunPolicy::kHold, d},
      {"health", 10, 3, 70, 1'000, OverrunPolicy::kSkipNext, 10},
      {"telemetry", 100, 7, 50, 5'000, OverrunPolicy::kSkipNext, 100},
  }};
}

/// The flight table: guidance deadline kDefaultGuidanceDeadline.
inline constexpr std::array<RateGroupSpec, 4> kFlightRateGroups =
    flightRateGroups(kDefaultGuidanceDeadline);
static_assert(isValidTable(kFlightRateGroups), "flight rate-group table is inconsistent");
static_assert(isValidTable(flightRateGroups(30)), "flight table with D = 30 is inconsistent");

/// A copy of `table` with every group's overrun policy replaced by `policy`.
/// The lockstep ground runs (in-process mission, DDS and CAN SIL) use the
/// flight table with kLog: on a shared ground host an execution-time overrun
/// is the host's, and a HOLD on it would make a result depend on the load.
template <std::size_t N>
constexpr std::array<RateGroupSpec, N> withPolicy(std::array<RateGroupSpec, N> table,
                                                  OverrunPolicy policy) noexcept {
  for (RateGroupSpec& g : table) g.policy = policy;
  return table;
}

/// Ticks per agent step: the guidance group's divisor.
inline constexpr std::uint32_t kGuidancePeriodTicks = kFlightRateGroups[kGuidance].divisor;

/// Length of `ticks` minor frames of `frameS` s each, s: frameS x ticks. The
/// one formula of a period: a group's, and the agent step (the guidance
/// period) of a config that carries the control period and the ticks per step
/// (gnc::ScorerConfig, sim::EpisodeConfig). toolchain/checks/check_periods.py
/// (ctest checks_periods) fails on the product written anywhere else. Any thread.
constexpr double periodS(std::int64_t ticks, double frameS = kMinorFrameS) noexcept {
  return frameS * static_cast<double>(ticks);
}

/// Period of group `g`, s. Any thread.
constexpr double periodS(const RateGroupSpec& g) noexcept {
  return periodS(g.divisor);
}

/// The agent step of the flight table, s (0.3): its guidance period.
inline constexpr double kAgentStepS = periodS(kFlightRateGroups[kGuidance]);

/// Highest priority in a table; the tick driver runs one above it. Configure time.
constexpr int maxPriority(std::span<const RateGroupSpec> table) noexcept {
  int p = 0;
  for (const RateGroupSpec& g : table) p = g.priority > p ? g.priority : p;
  return p;
}

/// True when group `g` is released at `tick`. Any thread.
constexpr bool isReleaseTick(const RateGroupSpec& g, std::uint64_t tick) noexcept {
  return tick >= g.offset && (tick - g.offset) % g.divisor == 0;
}

/// True when a job of `g` released at `releaseTick` is due at `tick`: its
/// deadline, or a period after it for a job that missed it. Any thread.
constexpr bool isDeadlineTick(const RateGroupSpec& g, std::uint64_t releaseTick,
                              std::uint64_t tick) noexcept {
  const std::uint64_t due = releaseTick + deadlineTicks(g);
  return tick >= due && (tick - due) % g.divisor == 0;
}

}  // namespace syncarm::exec
