#pragma once
// cannelloni's CAN-over-UDP wire format, version 2 (github mguentner/cannelloni,
// doc/udp_format.md). Everything big-endian:
//   packet: version u8 (=2) | op code u8 (0 = DATA) | seq no u8 | count u16
//   frame:  can_id u32 (Linux canid_t, flags included) | len u8 | [flags u8] | data
// An RTR frame carries no data bytes although len is its DLC. A len with the
// MSB set marks a CAN FD frame: a flags byte follows and the low 7 bits are
// its payload length (0..64). A packet may hold any number of frames up to the
// UDP maximum; cannelloni batches as many as fit its MTU.
// We carry classic frames only: FD frames are checked like the rest and then
// skipped one by one (their neighbours are kept); the caller counts them.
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
inline constexpr std::size_t kFdFlagsSize = 1;      ///< the flags byte of an FD frame
inline constexpr std::uint8_t kMaxFdLen = 64;       ///< largest CAN FD payload, bytes
/// Largest encoding of one classic frame, bytes.
inline constexpr std::size_t kMaxFrameSize = kFrameHeaderSize + kMaxDlc;
/// Largest UDP payload over IPv4 (65535 - 20 IP - 8 UDP): the largest packet.
inline constexpr std::size_t kMaxDatagram = 65507;
/// Most frames one packet can hold (all of them 0-byte or RTR frames): 13100.
inline constexpr std::size_t kMaxFramesPerDatagram =
    (kMaxDatagram - kHeaderSize) / kFrameHeaderSize;

/// What check() found in a well-formed packet.
struct PacketInfo {
  std::uint8_t seq = 0;
  std::size_t frames = 0;    ///< all frames (the header's count)
  std::size_t fdFrames = 0;  ///< of them CAN FD frames
};

/// Encodes classic `frames` as one DATA packet with sequence number `seq` into
/// `out`. Sets `size` to the bytes written (0 on error). Returns kOk,
/// kBadArgument (a dlc > 8, more than 65535 frames), kFull (`out` too small).
Status encode(std::span<const CanFrame> frames, std::uint8_t seq, std::span<std::uint8_t> out,
              std::size_t& size) noexcept;

/// Checks a whole packet before any frame is used: all or nothing. Returns kOk
/// (`info` set; an empty packet is valid), kMalformed (`info` zeroed: short,
/// wrong version or op code, truncated frame, classic len > 8, FD len > 64,
/// bytes after the last frame).
Status check(std::span<const std::uint8_t> in, PacketInfo& info) noexcept;

/// Reads the frame at byte offset `pos` of a packet check() accepted and moves
/// `pos` past it. Returns kOk (a classic frame in `out`), kUnsupported (a CAN
/// FD frame, skipped; `out` zeroed), kMalformed (`pos` is not at a whole frame:
/// a caller error, `pos` unchanged).
Status readFrame(std::span<const std::uint8_t> in, std::size_t& pos, CanFrame& out) noexcept;

/// Decodes a packet's classic frames into `out`, skipping FD frames: check()
/// then readFrame() over it. On any error `count` is 0. Returns kOk (`count`
/// classic frames in `out`, `info` set), kMalformed (as check()), kFull (more
/// classic frames than `out` holds).
Status decode(std::span<const std::uint8_t> in, std::span<CanFrame> out, std::size_t& count,
              PacketInfo& info) noexcept;

}  // namespace syncarm::can::cannelloni
