#include "toolchain/cli/sil/joint_path.hpp"

namespace syncarm::ground {

// Below Cyclone's port ranges (7400 + 250 d + ...) and the kernel's ephemeral
// range (32768+), so neither a DDS domain nor an OS-picked port can hold it.
std::uint32_t canUdpPort(std::uint32_t domain) { return 6000 + 2 * domain; }

std::vector<std::string> fswJointArgs(const JointPath& p, std::uint32_t domain) {
  if (!p.can) return {"--joint-bus", "dds"};
  const std::uint32_t port = canUdpPort(domain);
  if (p.udp)
    return {"--joint-bus", "can", "--can-transport", "udp", "--can-udp-ports",
            std::to_string(port) + ":" + std::to_string(port + 1)};
  return {"--joint-bus", "can", "--can-transport", "socketcan", "--can-if", p.canIf};
}

std::vector<std::string> bridgeArgs(const JointPath& p, std::uint32_t domain) {
  if (!p.can) return {};
  const std::uint32_t port = canUdpPort(domain);
  std::vector<std::string> a = {"--domain", std::to_string(domain)};
  if (p.udp) {
    a.insert(a.end(), {"--can-transport", "udp", "--can-udp-ports",
                       std::to_string(port + 1) + ":" + std::to_string(port)});
  } else {
    a.insert(a.end(), {"--can-transport", "socketcan", "--can-if", p.canIf});
  }
  a.insert(a.end(), p.bridgeExtra.begin(), p.bridgeExtra.end());
  return a;
}

std::string describe(const JointPath& p) {
  if (!p.can) return "DDS";
  return p.udp ? "CAN-over-UDP" : "SocketCAN " + p.canIf;
}

}  // namespace syncarm::ground
