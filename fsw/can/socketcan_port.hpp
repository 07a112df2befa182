#pragma once
// SocketCAN transport: one PF_CAN/CAN_RAW socket bound to an interface (a
// real controller or vcan). Non-blocking; receive() waits with poll().
// Error frames are enabled (CAN_RAW_ERR_FILTER: bus-off, controller, restart)
// and surfaced as kErrorFrame / kBusOff. Reference: Linux
// Documentation/networking/can.rst §4.1 (RAW sockets).

#include "fsw/can/can_port.hpp"

namespace syncarm::can {

/// A CAN_RAW socket. Construct, open(), setFilters(), then send/receive.
class SocketCanPort final : public CanPort {
 public:
  SocketCanPort() = default;
  ~SocketCanPort() override;
  SocketCanPort(const SocketCanPort&) = delete;
  SocketCanPort& operator=(const SocketCanPort&) = delete;

  /// Opens a raw socket on interface `ifName` (e.g. "vcan0"), non-blocking,
  /// error frames enabled. Returns kOk, kBadArgument (name too long or empty),
  /// kWrongState (already open), kOsError (socket/ioctl/bind/setsockopt failed;
  /// stats().lastErrno; ENODEV when the interface does not exist).
  Status open(const char* ifName) noexcept;

  /// Closes the socket (idempotent).
  void close() noexcept;

  Status setFilters(std::span<const CanFilter> filters) noexcept override;
  Status send(const CanFrame& frame) noexcept override;
  Status receive(CanFrame& out, std::int64_t timeoutUs) noexcept override;
  [[nodiscard]] BusState busState() const noexcept override { return m_state; }
  [[nodiscard]] const PortStats& stats() const noexcept override { return m_stats; }

 private:
  Status osError() noexcept;
  int m_fd = -1;
  BusState m_state = BusState::kErrorActive;
  PortStats m_stats;
};

}  // namespace syncarm::can
