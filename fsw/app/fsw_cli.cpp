#include "fsw/app/fsw_cli.hpp"

#include <cstdio>
#include <cstring>

#include "fsw/io/dds_endpoint.hpp"

namespace syncarm::app {
namespace {

/// Decimal digits only, value <= max.
bool parseUnsigned(const char* s, std::uint64_t max, std::uint64_t& out) noexcept {
  if (s == nullptr || *s == '\0') return false;
  std::uint64_t v = 0;
  for (const char* p = s; *p != '\0'; ++p) {
    if (*p < '0' || *p > '9') return false;
    v = v * 10 + static_cast<std::uint64_t>(*p - '0');
    if (v > max) return false;
  }
  out = v;
  return true;
}

bool is(const char* a, const char* b) noexcept { return std::strcmp(a, b) == 0; }

/// `v` is `first` (isFirst = true) or `second` (false); false for anything else.
bool oneOf(const char* v, const char* first, const char* second, bool& isFirst) noexcept {
  isFirst = is(v, first);
  return isFirst || is(v, second);
}

bool parsePorts(const char* v, FswCli& c) noexcept {
  const char* colon = std::strchr(v, ':');
  if (colon == nullptr || colon - v > 5) return false;
  char local[6] = {};
  std::memcpy(local, v, static_cast<std::size_t>(colon - v));
  std::uint64_t l = 0, r = 0;
  if (!parseUnsigned(local, 65535, l) || !parseUnsigned(colon + 1, 65535, r) || l == 0 || r == 0) {
    return false;
  }
  c.canLocalPort = static_cast<std::uint16_t>(l);
  c.canRemotePort = static_cast<std::uint16_t>(r);
  return true;
}

/// One option with its value. Returns the error, or nullptr when accepted.
const char* option(const char* a, const char* v, FswCli& c) noexcept {
  std::uint64_t n = 0;
  if (is(a, "--domain")) {
    if (!parseUnsigned(v, io::kMaxDomainId, n)) return "--domain must be 0..232";
    c.domainId = static_cast<std::uint32_t>(n);
    c.haveDomain = true;
  } else if (is(a, "--run-id")) {
    if (!parseUnsigned(v, 0xFFFFFFFFu, n)) return "--run-id must be 0..4294967295";
    c.runId = static_cast<std::uint32_t>(n);
  } else if (is(a, "--guidance")) {
    if (!oneOf(v, "policy", "dls", c.policy)) return "--guidance must be dls or policy";
  } else if (is(a, "--trust")) {
    if (c.trustCount == c.trust.size()) return "too many --trust keys";
    c.trust[c.trustCount++] = v;
  } else if (is(a, "--store")) {
    c.store = v;
  } else if (is(a, "--flight-config")) {
    c.flightConfig = v;
  } else if (is(a, "--stale-timeout-ms")) {
    if (!parseUnsigned(v, 60'000, n) || n == 0) return "--stale-timeout-ms must be 1..60000";
    c.staleTimeoutNs = static_cast<std::int64_t>(n) * 1'000'000;
  } else if (is(a, "--cpu")) {
    if (!parseUnsigned(v, 1'023, n)) return "--cpu must be 0..1023";
    c.cpu = static_cast<int>(n);
  } else if (is(a, "--io-spin-us")) {
    if (!parseUnsigned(v, 1'000, n)) return "--io-spin-us must be 0..1000";
    c.ioSpinNs = static_cast<std::int64_t>(n) * 1'000;
  } else if (is(a, "--joint-bus")) {
    if (!oneOf(v, "can", "dds", c.can)) return "--joint-bus must be dds or can";
  } else if (is(a, "--can-transport")) {
    if (!oneOf(v, "udp", "socketcan", c.canUdp)) return "--can-transport must be socketcan or udp";
  } else if (is(a, "--can-if")) {
    c.canIf = v;
  } else if (is(a, "--can-udp-ports")) {
    if (!parsePorts(v, c)) return "--can-udp-ports must be LOCAL:REMOTE (1..65535)";
  } else if (is(a, "--tpdo-wait-ms")) {
    if (!parseUnsigned(v, 60'000, n)) return "--tpdo-wait-ms must be 0..60000";
    c.tpdoWaitUs = static_cast<std::int64_t>(n) * 1000;
  } else {
    return "unknown option";
  }
  return nullptr;
}

}  // namespace

bool parseFswCli(int argc, char** argv, FswCli& out) noexcept {
  for (int i = 1; i < argc; ++i) {
    if (is(argv[i], "--help") || is(argv[i], "-h")) {
      out.help = true;
      out.error = nullptr;
      return true;
    }
  }
  int i = 1;
  while (i < argc) {
    if (is(argv[i], "--flight")) {  // the one option without a value
      out.flight = true;
      ++i;
      continue;
    }
    if (i + 1 >= argc) {
      out.error = "an option is missing its value";
      return false;
    }
    out.error = option(argv[i], argv[i + 1], out);
    if (out.error != nullptr) return false;
    i += 2;
  }
  if (!out.haveDomain) out.error = "--domain is required";
  else if (out.trustCount == 0) out.error = "at least one --trust KEY.pub is required";
  else if (out.can && out.canUdp && out.canLocalPort == 0)
    out.error = "--can-transport udp needs --can-udp-ports LOCAL:REMOTE";
  return out.error == nullptr;
}

namespace {

constexpr const char* kUsage =
    "usage: syncarm-fsw --domain D [--run-id R] [--guidance dls|policy] --trust KEY.pub "
    "[--trust KEY.pub ...]\n"
    "       [--store FILE] [--flight-config FILE] [--stale-timeout-ms MS] [--io-spin-us US] [--cpu N]\n"
    "       [--joint-bus dds|can] [--can-transport socketcan|udp] [--can-if IF]\n"
    "       [--can-udp-ports LOCAL:REMOTE] [--tpdo-wait-ms MS] [--flight]\n"
    "       syncarm-fsw --help\n"
    "--flight refuses to start when a --trust key is a committed test key "
    "(docs/key-custody.md).\n";

}  // namespace

int fswUsage(const char* why) noexcept {
  std::fprintf(stderr, "syncarm-fsw: %s\n%s", why, kUsage);
  return 2;
}

int fswHelp() noexcept {
  std::fputs(kUsage, stdout);
  return 0;
}

}  // namespace syncarm::app
