#include "tests/support/sil_slot.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "toolchain/cli/sil/joint_path.hpp"

namespace syncarm::test {
namespace {

/// True when a UDP socket can bind 127.0.0.1:port right now.
bool udpPortFree(std::uint32_t port) {
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (s < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::bind(s, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) == 0;
  ::close(s);
  return ok;
}

}  // namespace

std::string SilSlot::defaultDir() {
  return (std::filesystem::temp_directory_path() / "syncarm-sil-slots").string();
}

std::unique_ptr<SilSlot> SilSlot::claim(const std::string& dir) {
  std::filesystem::create_directories(dir);
  for (std::uint32_t d = kFirstDomain; d <= kLastDomain; ++d) {
    const std::string path = dir + "/domain-" + std::to_string(d) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) throw std::runtime_error("SilSlot: cannot open " + path);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      continue;
    }
    const std::uint32_t port = ground::canUdpPort(d);
    if (!udpPortFree(port) || !udpPortFree(port + 1)) {
      ::close(fd);  // someone outside the tests uses this domain's ports
      continue;
    }
    return std::unique_ptr<SilSlot>(new SilSlot(d, fd));
  }
  throw std::runtime_error("SilSlot: all SIL slots in " + dir + " are taken");
}

SilSlot::~SilSlot() {
  ::close(m_fd);
}

}  // namespace syncarm::test
