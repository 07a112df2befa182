// The flight table loader: POSIX read into a stack buffer, one pass over the
// lines, every key checked against its row (flight_keys.hpp) and stored
// into the FlightConfig field the row names.
#include "fsw/config/flight_config.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <system_error>
#include <type_traits>

namespace syncarm::config {
namespace {

using S = FlightConfigStatus;
using Path = std::array<char, kMaxPathSize>;

/// Where a row's value lives in a FlightConfig: exactly one pointer is set.
struct Target {
  double* real = nullptr;          ///< kReal, kDegrees (SI)
  std::uint32_t* ticks = nullptr;  ///< kTicks, kCount
  Path* path = nullptr;            ///< kPath
  bool* flag = nullptr;            ///< kFlag
};

Target targetOf(double& f) noexcept {
  return {&f, nullptr, nullptr, nullptr};
}
Target targetOf(std::uint32_t& f) noexcept {
  return {nullptr, &f, nullptr, nullptr};
}
Target targetOf(Path& f) noexcept {
  return {nullptr, nullptr, &f, nullptr};
}
Target targetOf(bool& f) noexcept {
  return {nullptr, nullptr, nullptr, &f};
}

/// True when a field of type T can hold a value of type `t`.
template <class T>
constexpr bool holds(KeyType t) noexcept {
  if constexpr (std::is_same_v<T, double>) return t == KeyType::kReal || t == KeyType::kDegrees;
  if constexpr (std::is_same_v<T, std::uint32_t>) {
    return t == KeyType::kTicks || t == KeyType::kCount;
  }
  if constexpr (std::is_same_v<T, Path>) return t == KeyType::kPath;
  if constexpr (std::is_same_v<T, bool>) return t == KeyType::kFlag;
  return false;
}

// Each row's field, from the row itself: a function per row returning its Target.
#define SYNCARM_KEY_TARGET(id, name, type, max, unit, dflt, need, field, meaning) \
  [](FlightConfig& c) noexcept { return targetOf(c.field); },
constexpr std::array<Target (*)(FlightConfig&) noexcept, kFlightKeyCount> kTargets{
    {SYNCARM_FLIGHT_KEYS(SYNCARM_KEY_TARGET)}};
#undef SYNCARM_KEY_TARGET

// Each row's type fits its field's (a kTicks row fills a uint32, ...).
#define SYNCARM_KEY_CHECK(id, name, type, max, unit, dflt, need, field, meaning)           \
  static_assert(holds<std::remove_cvref_t<decltype(FlightConfig{}.field)>>(KeyType::type), \
                name ": the row's type does not fit its FlightConfig field");
SYNCARM_FLIGHT_KEYS(SYNCARM_KEY_CHECK)
#undef SYNCARM_KEY_CHECK

Target targetOf(std::size_t k, FlightConfig& c) noexcept {
  return kTargets[k](c);
}

/// A number of row `k` (file units, already checked) into its field.
void storeNumber(std::size_t k, double x, FlightConfig& c) noexcept {
  const Target t = targetOf(k, c);
  if (t.real != nullptr) *t.real = toSi(kFlightKeys[k], x);
  if (t.ticks != nullptr) *t.ticks = static_cast<std::uint32_t>(x);
  if (t.flag != nullptr) *t.flag = x != 0.0;
}

/// Every field a row fills set to zero (the output on failure).
FlightConfig zeroed() noexcept {
  FlightConfig c;
  for (std::size_t k = 0; k < kFlightKeyCount; ++k) {
    const Target t = targetOf(k, c);
    if (t.real != nullptr) *t.real = 0.0;
    if (t.ticks != nullptr) *t.ticks = 0;
    if (t.path != nullptr) t.path->fill('\0');
    if (t.flag != nullptr) *t.flag = false;
  }
  return c;
}

/// Zeroed, then every optional row's default, as if the file gave it.
FlightConfig withOptionalDefaults() noexcept {
  FlightConfig c = zeroed();
  for (std::size_t k = 0; k < kFlightKeyCount; ++k) {
    if (kFlightKeys[k].need == Need::kOptional) storeNumber(k, kFlightKeys[k].defaultValue, c);
  }
  return c;
}

int findKey(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kFlightKeys.size(); ++i) {
    if (name == kFlightKeys[i].name) return static_cast<int>(i);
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
/// against the row's rules.
S parseValue(const KeyRow& k, std::string_view v, double& x) noexcept {
  x = 0.0;
  const char* end = v.data() + v.size();
  const std::from_chars_result r = std::from_chars(v.data(), end, x);
  if (r.ec == std::errc::result_out_of_range) return S::kOutOfRange;
  if (r.ec != std::errc{} || r.ptr != end) return S::kNotANumber;
  if (!std::isfinite(x)) return S::kNonFinite;
  if (k.type == KeyType::kFlag) return x == 0.0 || x == 1.0 ? S::kOk : S::kOutOfRange;
  if (!(x > 0.0)) return S::kWrongSign;
  if (x > k.max) return S::kOutOfRange;
  const bool whole = k.type == KeyType::kTicks || k.type == KeyType::kCount;
  if (whole && x != std::floor(x)) return S::kNotAnInteger;
  return S::kOk;
}

/// `v` as is when absolute (or no base folder), else baseDir/v.
S storePath(std::string_view baseDir, std::string_view v, Path& out) noexcept {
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
                             std::array<bool, kFlightKeyCount>& seen, FlightConfig& c) noexcept {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.size() > kMaxLineSize) return {S::kLineTooLong, n, nullptr, 0};
  std::array<std::string_view, 3> tok{};
  const std::size_t count = tokenize(line, tok);
  if (count == 0) return {};
  const int found = findKey(tok[0]);
  const char* name = found >= 0 ? kFlightKeys[static_cast<std::size_t>(found)].name : nullptr;
  if (count != 2) return {S::kSyntax, n, name, 0};
  if (found < 0) return {S::kUnknownKey, n, nullptr, 0};
  const std::size_t k = static_cast<std::size_t>(found);
  if (seen[k]) return {S::kDuplicateKey, n, name, 0};
  seen[k] = true;
  S s = S::kOk;
  const Target t = targetOf(k, c);
  if (t.path != nullptr) {
    s = storePath(baseDir, tok[1], *t.path);
  } else {
    double x = 0.0;
    s = parseValue(kFlightKeys[k], tok[1], x);
    if (s == S::kOk) storeNumber(k, x, c);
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

/// A status's texts: its stable name and what it means.
struct StatusText {
  S status;
  const char* name;    ///< toString
  const char* reason;  ///< reasonText, and describe's wording
};

/// One row per status, in enum order (checked below).
constexpr std::array<StatusText, static_cast<std::size_t>(S::kPathTooLong) + 1> kStatusTexts{{
    {S::kOk, "ok", "ok"},
    {S::kBadArgument, "bad-argument", "no path given"},
    {S::kCannotOpen, "cannot-open", "cannot open"},
    {S::kReadError, "read-error", "read failed"},
    {S::kFileTooLarge, "file-too-large", "file too large"},
    {S::kLineTooLong, "line-too-long", "line too long"},
    {S::kSyntax, "syntax", "expected `key value`"},
    {S::kUnknownKey, "unknown-key", "unknown key"},
    {S::kDuplicateKey, "duplicate-key", "given twice"},
    {S::kMissingKey, "missing-key", "missing"},
    {S::kNotANumber, "not-a-number", "not a decimal number"},
    {S::kNonFinite, "non-finite", "not finite"},
    {S::kWrongSign, "wrong-sign", "must be > 0"},
    {S::kOutOfRange, "out-of-range", "out of range"},
    {S::kNotAnInteger, "not-an-integer", "must be a whole number of ticks"},
    {S::kPathTooLong, "path-too-long", "resolved path too long"},
}};

constexpr bool statusTextsInOrder() noexcept {
  for (std::size_t i = 0; i < kStatusTexts.size(); ++i) {
    if (static_cast<std::size_t>(kStatusTexts[i].status) != i) return false;
  }
  return true;
}
static_assert(statusTextsInOrder(), "kStatusTexts: one row per status, in enum order");

/// The row of `s`, nullptr for a value outside the enum.
const StatusText* textOf(S s) noexcept {
  const auto i = static_cast<std::size_t>(s);
  return i < kStatusTexts.size() ? &kStatusTexts[i] : nullptr;
}

}  // namespace

const char* toString(FlightConfigStatus s) noexcept {
  const StatusText* t = textOf(s);
  return t != nullptr ? t->name : "unknown";
}

const char* reasonText(FlightConfigStatus s) noexcept {
  const StatusText* t = textOf(s);
  return t != nullptr ? t->reason : "unknown status";
}

std::size_t rangeText(const KeyRow& r, char* buf, std::size_t size) noexcept {
  if (buf == nullptr || size == 0) return 0;
  int n = 0;
  switch (r.type) {
    case KeyType::kReal:
    case KeyType::kDegrees:
      n = std::snprintf(buf, size, "(0, %g]", r.max);
      break;
    case KeyType::kTicks:
    case KeyType::kCount:
      n = std::snprintf(buf, size, "1..%g", r.max);
      break;
    case KeyType::kFlag:
      n = std::snprintf(buf, size, "0 or 1");
      break;
    case KeyType::kPath:
      buf[0] = '\0';
      break;
  }
  if (n < 0) {
    buf[0] = '\0';
    return 0;
  }
  return static_cast<std::size_t>(n) < size ? static_cast<std::size_t>(n) : size - 1;
}

FlightConfigResult parseFlightConfig(std::string_view text, std::string_view baseDir,
                                     FlightConfig& out) noexcept {
  out = zeroed();
  FlightConfig c = withOptionalDefaults();
  std::array<bool, kFlightKeyCount> seen{};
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
  for (std::size_t i = 0; i < kFlightKeys.size(); ++i) {
    if (kFlightKeys[i].need == Need::kRequired && !seen[i]) {
      return {S::kMissingKey, 0, kFlightKeys[i].name, 0};
    }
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
  append("%s (%s)", reasonText(r.status), toString(r.status));
  const int k = r.key != nullptr ? findKey(r.key) : -1;
  if (r.status == S::kOutOfRange && k >= 0) {
    std::array<char, 32> range{};
    (void)rangeText(kFlightKeys[static_cast<std::size_t>(k)], range.data(), range.size());  // fits
    append(", allowed %s", range.data());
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
