#pragma once
// The one CAN port interface of the joint bus (SPEC §8). Three transports
// implement it: SocketCanPort (PF_CAN raw; real buses and vcan), UdpCanPort
// (cannelloni's CAN-over-UDP, loopback) and LoopBus::Port (in memory, tests).
// Semantics shared by all: frames are broadcast, a port never receives its
// own frames, acceptance filters work like CAN_RAW_FILTER, error frames and
// bus-off come back from receive() as statuses.

#include <cstdint>
#include <span>

#include "fsw/can/can_frame.hpp"
#include "fsw/can/can_status.hpp"

namespace syncarm::can {

/// Most acceptance filters one port holds (each node needs 3, the master 1).
inline constexpr std::size_t kMaxFilters = 16;

/// A CAN port. One thread uses a port at a time. No heap after open().
class CanPort {
 public:
  virtual ~CanPort() = default;

  /// Replaces the acceptance filters (an empty list accepts every frame).
  /// Returns kOk, kBadArgument (more than kMaxFilters), kWrongState, kOsError.
  virtual Status setFilters(std::span<const CanFilter> filters) noexcept = 0;

  /// Queues one frame for transmission without blocking.
  /// Returns kOk, kBadArgument (dlc > 8), kTimeout (transmit queue full),
  /// kBusOff (the controller is bus-off), kWrongState, kOsError.
  virtual Status send(const CanFrame& frame) noexcept = 0;

  /// Transmits what send() queued, where the transport batches frames
  /// (CAN-over-UDP with batching on: one datagram per flush). Returns kOk or
  /// send()'s statuses; a no-op returning kOk where frames go out at once.
  virtual Status flush() noexcept { return Status::kOk; }

  /// Waits up to timeoutUs microseconds (0: poll) for one frame.
  /// Returns kOk (a data frame in `out`), kErrorFrame (error frame in `out`),
  /// kBusOff (an error frame reporting bus-off, in `out`), kTimeout,
  /// kMalformed (undecodable input dropped and counted; call again),
  /// kUnsupported (a well-formed frame the port cannot carry, e.g. CAN FD in a
  /// CAN-over-UDP datagram: skipped and counted; call again), kWrongState,
  /// kOsError. `out` is zeroed first.
  virtual Status receive(CanFrame& out, std::int64_t timeoutUs) noexcept = 0;

  /// Controller state as the last error frames reported it.
  [[nodiscard]] virtual BusState busState() const noexcept = 0;

  /// Counters for telemetry.
  [[nodiscard]] virtual const PortStats& stats() const noexcept = 0;
};

/// True when `f` passes `filters` (CAN_RAW_FILTER semantics; empty: all pass).
/// Error frames are not subject to the filters (SocketCAN's err_mask does that).
[[nodiscard]] bool passes(const CanFrame& f, std::span<const CanFilter> filters) noexcept;

/// Updates `state` from an error frame; returns kBusOff when it reports bus-off,
/// else kErrorFrame. Shared by every transport so they agree.
Status applyErrorFrame(const CanFrame& f, BusState& state) noexcept;

}  // namespace syncarm::can
