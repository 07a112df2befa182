#pragma once
// The flight table (fsw/config/flight.cfg): what the flight process needs at
// init that is not in the URDF — controller gains (SPEC §5, Table 1),
// actuator limits (SPEC §3), success thresholds (SPEC §6), the singularity
// threshold (SPEC §4), the nav stale limit, the URDF of the controller's
// model and the guidance LET deadline (SPEC §7). The simulator reads the same
// table (sim/config), so each of these numbers is defined once.
//
// Format: plain text, one `key value` per line; `#` starts a comment where a
// token starts; blank lines are ignored; degrees at this edge (keys ending in
// _deg, _deg_s), SI inside. The keys, their ranges, units and defaults are
// the rows of fsw/config/flight_keys.hpp; every key is required except
// guidance_deadline_ticks (default exec::kDefaultGuidanceDeadline), the
// clearance monitor's margin and geometry (defaults: gnc::ClearanceGeometry)
// and the run-time assurance parameters (defaults: gnc::RtaParams).
//
// Flight rules: no heap, no exceptions; the file is read into a stack buffer
// with POSIX calls; every value is checked and the first problem is returned
// as a distinct status with its line number.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fsw/config/flight_keys.hpp"
#include "fsw/gnc/clearance_config.hpp"
#include "fsw/gnc/gnc_config.hpp"
#include "fsw/gnc/rta_config.hpp"

namespace syncarm::config {

/// Longest resolved path (URDF), bytes with the terminating NUL.
inline constexpr std::size_t kMaxPathSize = 512;
/// Longest line of the table, bytes without the newline.
inline constexpr std::size_t kMaxLineSize = 256;
/// Largest table file, bytes.
inline constexpr std::size_t kMaxFileSize = 8192;

/// Everything the flight table holds, SI units, parsed straight into the
/// GNC parameter structs (each row names its field). Default-constructed:
/// every row's default, the URDF path empty.
struct FlightConfig {
  gnc::ControllerGains gains;         ///< base/arm Kp (1/s^2), Kd (1/s)
  gnc::ActuatorLimits limits;         ///< N m, N, N m, rad/s
  gnc::SuccessThresholds thresholds;  ///< m, rad, s
  /// On sigma_min (fsw/gnc/singularity.hpp).
  double singularityThreshold = defaultSi(FlightKey::kSingularityThreshold);
  /// Ticks without fresh nav before HOLD.
  std::uint32_t navStaleLimitTicks = defaultTicks(FlightKey::kNavStaleLimit);
  /// LET deadline D of the guidance group, 1..30.
  std::uint32_t guidanceDeadlineTicks = defaultTicks(FlightKey::kGuidanceDeadline);
  /// The clearance monitor's margin and geometry, m (fsw/gnc/clearance.hpp).
  gnc::ClearanceGeometry clearance;
  /// The run-time assurance guard's switch, thresholds and timing (fsw/gnc/rta_guidance.hpp).
  gnc::RtaParams rta;
  std::array<char, kMaxPathSize> urdfPath{};  ///< NUL-terminated; relative: to the table's folder
};

/// Why a table was refused; one value per reason (STYLE §8).
enum class [[nodiscard]] FlightConfigStatus : std::uint8_t{
    kOk = 0,
    kBadArgument,   ///< null path or output
    kCannotOpen,    ///< the file does not open (FlightConfigResult::osErrno says why)
    kReadError,     ///< read() failed (osErrno)
    kFileTooLarge,  ///< more than kMaxFileSize bytes
    kLineTooLong,   ///< a line longer than kMaxLineSize
    kSyntax,        ///< not `key value`: a key without value, or extra tokens
    kUnknownKey,    ///< a key the table does not define
    kDuplicateKey,  ///< a key given twice (the line of the second)
    kMissingKey,    ///< a required key absent (line 0)
    kNotANumber,    ///< the value does not parse as a decimal number
    kNonFinite,     ///< nan or inf
    kWrongSign,     ///< zero or negative: every value but a flag's must be > 0
    kOutOfRange,    ///< outside the key's range (a flag: not 0 or 1; or a literal beyond double)
    kNotAnInteger,  ///< a tick count with a fraction
    kPathTooLong,   ///< the resolved URDF path does not fit kMaxPathSize
};

/// Short stable name of a status, e.g. "unknown-key". Never null.
const char* toString(FlightConfigStatus s) noexcept;

/// What a status means, for a reader, e.g. "unknown key". Never null.
const char* reasonText(FlightConfigStatus s) noexcept;

/// The values row `r` allows, e.g. "(0, 100]" or "1..30" ("" for a path),
/// into `buf` with a terminating NUL; returns the characters written
/// (truncated to size - 1).
std::size_t rangeText(const KeyRow& r, char* buf, std::size_t size) noexcept;

/// Outcome of a load: the status, where, and which key.
struct FlightConfigResult {
  FlightConfigStatus status = FlightConfigStatus::kOk;
  std::uint32_t line = 0;     ///< 1-based line of the offending entry; 0: file-level or missing key
  const char* key = nullptr;  ///< the key concerned (static string), nullptr when none
  int osErrno = 0;            ///< errno of kCannotOpen / kReadError
  [[nodiscard]] bool ok() const noexcept { return status == FlightConfigStatus::kOk; }
};

/// Reads and checks the table at `path`; a relative URDF path is resolved
/// against the table's folder. On kOk fills `out`; otherwise `out` is
/// zeroed. Returns every FlightConfigStatus. Init time; any thread.
FlightConfigResult loadFlightConfig(const char* path, FlightConfig& out) noexcept;

/// The same check on table text in memory; `baseDir` (may be empty) is the
/// folder a relative URDF path is resolved against. Returns every status but
/// kBadArgument, kCannotOpen, kReadError and kFileTooLarge.
FlightConfigResult parseFlightConfig(std::string_view text, std::string_view baseDir,
                                     FlightConfig& out) noexcept;

/// Writes "path:line: key: reason" (the parts that apply) into `buf` with a
/// terminating NUL; returns the characters written (truncated to size - 1).
std::size_t describe(const FlightConfigResult& r, const char* path, char* buf,
                     std::size_t size) noexcept;

}  // namespace syncarm::config
