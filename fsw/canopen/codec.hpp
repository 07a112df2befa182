#pragma once
// CANopen-subset codec: CanFrame <-> typed messages, pure functions, no state,
// no allocation. `classify` names what a frame is by its COB-ID; each decode
// checks the DLC; SI <-> count conversions round to nearest and saturate.

#include <cstdint>

#include "fsw/can/can_frame.hpp"
#include "fsw/canopen/canopen_defs.hpp"

namespace syncarm::canopen {

using can::CanFrame;

/// Result of a codec call.
enum class [[nodiscard]] CodecStatus : std::uint8_t{
    kOk = 0,
    kWrongDlc,    ///< the COB-ID is known but the payload length is not its own
    kWrongId,     ///< the frame is not of the asked kind (or RTR / extended / error)
    kBadValue,    ///< a field holds a value the subset does not define
    kOutOfRange,  ///< (encode) a value does not fit its integer; saturated
};

const char* toString(CodecStatus s) noexcept;

/// What a frame is, by COB-ID only (node = 1..kNodes where it applies, else 0).
enum class MessageKind : std::uint8_t {
  kUnknown = 0,
  kNmt,
  kSync,
  kEmcy,
  kTpdo1,
  kRpdo1,
  kHeartbeat,
};
struct Classified {
  MessageKind kind = MessageKind::kUnknown;
  std::uint8_t node = 0;
};
/// Classifies a data frame. Extended, remote and error frames, and identifiers
/// with bits set above the 11-bit COB-ID, are kUnknown.
[[nodiscard]] Classified classify(const CanFrame& f) noexcept;

struct NmtMsg {
  NmtCommand command = NmtCommand::kStart;
  std::uint8_t node = 0;
};  ///< node 0: all
struct SyncMsg {
  std::uint8_t counter = 1;
};  ///< 1..240
struct Tpdo1 {
  std::int32_t position = 0;
  std::int32_t velocity = 0;
};  ///< counts
struct Rpdo1 {
  std::int32_t torque = 0;
  std::uint16_t controlWord = 0;
};  ///< µN·m, 0x6040
struct HeartbeatMsg {
  NmtState state = NmtState::kBootUp;
};
struct EmcyMsg {
  std::uint16_t code = 0;
  std::uint8_t errorRegister = 0;
  std::int32_t detail = 0;  ///< manufacturer bytes 3..6: the refused torque, µN·m
  std::uint8_t last = 0;    ///< manufacturer byte 7 (0 from our drives; kept for others')
};

CanFrame encodeNmt(const NmtMsg& m) noexcept;
CanFrame encodeSync(const SyncMsg& m) noexcept;
CanFrame encodeTpdo1(std::uint8_t node, const Tpdo1& m) noexcept;
CanFrame encodeRpdo1(std::uint8_t node, const Rpdo1& m) noexcept;
CanFrame encodeHeartbeat(std::uint8_t node, const HeartbeatMsg& m) noexcept;
CanFrame encodeEmcy(std::uint8_t node, const EmcyMsg& m) noexcept;

/// Each returns kOk, kWrongId, kWrongDlc, or kBadValue (NMT command / heartbeat
/// state / SYNC counter not in the subset). Outputs are reset first.
CodecStatus decodeNmt(const CanFrame& f, NmtMsg& out) noexcept;
CodecStatus decodeSync(const CanFrame& f, SyncMsg& out) noexcept;
CodecStatus decodeTpdo1(const CanFrame& f, std::uint8_t& node, Tpdo1& out) noexcept;
CodecStatus decodeRpdo1(const CanFrame& f, std::uint8_t& node, Rpdo1& out) noexcept;
CodecStatus decodeHeartbeat(const CanFrame& f, std::uint8_t& node, HeartbeatMsg& out) noexcept;
CodecStatus decodeEmcy(const CanFrame& f, std::uint8_t& node, EmcyMsg& out) noexcept;

/// SYNC counter of tick k: (k mod 240) + 1.
[[nodiscard]] constexpr std::uint8_t syncCounter(std::uint64_t tick) noexcept {
  return static_cast<std::uint8_t>(tick % kSyncCounterMax + 1);
}

/// SI -> counts: round to nearest, saturate to int32 (kOutOfRange when saturated
/// or not finite; NaN gives 0).
CodecStatus toCounts(double value, double countsPerUnit, std::int32_t& counts) noexcept;
/// counts -> SI.
[[nodiscard]] constexpr double fromCounts(std::int32_t counts, double countsPerUnit) noexcept {
  return static_cast<double>(counts) / countsPerUnit;
}

}  // namespace syncarm::canopen
