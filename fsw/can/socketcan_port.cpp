// SocketCAN transport (PF_CAN raw socket). Every system call is checked.
#include "fsw/can/socketcan_port.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "fsw/can/fd_wait.hpp"

namespace syncarm::can {

static_assert(kEffFlag == CAN_EFF_FLAG && kRtrFlag == CAN_RTR_FLAG && kErrFlag == CAN_ERR_FLAG);
static_assert(kErrBusOff == CAN_ERR_BUSOFF && kErrCrtl == CAN_ERR_CRTL &&
              kErrRestarted == CAN_ERR_RESTARTED);
static_assert(kCrtlRxPassive == CAN_ERR_CRTL_RX_PASSIVE && kCrtlActive == CAN_ERR_CRTL_ACTIVE);

SocketCanPort::~SocketCanPort() {
  close();
}

Status SocketCanPort::osError() noexcept {
  m_stats.lastErrno = errno;
  return Status::kOsError;
}

Status SocketCanPort::open(const char* ifName) noexcept {
  if (ifName == nullptr || ifName[0] == '\0' || std::strlen(ifName) >= IFNAMSIZ) {
    return Status::kBadArgument;
  }
  if (m_fd >= 0) {
    return Status::kWrongState;
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    return osError();
  }
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, ifName, std::strlen(ifName) + 1);
  const can_err_mask_t errMask = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED;
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) < 0 ||
      ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errMask, sizeof errMask) < 0) {
    const Status s = osError();
    (void)::close(fd);  // the error being reported is the first one
    return s;
  }
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) < 0) {
    const Status s = osError();
    (void)::close(fd);  // as above
    return s;
  }
  m_fd = fd;
  m_state = BusState::kErrorActive;
  return Status::kOk;
}

void SocketCanPort::close() noexcept {
  if (m_fd >= 0) {
    (void)::close(m_fd);  // nothing useful to do on failure at teardown
    m_fd = -1;
  }
}

Status SocketCanPort::setFilters(std::span<const CanFilter> filters) noexcept {
  if (filters.size() > kMaxFilters) {
    return Status::kBadArgument;
  }
  if (m_fd < 0) {
    return Status::kWrongState;
  }
  std::array<can_filter, kMaxFilters> raw{};
  for (std::size_t i = 0; i < filters.size(); ++i) {
    raw[i].can_id = filters[i].id;
    raw[i].can_mask = filters[i].mask;
  }
  // An empty list would block everything in the kernel; we define it as "all".
  can_filter all{0, 0};
  const void* p = filters.empty() ? static_cast<const void*>(&all) : raw.data();
  const auto len =
      static_cast<socklen_t>(sizeof(can_filter) * (filters.empty() ? 1 : filters.size()));
  if (::setsockopt(m_fd, SOL_CAN_RAW, CAN_RAW_FILTER, p, len) < 0) {
    return osError();
  }
  return Status::kOk;
}

Status SocketCanPort::send(const CanFrame& frame) noexcept {
  if (frame.dlc > kMaxDlc) {
    return Status::kBadArgument;
  }
  if (m_fd < 0) {
    return Status::kWrongState;
  }
  can_frame raw{};
  raw.can_id = frame.id;
  raw.can_dlc = frame.dlc;
  std::memcpy(raw.data, frame.data.data(), frame.dlc);
  const ssize_t n = ::write(m_fd, &raw, sizeof raw);
  if (n == static_cast<ssize_t>(sizeof raw)) {
    ++m_stats.txFrames;
    return Status::kOk;
  }
  ++m_stats.txErrors;
  if (n >= 0) {
    m_stats.lastErrno = EIO;  // a short write of a CAN frame never happens; report it
    return Status::kOsError;
  }
  m_stats.lastErrno = errno;
  if (errno == EAGAIN || errno == ENOBUFS) {
    return Status::kTimeout;  // transmit queue full (a bus-off controller also fills it)
  }
  if (errno == ENETDOWN) {
    m_state = BusState::kBusOff;
    return Status::kBusOff;
  }
  return Status::kOsError;
}

Status SocketCanPort::receive(CanFrame& out, std::int64_t timeoutUs) noexcept {
  out = CanFrame{};
  if (m_fd < 0) {
    return Status::kWrongState;
  }
  can_frame raw{};
  ssize_t n = -1;
  const Status waited = readWithin(
      m_fd, timeoutUs, [&] { return ::read(m_fd, &raw, sizeof raw); }, n);
  if (waited != Status::kOk) {
    return waited == Status::kOsError ? osError() : waited;
  }
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      return Status::kTimeout;
    }
    return osError();
  }
  if (n != static_cast<ssize_t>(sizeof raw) || raw.can_dlc > kMaxDlc) {
    ++m_stats.malformed;
    return Status::kMalformed;
  }
  out.id = raw.can_id;
  out.dlc = raw.can_dlc;
  std::memcpy(out.data.data(), raw.data, raw.can_dlc);
  if (out.isError()) {
    ++m_stats.errorFrames;
    return applyErrorFrame(out, m_state);
  }
  ++m_stats.rxFrames;
  return Status::kOk;
}

}  // namespace syncarm::can
