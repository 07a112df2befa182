// The flight table loader: POSIX read into a stack buffer, one pass over the
// lines, every key checked against its row of kKeys.
#include "fsw/config/flight_config.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <system_error>

#include "fsw/core/units.hpp"
#include "fsw/exec/rate_group_table.hpp"

namespace syncarm::config {
namespace {

using S = FlightConfigStatus;

/// deg -> rad, the same product the simulator's loaders always used.
constexpr double kDeg = core::kRadPerDeg;

enum class Kind : std::uint8_t { kReal, kDegrees, kTicks, kPath };

/// Index of each key in kKeys.
enum Key : std::uint8_t {
  kBaseKp,
  kBaseKd,
  kArmKp,
  kArmKd,
  kBaseTorque,
  kBaseForce,
  kJointTorque,
  kJointRate,
  kSuccessPosition,
  kSuccessAngle,
  kSuccessHold,
  kSingularity,
  kNavStale,
  kGuidanceDeadline,
  kUrdf,
  kKeyCount
};

/// One key: its name, kind, and the largest value allowed (every value must
/// be > 0; a tick count >= 1). Units are the file's (degrees where named).
struct KeySpec {
  const char* name;
  Kind kind;
  double max;
  bool required;
};

constexpr std::array<KeySpec, kKeyCount> kKeys{{
    {"base_kp", Kind::kReal, 100.0, true},
    {"base_kd", Kind::kReal, 100.0, true},
    {"arm_kp", Kind::kReal, 100.0, true},
    {"arm_kd", Kind::kReal, 100.0, true},
    {"base_torque_max_Nm", Kind::kReal, 1000.0, true},
    {"base_force_max_N", Kind::kReal, 1000.0, true},
    // The drives' RPDO1 torque is int32 µN m (fsw/canopen/canopen_defs.hpp): < 2147 N m.
    {"joint_torque_max_Nm", Kind::kReal, 2000.0, true},
    // SPEC §3 caps the command at 3 deg/s (the policy image's action scale too).
    {"joint_rate_cmd_max_deg_s", Kind::kDegrees, 3.0, true},
    {"success_position_m", Kind::kReal, 1.0, true},
    {"success_angle_deg", Kind::kDegrees, 180.0, true},
    {"success_hold_s", Kind::kReal, 420.0, true},  // one episode (SPEC §4)
    {"singularity_threshold", Kind::kReal, 1.0, true},
    {"nav_stale_limit_ticks", Kind::kTicks, 100.0, true},
    {"guidance_deadline_ticks", Kind::kTicks, static_cast<double>(exec::kGuidancePeriodTicks),
     false},
    {"urdf", Kind::kPath, 0.0, true},
}};

FlightConfig zeroed() noexcept {
  FlightConfig c;
  c.gains = {0.0, 0.0, 0.0, 0.0};
  c.limits = {0.0, 0.0, 0.0, 0.0};
  c.thresholds = {0.0, 0.0, 0.0};
  return c;
}

int findKey(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kKeys.size(); ++i) {
    if (name == kKeys[i].name) return static_cast<int>(i);
  }
  return -1;
}

bool isBlank(char ch) noexcept {
  return ch == ' ' || ch == '\t';
}

/// Splits `line` into at most 3 tokens (3 meaning "too many"); a token that
/// starts with '#' ends the line. Returns the token count.
std::size_t tokenize(std::string_view line, std::array<std::string_view, 3>& tok) noexcept {
  std::size_t count = 0;
  std::size_t i = 0;
  while (count < tok.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    if (i == line.size() || line[i] == '#') break;
    const std::size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    tok[count++] = std::string_view(line.data() + start, i - start);
  }
  return count;
}

/// A decimal number (std::from_chars: no leading '+', no hex), checked
/// against the key's rules.
S parseValue(const KeySpec& k, std::string_view v, double& x) noexcept {
  x = 0.0;
  const char* end = v.data() + v.size();
  const std::from_chars_result r = std::from_chars(v.data(), end, x);
  if (r.ec == std::errc::result_out_of_range) return S::kOutOfRange;
  if (r.ec != std::errc{} || r.ptr != end) return S::kNotANumber;
  if (!std::isfinite(x)) return S::kNonFinite;
  if (!(x > 0.0)) return S::kWrongSign;
  if (x > k.max) return S::kOutOfRange;
  if (k.kind == Kind::kTicks && x != std::floor(x)) return S::kNotAnInteger;
  return S::kOk;
}

void store(Key k, double x, FlightConfig& c) noexcept {
  switch (k) {
    case kBaseKp:
      c.gains.baseKp = x;
      break;
    case kBaseKd:
      c.gains.baseKd = x;
      break;
    case kArmKp:
      c.gains.armKp = x;
      break;
    case kArmKd:
      c.gains.armKd = x;
      break;
    case kBaseTorque:
      c.limits.baseTorque = x;
      break;
    case kBaseForce:
      c.limits.baseForce = x;
      break;
    case kJointTorque:
      c.limits.jointTorque = x;
      break;
    case kJointRate:
      c.limits.jointRateCmd = x * kDeg;
      break;
    case kSuccessPosition:
      c.thresholds.position = x;
      break;
    case kSuccessAngle:
      c.thresholds.angle = x * kDeg;
      break;
    case kSuccessHold:
      c.thresholds.hold = x;
      break;
    case kSingularity:
      c.singularityThreshold = x;
      break;
    case kNavStale:
      c.navStaleLimitTicks = static_cast<std::uint32_t>(x);
      break;
    case kGuidanceDeadline:
      c.guidanceDeadlineTicks = static_cast<std::uint32_t>(x);
      break;
    case kUrdf:
    case kKeyCount:
      break;  // not numbers
  }
}

/// `v` as is when absolute (or no base folder), else baseDir/v.
S storePath(std::string_view baseDir, std::string_view v,
            std::array<char, kMaxPathSize>& out) noexcept {
  std::size_t n = 0;
  auto put = [&](std::string_view s) noexcept {
    if (n + s.size() >= out.size()) return false;  // keep room for the NUL
    std::memcpy(out.data() + n, s.data(), s.size());
    n += s.size();
    return true;
  };
  bool fits = true;
  if (v.front() != '/' && !baseDir.empty()) {
    fits = put(baseDir) && (baseDir.back() == '/' || put("/"));
  }
  fits = fits && put(v);
  if (!fits) {
    out.fill('\0');
    return S::kPathTooLong;
  }
  out[n] = '\0';
  return S::kOk;
}

FlightConfigResult parseLine(std::string_view line, std::uint32_t n, std::string_view baseDir,
                             std::array<bool, kKeyCount>& seen, FlightConfig& c) noexcept {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.size() > kMaxLineSize) return {S::kLineTooLong, n, nullptr, 0};
  std::array<std::string_view, 3> tok{};
  const std::size_t count = tokenize(line, tok);
  if (count == 0) return {};
  const int k = findKey(tok[0]);
  const char* name = k >= 0 ? kKeys[static_cast<std::size_t>(k)].name : nullptr;
  if (count != 2) return {S::kSyntax, n, name, 0};
  if (k < 0) return {S::kUnknownKey, n, nullptr, 0};
  const KeySpec& spec = kKeys[static_cast<std::size_t>(k)];
  if (seen[static_cast<std::size_t>(k)]) return {S::kDuplicateKey, n, name, 0};
  seen[static_cast<std::size_t>(k)] = true;
  S s = S::kOk;
  if (spec.kind == Kind::kPath) {
    s = storePath(baseDir, tok[1], c.urdfPath);
  } else {
    double x = 0.0;
    s = parseValue(spec, tok[1], x);
    if (s == S::kOk) store(static_cast<Key>(k), x, c);
  }
  if (s != S::kOk) return {s, n, name, 0};
  return {};
}

/// Reads the whole file into `buf` (one byte more than allowed: a full
/// buffer means the file is too large).
FlightConfigResult readFile(const char* path, std::array<char, kMaxFileSize + 1>& buf,
                            std::size_t& size) noexcept {
  size = 0;
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {S::kCannotOpen, 0, nullptr, errno};
  FlightConfigResult r{};
  while (size < buf.size()) {
    const ssize_t got = ::read(fd, buf.data() + size, buf.size() - size);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      r = {S::kReadError, 0, nullptr, errno};
      break;
    }
    if (got == 0) break;
    size += static_cast<std::size_t>(got);
  }
  (void)::close(fd);  // read-only: nothing is lost if close fails
  if (r.ok() && size > kMaxFileSize) r = {S::kFileTooLarge, 0, nullptr, 0};
  return r;
}

const char* reason(S s) noexcept {
  switch (s) {
    case S::kOk:
      return "ok";
    case S::kBadArgument:
      return "no path given";
    case S::kCannotOpen:
      return "cannot open";
    case S::kReadError:
      return "read failed";
    case S::kFileTooLarge:
      return "file too large";
    case S::kLineTooLong:
      return "line too long";
    case S::kSyntax:
      return "expected `key value`";
    case S::kUnknownKey:
      return "unknown key";
    case S::kDuplicateKey:
      return "given twice";
    case S::kMissingKey:
      return "missing";
    case S::kNotANumber:
      return "not a decimal number";
    case S::kNonFinite:
      return "not finite";
    case S::kWrongSign:
      return "must be > 0";
    case S::kOutOfRange:
      return "out of range";
    case S::kNotAnInteger:
      return "must be a whole number of ticks";
    case S::kPathTooLong:
      return "resolved path too long";
  }
  return "unknown status";
}

}  // namespace

const char* toString(FlightConfigStatus s) noexcept {
  switch (s) {
    case S::kOk:
      return "ok";
    case S::kBadArgument:
      return "bad-argument";
    case S::kCannotOpen:
      return "cannot-open";
    case S::kReadError:
      return "read-error";
    case S::kFileTooLarge:
      return "file-too-large";
    case S::kLineTooLong:
      return "line-too-long";
    case S::kSyntax:
      return "syntax";
    case S::kUnknownKey:
      return "unknown-key";
    case S::kDuplicateKey:
      return "duplicate-key";
    case S::kMissingKey:
      return "missing-key";
    case S::kNotANumber:
      return "not-a-number";
    case S::kNonFinite:
      return "non-finite";
    case S::kWrongSign:
      return "wrong-sign";
    case S::kOutOfRange:
      return "out-of-range";
    case S::kNotAnInteger:
      return "not-an-integer";
    case S::kPathTooLong:
      return "path-too-long";
  }
  return "unknown";
}

FlightConfigResult parseFlightConfig(std::string_view text, std::string_view baseDir,
                                     FlightConfig& out) noexcept {
  out = zeroed();
  FlightConfig c = zeroed();
  c.guidanceDeadlineTicks = exec::kDefaultGuidanceDeadline;
  std::array<bool, kKeyCount> seen{};
  std::uint32_t lineNo = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++lineNo;
    const FlightConfigResult r =
        parseLine(std::string_view(text.data() + pos, end - pos), lineNo, baseDir, seen, c);
    if (!r.ok()) return r;
    pos = end + 1;
  }
  for (std::size_t i = 0; i < kKeys.size(); ++i) {
    if (kKeys[i].required && !seen[i]) return {S::kMissingKey, 0, kKeys[i].name, 0};
  }
  out = c;
  return {};
}

FlightConfigResult loadFlightConfig(const char* path, FlightConfig& out) noexcept {
  out = zeroed();
  if (path == nullptr || path[0] == '\0') return {S::kBadArgument, 0, nullptr, 0};
  std::array<char, kMaxFileSize + 1> buf;  // init-time stack, no heap
  std::size_t size = 0;
  const FlightConfigResult r = readFile(path, buf, size);
  if (!r.ok()) return r;
  const std::string_view p(path);
  const std::size_t slash = p.rfind('/');
  const std::string_view dir =
      slash == std::string_view::npos ? std::string_view{} : p.substr(0, slash == 0 ? 1 : slash);
  return parseFlightConfig(std::string_view(buf.data(), size), dir, out);
}

std::size_t describe(const FlightConfigResult& r, const char* path, char* buf,
                     std::size_t size) noexcept {
  if (buf == nullptr || size == 0) return 0;
  const char* file = path != nullptr ? path : "flight table";
  int n = 0;
  if (r.line > 0) {
    n = std::snprintf(buf, size, "%s:%u: ", file, static_cast<unsigned>(r.line));
  } else {
    n = std::snprintf(buf, size, "%s: ", file);
  }
  auto append = [&](const char* fmt, auto... args) noexcept {
    if (n >= 0 && static_cast<std::size_t>(n) < size) {
      n += std::snprintf(buf + n, size - static_cast<std::size_t>(n), fmt, args...);
    }
  };
  if (r.key != nullptr) append("%s: ", r.key);
  append("%s (%s)", reason(r.status), toString(r.status));
  const int k = r.key != nullptr ? findKey(r.key) : -1;
  if (r.status == S::kOutOfRange && k >= 0) {
    const KeySpec& spec = kKeys[static_cast<std::size_t>(k)];
    append(spec.kind == Kind::kTicks ? ", allowed 1..%g" : ", allowed (0, %g]", spec.max);
  }
  if (r.status == S::kFileTooLarge) append(", max %zu bytes", kMaxFileSize);
  if (r.status == S::kLineTooLong) append(", max %zu characters", kMaxLineSize);
  if (r.status == S::kPathTooLong) append(", max %zu characters", kMaxPathSize - 1);
  if (r.osErrno != 0) append(": %s", std::strerror(r.osErrno));
  if (n < 0) {
    buf[0] = '\0';
    return 0;
  }
  return static_cast<std::size_t>(n) < size ? static_cast<std::size_t>(n) : size - 1;
}

}  // namespace syncarm::config
