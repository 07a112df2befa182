#pragma once
// The rate-group table (STYLE §6: "the executive is a table"; SPEC §7).
//
// One constexpr row per rate group. A group is released at ticks
// offset, offset + divisor, offset + 2 divisor, ...; its tasks run once per
// release; their outputs become visible at the group's next release (LET).

#include <array>
#include <cstdint>
#include <span>

#include "fsw/exec/exec_config.hpp"
#include "fsw/exec/status.hpp"

namespace syncarm::exec {

/// One rate group: `{name, divisor, offset, priority, budget_us, policy}`.
struct RateGroupSpec {
  const char* name;        ///< short name for logs and telemetry (static string)
  std::uint32_t divisor;   ///< period in minor frames (ticks), >= 1
  std::uint32_t offset;    ///< first release tick, 0 <= offset < divisor (spreads load)
  int priority;            ///< SCHED_FIFO priority 1..89, unique; higher runs first
  std::uint32_t budgetUs;  ///< execution budget per release, µs; 0 < budget <= period
  OverrunPolicy policy;    ///< what an overrun or deadline miss triggers
};

/// True when a table is consistent: 1..kMaxRateGroups rows, divisor >= 1,
/// offset < divisor, 0 < budget <= divisor x minor frame, priorities in 1..89
/// and unique, names non-null. Used by static_assert and at configure time.
constexpr bool isValidTable(std::span<const RateGroupSpec> table) noexcept {
  if (table.empty() || table.size() > kMaxRateGroups) return false;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const RateGroupSpec& g = table[i];
    if (g.name == nullptr || g.divisor == 0 || g.offset >= g.divisor) return false;
    const std::int64_t periodUs = static_cast<std::int64_t>(g.divisor) * kMinorFrameNs / 1000;
    if (g.budgetUs == 0 || static_cast<std::int64_t>(g.budgetUs) > periodUs) return false;
    if (g.priority < 1 || g.priority > 89) return false;
    for (std::size_t j = 0; j < i; ++j) {
      if (table[j].priority == g.priority) return false;
    }
  }
  return true;
}

/// Index of each flight rate group in kFlightRateGroups.
enum FlightGroup : std::uint8_t { kControl = 0, kGuidance = 1, kHealth = 2, kTelemetry = 3 };

/// The flight rate groups (SPEC §7): control every tick (100 Hz), guidance
/// every 30 (0.3 s, the agent step), health every 10, telemetry every 100.
/// Priorities are rate-monotonic. Offsets keep health and telemetry off the
/// guidance ticks. Budgets leave the control group most of its frame free.
inline constexpr std::array<RateGroupSpec, 4> kFlightRateGroups{{
    {"control", 1, 0, 80, 2'000, OverrunPolicy::kHold},
    {"guidance", 30, 0, 60, 20'000, OverrunPolicy::kHold},
    {"health", 10, 3, 70, 1'000, OverrunPolicy::kSkipNext},
    {"telemetry", 100, 7, 50, 5'000, OverrunPolicy::kSkipNext},
}};
static_assert(isValidTable(kFlightRateGroups), "flight rate-group table is inconsistent");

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

}  // namespace syncarm::exec
