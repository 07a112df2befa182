#pragma once
// Classic CAN 2.0 frame as the ports carry it, and the identifier flag layout
// of Linux's <linux/can.h> (also cannelloni's wire format), so a frame passes
// through SocketCAN, CAN-over-UDP and the in-memory bus unchanged.

#include <array>
#include <cstdint>

namespace syncarm::can {

/// Identifier flags and masks, bit-compatible with Linux's canid_t.
inline constexpr std::uint32_t kEffFlag = 0x80000000u;  ///< 29-bit extended identifier
inline constexpr std::uint32_t kRtrFlag = 0x40000000u;  ///< remote transmission request
inline constexpr std::uint32_t kErrFlag = 0x20000000u;  ///< error frame (never on the wire)
inline constexpr std::uint32_t kSffMask = 0x000007FFu;  ///< 11-bit standard identifier
inline constexpr std::uint32_t kEffMask = 0x1FFFFFFFu;  ///< 29-bit extended identifier

/// Error-frame classes in the identifier of an error frame (<linux/can/error.h>).
inline constexpr std::uint32_t kErrCrtl = 0x00000004u;       ///< controller problem, data[1]
inline constexpr std::uint32_t kErrBusOff = 0x00000040u;     ///< bus off
inline constexpr std::uint32_t kErrRestarted = 0x00000100u;  ///< controller restarted
/// Controller-problem bits in data[1] of a kErrCrtl error frame.
inline constexpr std::uint8_t kCrtlRxPassive = 0x10u;
inline constexpr std::uint8_t kCrtlTxPassive = 0x20u;
inline constexpr std::uint8_t kCrtlActive = 0x40u;

/// Largest payload of a classic CAN frame, bytes.
inline constexpr std::uint8_t kMaxDlc = 8;

/// One classic CAN frame. `id` holds the identifier and the k*Flag bits.
struct CanFrame {
  std::uint32_t id = 0;                ///< identifier | flags (Linux canid_t layout)
  std::uint8_t dlc = 0;                ///< payload length 0..8, bytes
  std::array<std::uint8_t, 8> data{};  ///< payload; bytes beyond dlc are zero

  /// The 11- or 29-bit identifier without flags.
  [[nodiscard]] constexpr std::uint32_t cobId() const noexcept {
    return (id & kEffFlag) ? (id & kEffMask) : (id & kSffMask);
  }
  [[nodiscard]] constexpr bool isError() const noexcept { return (id & kErrFlag) != 0; }
  [[nodiscard]] constexpr bool isRemote() const noexcept { return (id & kRtrFlag) != 0; }
  [[nodiscard]] constexpr bool isExtended() const noexcept { return (id & kEffFlag) != 0; }
  friend constexpr bool operator==(const CanFrame&, const CanFrame&) = default;
};

/// Acceptance filter with SocketCAN's CAN_RAW_FILTER semantics: a frame passes
/// when (frame.id & mask) == (id & mask).
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
};

}  // namespace syncarm::can
