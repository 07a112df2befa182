#pragma once
// The command line of syncarm-fsw, parsed without exceptions or heap:
//   syncarm-fsw --domain D [--run-id R] [--guidance dls|policy] --trust KEY.pub [--trust ...]
//               [--store FILE] [--flight-config FILE] [--stale-timeout-ms MS] [--io-spin-us US] [--cpu N]
//               [--joint-bus dds|can] [--can-transport socketcan|udp] [--can-if IF]
//               [--can-udp-ports LOCAL:REMOTE] [--tpdo-wait-ms MS] [--flight]
//   syncarm-fsw --help
// Every number is checked (digits only, in range); the first problem is
// named in `error`. --flight refuses a committed test key (docs/key-custody.md).
#include <array>
#include <cstdint>

#include "fsw/nn/policy_image.hpp"

namespace syncarm::app {

struct FswCli {
  std::uint32_t domainId = 0;
  bool haveDomain = false;
  std::uint32_t runId = 1;
  bool policy = false;
  std::array<const char*, nn::TrustedKeys::kCapacity> trust{};  ///< key files, in order
  std::size_t trustCount = 0;
  const char* store = "out/fsw/policy.img";
  const char* flightConfig = nullptr;  ///< nullptr: the default table
  std::int64_t staleTimeoutNs = 250'000'000;
  int cpu = -1;  ///< --cpu N: every thread on CPU N (-1: not pinned)
  std::int64_t ioSpinNs = 0;  ///< the I/O thread's DDS waits and CAN-over-UDP receives poll this long before blocking
  bool can = false;      ///< joint bus: CAN (true) or DDS
  bool canUdp = true;    ///< CAN transport: CAN-over-UDP (true) or SocketCAN
  const char* canIf = "vcan0";
  std::uint16_t canLocalPort = 0, canRemotePort = 0;
  std::int64_t tpdoWaitUs = 2'000'000;  ///< lockstep: the sim steps before the drives answer
  bool flight = false;                  ///< --flight: refuse committed test keys
  bool help = false;                    ///< --help / -h: print the usage, exit 0
  const char* error = nullptr;          ///< why parsing failed (static string)
};

/// Parses argv into `out`. Returns false with out.error set on any problem;
/// true with out.help set (nothing else checked) when --help or -h is given.
bool parseFswCli(int argc, char** argv, FswCli& out) noexcept;

/// Prints `why` and the usage to stderr; returns exit code 2.
int fswUsage(const char* why) noexcept;

/// Prints the usage to stdout (--help); returns exit code 0.
int fswHelp() noexcept;

}  // namespace syncarm::app
