#pragma once
// The project-wide event interface (STYLE §7, channel 3: bad data from outside
// is a throttled event plus a counter, never an assert).
//
// Components depend on this header only: they take an `EventSink&` at
// configure time and call report(id, severity, a0, a1). The flight
// implementation is EventLog (fixed storage, throttled, thread-safe).

#include <cstdint>

namespace syncarm::exec {

/// Event identifier. Each component owns a range of 256 ids (below) and lists
/// its ids, with the meaning of a0/a1, in its own `*_events.hpp`.
using EventId = std::uint16_t;

/// First id of each component's range.
namespace event_range {
inline constexpr EventId kExec = 0x0100;    ///< fsw/exec (exec_events.hpp)
inline constexpr EventId kModel = 0x0200;   ///< fsw/model
inline constexpr EventId kGnc = 0x0300;     ///< fsw/gnc
inline constexpr EventId kNn = 0x0400;      ///< fsw/nn
inline constexpr EventId kTables = 0x0500;  ///< fsw/tables (policy image upload)
inline constexpr EventId kIo = 0x0600;      ///< fsw/io (DDS, CAN)
inline constexpr EventId kApp = 0x0700;     ///< fsw/app
inline constexpr EventId kTest = 0x0F00;    ///< tests only
}  // namespace event_range

/// Severity, as in F Prime's event severities.
enum class Severity : std::uint8_t {
  kDiagnostic = 0,  ///< developer detail
  kActivityLo = 1,  ///< routine activity
  kActivityHi = 2,  ///< notable activity (mode changes)
  kWarningLo = 3,   ///< bad outside input, recoverable
  kWarningHi = 4,   ///< a fault with an automatic response (overrun, HOLD)
  kFatal = 5,       ///< the software cannot continue safely
};

/// One logged event.
struct Event {
  std::uint64_t tick;  ///< executive tick at which it was reported
  EventId id;          ///< see the owning component's *_events.hpp
  Severity severity;
  std::int32_t a0;  ///< first argument (meaning per id)
  std::int32_t a1;  ///< second argument (meaning per id)
};

/// Where components report events. Implementations must be callable from any
/// thread, never block for long, never allocate and never throw.
class EventSink {
 public:
  /// Reports one event with up to two integer arguments. Any thread.
  virtual void report(EventId id, Severity severity, std::int32_t a0 = 0,
                      std::int32_t a1 = 0) noexcept = 0;

 protected:
  ~EventSink() = default;
};

}  // namespace syncarm::exec
