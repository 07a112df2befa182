#pragma once
// Compile-time capacities of the executive (STYLE §5). All storage is sized here.

#include <cstddef>
#include <cstdint>

namespace syncarm::exec {

/// Minor frame (one tick), ns: 10 ms, 100 Hz (SPEC §7).
inline constexpr std::int64_t kMinorFrameNs = 10'000'000;
/// Minor frame, s (0.01, correctly rounded): the control period everywhere.
inline constexpr double kMinorFrameS = static_cast<double>(kMinorFrameNs) / 1e9;

/// Most rate groups one executive holds.
inline constexpr std::size_t kMaxRateGroups = 8;
/// Most tasks per rate group.
inline constexpr std::size_t kMaxTasksPerGroup = 8;
/// Most input ports latched at one group's release.
inline constexpr std::size_t kMaxInputsPerGroup = 16;
/// Most output ports published at one group's release.
inline constexpr std::size_t kMaxOutputsPerGroup = 16;
/// Most ports written from outside the executive (lockstep: the simulator).
inline constexpr std::size_t kMaxExternalInputs = 16;

/// Events kept by the event log (ring; the oldest is overwritten when full).
inline constexpr std::size_t kEventLogCapacity = 512;
/// Distinct event ids tracked by the throttle; further ids share one slot.
inline constexpr std::size_t kThrottleSlots = 64;
/// Events of one id stored per throttle window; the rest are counted only.
inline constexpr std::uint32_t kThrottlePerWindow = 4;
/// Throttle window, ticks (1 s at 100 Hz).
inline constexpr std::uint64_t kThrottleWindowTicks = 100;

/// Release-jitter histogram: bin width, ns, and bin count (1 µs bins up to 4 ms).
inline constexpr std::int64_t kJitterBinNs = 1'000;
inline constexpr std::size_t kJitterBins = 4'000;

/// Stack of each rate-group and driver thread, bytes (locked with mlockall).
inline constexpr std::size_t kThreadStackBytes = 256 * 1024;

/// Default watchdog: this many consecutive deadline misses of one group trip it.
inline constexpr std::uint32_t kDefaultWatchdogMisses = 3;
/// Default bound on the lockstep driver's wait for a job, ns (then: deadline miss).
inline constexpr std::int64_t kDefaultLockstepWaitNs = 1'000'000'000;

}  // namespace syncarm::exec
