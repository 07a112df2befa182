#pragma once
// The tap's JSON lines (docs/icd/live.md): one object per DDS sample kept,
// and the input checks that decide which samples are kept. Pure: no DDS.
#include <cstdint>
#include <string>

#include "syncarm.h"

namespace syncarm::tap {

/// Why a sample was not passed on (counted per reason in the "tap" line).
enum class Reject : std::uint8_t {
  kNone = 0,
  kOtherRun,    ///< run_id is not the tap's --run-id (several runs may share a domain)
  kBadValue,    ///< a non-finite double, an enum out of range, a quaternion norm off by > 2 %
  kCount
};

/// "none", "command", "nav-stale", ... "rta" (Telemetry.hold_reason,
/// fsw/io/idl/syncarm.idl); "?" above 9.
const char* holdReasonName(std::uint8_t r) noexcept;
/// "primary", "recovery", "hold" (Telemetry.rta_mode); "?" above 2.
const char* rtaModeName(std::uint8_t m) noexcept;
/// "STANDBY", "SYNC", "HOLD" (fsw/exec names); "?" above 2.
const char* modeName(std::uint8_t m) noexcept;
/// "idle", "running", "done", "aborted" (EpisodeStatus.state); "?" above 3.
const char* episodeStateName(std::uint8_t s) noexcept;

Reject check(const syncarm_msg_Telemetry& t, std::uint32_t runId) noexcept;
Reject check(const syncarm_msg_EpisodeStatus& s, std::uint32_t runId) noexcept;
Reject check(const syncarm_msg_NavState& n, std::uint32_t runId) noexcept;
Reject check(const syncarm_msg_JointState& j, std::uint32_t runId) noexcept;

/// {"type":"telemetry", every field of the frame, mode/hold names, theta_deg, group names}.
std::string telemetryLine(const syncarm_msg_Telemetry& t);
/// {"type":"status", the episode status}.
std::string statusLine(const syncarm_msg_EpisodeStatus& s);
/// {"type":"state", base pose, target attitude, goal (desired EE) pose, joint angles}:
/// the 3D view's input. `j` may be of a nearby tick (joint_tick says which).
std::string stateLine(const syncarm_msg_NavState& n, const syncarm_msg_JointState& j);

}  // namespace syncarm::tap
