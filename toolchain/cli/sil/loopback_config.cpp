#include "toolchain/cli/sil/loopback_config.hpp"

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace syncarm::ground {

std::string loopbackConfigXml() {
  return "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain Id=\"any\"><General>"
         "<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General><Discovery>"
         "<ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>\n";
}

void useLoopbackConfig(const std::string& path) {
  std::ofstream(path) << loopbackConfigXml();
  if (setenv("CYCLONEDDS_URI", ("file://" + path).c_str(), 1) != 0) {
    throw std::runtime_error("setenv CYCLONEDDS_URI failed");
  }
}

}  // namespace syncarm::ground
