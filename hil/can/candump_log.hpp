#pragma once
// candump's log format (`candump -L`, read by `canplayer`, can-utils):
//   (1700000000.123456) vcan0 181#0000400000000000
//   (1700000000.123500) vcan0 080#        <- dlc 0
//   (…) vcan0 123#R                       <- remote frame; 12345678#.. is 29-bit
// Error frames have the 8-hex-digit id with the 0x20000000 bit. Ground and
// test code (parsing text): returns statuses, no exceptions. Frames and
// statuses are the flight CAN driver's (fsw/can).

#include <string_view>

#include "fsw/can/can_frame.hpp"
#include "fsw/can/can_status.hpp"

namespace syncarm::hil::candump {

using can::CanFrame;
using can::Status;

/// Parses one log line into `out` (and the interface name into `ifName`, a
/// view into `line`). Returns kOk, kMalformed.
Status parseLine(std::string_view line, CanFrame& out, std::string_view& ifName) noexcept;

/// Formats `f` as candump's `id#data` token into `buf` (>= 32 bytes) with a
/// terminating NUL. Returns the characters written (0 if `size` < 32).
std::size_t formatFrame(const CanFrame& f, char* buf, std::size_t size) noexcept;

}  // namespace syncarm::hil::candump
