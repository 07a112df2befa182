#pragma once
// Status codes of the CAN ports (STYLE §7-8) and the bus state they track.

#include <cstdint>

namespace syncarm::can {

/// Result of a port call. Each function lists the values it returns.
enum class [[nodiscard]] Status : std::uint8_t{
    kOk = 0,       ///< done
    kTimeout,      ///< nothing arrived / could be sent before the timeout
    kBadArgument,  ///< caller error: dlc > 8, too many filters, bad interface name
    kWrongState,   ///< port not open (open() failed or was not called)
    kOsError,      ///< a system call failed; PortStats::lastErrno says which errno
    kErrorFrame,   ///< an error frame arrived (returned in the output frame)
    kBusOff,       ///< the controller went bus-off (error frame), or send refused for it
    kMalformed,    ///< bytes from outside failed to decode (counted, dropped)
    kFull,         ///< a fixed-size queue is full; the frame was dropped (counted)
    kUnsupported,  ///< a well-formed frame this port cannot carry (CAN FD): skipped, counted
};

/// Printable name of a status, e.g. "kTimeout". Never null.
const char* toString(Status s) noexcept;

/// Error state of the CAN controller, as error frames report it (ISO 11898-1).
enum class BusState : std::uint8_t {
  kErrorActive = 0,   ///< normal
  kErrorPassive = 1,  ///< error counters above 127
  kBusOff = 2,        ///< transmit error counter above 255: the node left the bus
};

/// Counters a port keeps for telemetry. Monotonic while the port lives.
struct PortStats {
  std::uint64_t txFrames = 0;     ///< frames handed to the transport
  std::uint64_t rxFrames = 0;     ///< data frames returned by receive()
  std::uint64_t rxFiltered = 0;   ///< frames dropped by the software acceptance filter
  std::uint64_t errorFrames = 0;  ///< error frames received
  std::uint64_t malformed = 0;    ///< datagrams/frames from outside that failed to decode
  std::uint64_t unsupported = 0;  ///< well-formed frames skipped as not carried (CAN FD)
  std::uint64_t dropped = 0;      ///< frames lost to a full queue
  std::uint64_t txErrors = 0;     ///< sends that failed
  int lastErrno = 0;              ///< errno of the last failed system call (0: none)
};

}  // namespace syncarm::can
