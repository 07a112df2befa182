#pragma once
// CAN-over-UDP transport in cannelloni's wire format (cannelloni_codec.hpp),
// for hosts whose kernel has no CAN. Point to point: the port binds a local
// UDP address and sends to one peer (another UdpCanPort, or cannelloni
// bridging to a real bus: `cannelloni -I can0 -R <our ip> -r <our port> -l <its port>
// -t 100`; without -t cannelloni holds frames up to 100 ms, docs/icd/can.md).
// One frame per datagram on send by default; with setTxBatching(true),
// send() queues and flush() sends the queue as one datagram (as cannelloni
// itself batches), so a tick's frames cost one wake-up of the peer, not 8.
// Receive accepts any packet the format allows, up to the UDP maximum
// (65,507 bytes: up to 13,100 frames): the datagram is checked whole, kept in
// one static buffer and handed out frame by frame, so no frame of it is lost.
// CAN FD frames in it are skipped one by one (kUnsupported, counted).
// Acceptance filters are applied in software with CAN_RAW_FILTER semantics.

#include <array>
#include <cstdint>

#include "fsw/can/can_port.hpp"
#include "fsw/can/cannelloni_codec.hpp"

namespace syncarm::can {

/// Frames one flush() may carry (a full queue is sent by send() itself).
inline constexpr std::size_t kUdpTxBatch = 32;

/// A CAN-over-UDP endpoint. Construct, open(), then send/receive. No heap.
class UdpCanPort final : public CanPort {
 public:
  UdpCanPort() = default;
  ~UdpCanPort() override;
  UdpCanPort(const UdpCanPort&) = delete;
  UdpCanPort& operator=(const UdpCanPort&) = delete;

  /// Binds `localPort` on IPv4 address `ip` (dotted quad, e.g. "127.0.0.1"; 0
  /// picks a free port, see localPort()) and sends to `ip`:`remotePort`.
  /// Returns kOk, kBadArgument (bad address), kWrongState (already open), kOsError.
  Status open(const char* ip, std::uint16_t localPort, std::uint16_t remotePort) noexcept;

  /// Changes the peer's port (after both ends bound port 0). kOk, kWrongState.
  Status setRemotePort(std::uint16_t remotePort) noexcept;

  /// Batching on: send() queues, flush() transmits (one datagram). Off (the
  /// default): every send() is its own datagram. Switching off flushes.
  Status setTxBatching(bool on) noexcept;

  /// Each receive that has to wait first reads again for up to `spinUs`
  /// before it blocks in ppoll (0, the default: it blocks at once; at most
  /// kMaxRxSpinUs). Lockstep over loopback answers within tens of µs, sooner
  /// than a blocked thread is woken (docs/sil.md § Lockstep speed).
  /// Returns kOk, kBadArgument (out of range; unchanged).
  Status setRxSpin(std::int64_t spinUs) noexcept;
  static constexpr std::int64_t kMaxRxSpinUs = 1000;

  /// The bound local port (0 when not open).
  [[nodiscard]] std::uint16_t localPort() const noexcept { return m_localPort; }

  void close() noexcept;

  Status setFilters(std::span<const CanFilter> filters) noexcept override;
  Status send(const CanFrame& frame) noexcept override;
  Status flush() noexcept override;
  /// CanPort::receive; also kUnsupported (a CAN FD frame of the datagram
  /// skipped and counted in stats().unsupported; call again for the next).
  Status receive(CanFrame& out, std::int64_t timeoutUs) noexcept override;
  [[nodiscard]] BusState busState() const noexcept override { return m_state; }
  [[nodiscard]] const PortStats& stats() const noexcept override { return m_stats; }

 private:
  Status osError() noexcept;
  Status sendDatagram(std::span<const CanFrame> frames) noexcept;
  Status readDatagram(std::int64_t timeoutUs) noexcept;
  int m_fd = -1;
  std::uint32_t m_ip = 0;  // network byte order
  std::uint16_t m_localPort = 0;
  std::uint16_t m_remotePort = 0;
  std::uint8_t m_txSeq = 0;
  BusState m_state = BusState::kErrorActive;
  PortStats m_stats;
  std::array<CanFilter, kMaxFilters> m_filters{};
  std::size_t m_filterCount = 0;
  bool m_batching = false;
  std::int64_t m_rxSpinUs = 0;
  std::array<CanFrame, kUdpTxBatch> m_tx{};
  std::size_t m_txCount = 0;
  // The datagram being handed out: m_rxLeft frames from byte m_rxPos on.
  std::array<std::uint8_t, cannelloni::kMaxDatagram> m_buf{};
  std::size_t m_rxLen = 0;
  std::size_t m_rxPos = 0;
  std::size_t m_rxLeft = 0;
};

}  // namespace syncarm::can
