#pragma once
// How the SIL's joint path runs, and the process arguments that follow from
// it (ground side: may allocate).
#include <cstdint>
#include <string>
#include <vector>

namespace syncarm::ground {

/// How the SIL's joint path runs (SPEC §8, docs/icd/can.md).
struct JointPath {
  bool can = true;             ///< through syncarm-bridge over CAN (false: DDS straight to the sim)
  bool udp = true;             ///< CAN-over-UDP on loopback (false: SocketCAN on `canIf`)
  std::string canIf = "vcan0";
  std::vector<std::string> bridgeExtra;  ///< more bridge arguments (fault injection)
};
/// syncarm-fsw's joint-bus arguments. CAN-over-UDP ports follow from the
/// domain (6000 + 2 d for the FSW, + 1 for the bridge): parallel runs never
/// share one, and they stay clear of DDS's and the kernel's ephemeral ports.
std::vector<std::string> fswJointArgs(const JointPath& p, std::uint32_t domain);
/// The FSW's CAN-over-UDP port on `domain` (the bridge's is one above).
std::uint32_t canUdpPort(std::uint32_t domain);
/// syncarm-bridge's arguments (empty when the path is DDS: no bridge runs).
std::vector<std::string> bridgeArgs(const JointPath& p, std::uint32_t domain);
/// "DDS", "CAN-over-UDP" or "SocketCAN vcan0", for logs.
std::string describe(const JointPath& p);

}  // namespace syncarm::ground
