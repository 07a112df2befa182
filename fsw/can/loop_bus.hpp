#pragma once
// In-memory CAN bus for host tests: up to kLoopPorts ports on one broadcast
// medium. A frame sent on one port is queued at every other port whose
// filters pass it (like SocketCAN with loopback on and own messages off).
// Single-threaded: receive() never blocks (its timeout only documents intent).
// Fault hooks: inject any frame (error frames, garbage) and force bus-off.

#include <array>
#include <cstdint>

#include "fsw/can/can_port.hpp"

namespace syncarm::can {

inline constexpr std::size_t kLoopPorts = 16;   ///< ports per bus
inline constexpr std::size_t kLoopQueue = 512;  ///< frames queued per port

class LoopBus;

/// One port on a LoopBus; obtained from LoopBus::port(). Not copyable.
class LoopPort final : public CanPort {
 public:
  Status setFilters(std::span<const CanFilter> filters) noexcept override;
  /// Also returns kBusOff while LoopBus::setBusOff(true).
  Status send(const CanFrame& frame) noexcept override;
  Status receive(CanFrame& out, std::int64_t timeoutUs) noexcept override;
  [[nodiscard]] BusState busState() const noexcept override { return m_state; }
  [[nodiscard]] const PortStats& stats() const noexcept override { return m_stats; }

 private:
  friend class LoopBus;
  void deliver(const CanFrame& f) noexcept;
  LoopBus* m_bus = nullptr;
  std::array<CanFilter, kMaxFilters> m_filters{};
  std::size_t m_filterCount = 0;
  std::array<CanFrame, kLoopQueue> m_queue{};
  std::size_t m_head = 0;
  std::size_t m_count = 0;
  BusState m_state = BusState::kErrorActive;
  PortStats m_stats;
};

/// The medium. Lives at least as long as its ports' users.
class LoopBus {
 public:
  LoopBus();
  LoopBus(const LoopBus&) = delete;
  LoopBus& operator=(const LoopBus&) = delete;

  /// Port `i` (< kLoopPorts). Asserts on a bad index (programming error).
  LoopPort& port(std::size_t i) noexcept;

  /// Puts `f` on the bus as if sent by a port that is none of ours: every
  /// port's filters apply (error frames reach every port). Returns kOk.
  Status inject(const CanFrame& f) noexcept;

  /// While `on`, every send() returns kBusOff (a controller that left the bus).
  void setBusOff(bool on) noexcept { m_busOff = on; }

  /// Frames carried since construction (sent by ports plus injected).
  [[nodiscard]] std::uint64_t framesOnBus() const noexcept { return m_frames; }

 private:
  friend class LoopPort;
  void broadcast(const LoopPort* from, const CanFrame& f) noexcept;
  std::array<LoopPort, kLoopPorts> m_ports;
  bool m_busOff = false;
  std::uint64_t m_frames = 0;
};

}  // namespace syncarm::can
