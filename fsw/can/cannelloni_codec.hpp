#pragma once
// cannelloni's CAN-over-UDP wire format, version 2 (github mguentner/cannelloni,
// doc/udp_format.md), for classic CAN frames. Everything big-endian:
//   packet: version u8 (=2) | op code u8 (0 = DATA) | seq no u8 | count u16
//   frame:  can_id u32 (Linux canid_t, flags included) | len u8 | data[len]
// An RTR frame carries no data bytes although len is its DLC. A len with the
// MSB set marks a CAN FD frame (then a flags byte follows); we refuse those.
// Pure functions, no state, no allocation.

#include <cstddef>
#include <cstdint>
#include <span>

#include "fsw/can/can_frame.hpp"
#include "fsw/can/can_status.hpp"

namespace syncarm::can::cannelloni {

inline constexpr std::uint8_t kVersion = 2;
inline constexpr std::uint8_t kOpData = 0;
inline constexpr std::size_t kHeaderSize = 5;       ///< version, op, seq, count
inline constexpr std::size_t kFrameHeaderSize = 5;  ///< can_id, len
inline constexpr std::uint8_t kFdFlag = 0x80;       ///< MSB of len: CAN FD frame
/// Largest encoding of one classic frame, bytes.
inline constexpr std::size_t kMaxFrameSize = kFrameHeaderSize + kMaxDlc;

/// Encodes `frames` as one DATA packet with sequence number `seq` into `out`.
/// Sets `size` to the bytes written (0 on error). Returns kOk, kBadArgument
/// (a dlc > 8, more than 65535 frames), kFull (`out` too small).
Status encode(std::span<const CanFrame> frames, std::uint8_t seq, std::span<std::uint8_t> out,
              std::size_t& size) noexcept;

/// Decodes one packet. All or nothing: on any error `count` is 0.
/// Returns kOk (`count` frames in `out`, `seq` set; an empty packet is valid),
/// kMalformed (short, wrong version or op code, truncated frame, dlc > 8,
/// CAN FD frame, trailing bytes), kFull (more frames than `out` holds).
Status decode(std::span<const std::uint8_t> in, std::span<CanFrame> out, std::size_t& count,
              std::uint8_t& seq) noexcept;

}  // namespace syncarm::can::cannelloni
