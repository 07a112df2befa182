// CAN-over-UDP transport. Every system call is checked.
#include "fsw/can/udp_port.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>

#include "fsw/can/fd_wait.hpp"

namespace syncarm::can {

UdpCanPort::~UdpCanPort() {
  close();
}

Status UdpCanPort::osError() noexcept {
  m_stats.lastErrno = errno;
  return Status::kOsError;
}

Status UdpCanPort::open(const char* ip, std::uint16_t localPort,
                        std::uint16_t remotePort) noexcept {
  in_addr a{};
  if (ip == nullptr || ::inet_pton(AF_INET, ip, &a) != 1) {
    return Status::kBadArgument;
  }
  if (m_fd >= 0) {
    return Status::kWrongState;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    return osError();
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr = a;
  addr.sin_port = htons(localPort);
  socklen_t len = sizeof addr;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) < 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) < 0) {
    const Status s = osError();
    (void)::close(fd);  // the error reported is the first one
    return s;
  }
  m_fd = fd;
  m_ip = a.s_addr;
  m_localPort = ntohs(addr.sin_port);
  m_remotePort = remotePort;
  return Status::kOk;
}

Status UdpCanPort::setRemotePort(std::uint16_t remotePort) noexcept {
  if (m_fd < 0) {
    return Status::kWrongState;
  }
  m_remotePort = remotePort;
  return Status::kOk;
}

void UdpCanPort::close() noexcept {
  if (m_fd >= 0) {
    (void)::close(m_fd);  // nothing useful to do on failure at teardown
    m_fd = -1;
    m_localPort = 0;
  }
}

Status UdpCanPort::setFilters(std::span<const CanFilter> filters) noexcept {
  if (filters.size() > kMaxFilters) {
    return Status::kBadArgument;
  }
  if (m_fd < 0) {
    return Status::kWrongState;
  }
  for (std::size_t i = 0; i < filters.size(); ++i) {
    m_filters[i] = filters[i];
  }
  m_filterCount = filters.size();
  return Status::kOk;
}

Status UdpCanPort::setRxSpin(std::int64_t spinUs) noexcept {
  if (spinUs < 0 || spinUs > kMaxRxSpinUs) {
    return Status::kBadArgument;
  }
  m_rxSpinUs = spinUs;
  return Status::kOk;
}

Status UdpCanPort::setTxBatching(bool on) noexcept {
  const Status s = on ? Status::kOk : flush();
  m_batching = on;
  return s;
}

Status UdpCanPort::send(const CanFrame& frame) noexcept {
  if (frame.dlc > kMaxDlc) {
    return Status::kBadArgument;
  }
  if (m_fd < 0) {
    return Status::kWrongState;
  }
  if (!m_batching) {
    return sendDatagram(std::span(&frame, 1));
  }
  m_tx[m_txCount++] = frame;
  return m_txCount == m_tx.size() ? flush() : Status::kOk;
}

Status UdpCanPort::flush() noexcept {
  if (m_txCount == 0) {
    return Status::kOk;
  }
  const std::size_t n = m_txCount;
  m_txCount = 0;  // sent or lost together, as one datagram
  return sendDatagram(std::span(m_tx.data(), n));
}

Status UdpCanPort::sendDatagram(std::span<const CanFrame> frames) noexcept {
  if (m_fd < 0) {
    return Status::kWrongState;
  }
  std::array<std::uint8_t, cannelloni::kHeaderSize + kUdpTxBatch * cannelloni::kMaxFrameSize> pkt{};
  std::size_t size = 0;
  const Status s = cannelloni::encode(frames, m_txSeq, pkt, size);
  if (s != Status::kOk) {
    return s;
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = m_ip;
  to.sin_port = htons(m_remotePort);
  const ssize_t n =
      ::sendto(m_fd, pkt.data(), size, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  if (n == static_cast<ssize_t>(size)) {
    ++m_txSeq;
    m_stats.txFrames += frames.size();
    return Status::kOk;
  }
  ++m_stats.txErrors;
  if (n >= 0) {
    m_stats.lastErrno = EMSGSIZE;
    return Status::kOsError;
  }
  m_stats.lastErrno = errno;
  // ECONNREFUSED: the peer is not bound yet (ICMP port unreachable); a CAN
  // frame nobody listens to is lost the same way, so the send counts as done.
  if (errno == ECONNREFUSED) {
    return Status::kOk;
  }
  return (errno == EAGAIN || errno == ENOBUFS) ? Status::kTimeout : Status::kOsError;
}

Status UdpCanPort::readDatagram(std::int64_t timeoutUs) noexcept {
  // MSG_TRUNC: recv returns the datagram's real length, so one larger than
  // the buffer (impossible over IPv4) is refused, not cut.
  ssize_t n = -1;
  const Status waited = readWithin(
      m_fd, timeoutUs, [&] { return ::recv(m_fd, m_buf.data(), m_buf.size(), MSG_TRUNC); }, n,
      m_rxSpinUs);
  if (waited != Status::kOk) {
    return waited == Status::kOsError ? osError() : waited;
  }
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ECONNREFUSED) {
      return Status::kTimeout;
    }
    return osError();
  }
  cannelloni::PacketInfo info;
  const std::size_t len = static_cast<std::size_t>(n);
  if (len > m_buf.size() || cannelloni::check(std::span(m_buf.data(), len), info) != Status::kOk) {
    ++m_stats.malformed;
    return Status::kMalformed;
  }
  m_rxLen = len;
  m_rxPos = cannelloni::kHeaderSize;
  m_rxLeft = info.frames;
  return Status::kOk;
}

Status UdpCanPort::receive(CanFrame& out, std::int64_t timeoutUs) noexcept {
  out = CanFrame{};
  if (m_fd < 0) {
    return Status::kWrongState;
  }
  timespec t0{};
  if (::clock_gettime(CLOCK_MONOTONIC, &t0) < 0) {
    return osError();
  }
  const std::int64_t deadlineUs = t0.tv_sec * 1000000LL + t0.tv_nsec / 1000 + timeoutUs;
  for (;;) {
    while (m_rxLeft > 0) {
      --m_rxLeft;
      CanFrame f{};
      const Status s = cannelloni::readFrame(std::span(m_buf.data(), m_rxLen), m_rxPos, f);
      if (s == Status::kUnsupported) {
        ++m_stats.unsupported;
        return s;
      }
      if (s != Status::kOk) {  // cannot happen after check(): drop the rest
        m_rxLeft = 0;
        ++m_stats.malformed;
        return Status::kMalformed;
      }
      if (f.isError()) {
        out = f;
        ++m_stats.errorFrames;
        return applyErrorFrame(f, m_state);
      }
      if (!passes(f, std::span(m_filters.data(), m_filterCount))) {
        ++m_stats.rxFiltered;
        continue;
      }
      out = f;
      ++m_stats.rxFrames;
      return Status::kOk;
    }
    const Status s = readDatagram(timeoutUs);
    if (s != Status::kOk) {
      return s;
    }
    // An empty or fully filtered datagram: wait for the rest of the timeout.
    timespec now{};
    if (::clock_gettime(CLOCK_MONOTONIC, &now) < 0) {
      return osError();
    }
    const std::int64_t left = deadlineUs - (now.tv_sec * 1000000LL + now.tv_nsec / 1000);
    timeoutUs = left > 0 ? left : 0;
  }
}

}  // namespace syncarm::can
