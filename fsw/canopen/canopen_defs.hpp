#pragma once
// The CiA 301/402 subset of the joint bus (SPEC §8, docs/icd/can.md): COB-IDs,
// NMT, the PDO scalings, control-word bits, EMCY codes, timing. One place for
// every number on the wire; the ICD is written from this file.

#include <cstdint>
#include <numbers>

namespace syncarm::canopen {

/// Joint drives on the bus: node ids 1..kNodes (joint i = node i).
inline constexpr std::uint8_t kNodes = 7;

// COB-IDs (CiA 301 pre-defined connection set).
inline constexpr std::uint16_t kCobNmt = 0x000;        ///< NMT command, master → nodes
inline constexpr std::uint16_t kCobSync = 0x080;       ///< SYNC, master, every tick
inline constexpr std::uint16_t kCobEmcyBase = 0x080;   ///< EMCY 0x080 + node
inline constexpr std::uint16_t kCobTpdo1Base = 0x180;  ///< TPDO1 0x180 + node (position, velocity)
inline constexpr std::uint16_t kCobRpdo1Base =
    0x200;  ///< RPDO1 0x200 + node (torque, control word)
inline constexpr std::uint16_t kCobHeartbeatBase = 0x700;  ///< heartbeat 0x700 + node

/// NMT command specifiers (byte 0 of an NMT frame; byte 1 = node, 0 = all).
enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};

/// NMT states as the heartbeat reports them (CiA 301 §7.2.8.3.2).
enum class NmtState : std::uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

// Payload lengths (a frame with another DLC is refused and counted).
inline constexpr std::uint8_t kDlcNmt = 2;
inline constexpr std::uint8_t kDlcSync = 1;  ///< SYNC with counter (CiA 301 object 0x1019)
inline constexpr std::uint8_t kDlcTpdo1 = 8;
inline constexpr std::uint8_t kDlcRpdo1 = 6;
inline constexpr std::uint8_t kDlcHeartbeat = 1;
inline constexpr std::uint8_t kDlcEmcy = 8;

/// SYNC counter: tick k is sent as (k mod kSyncCounterMax) + 1, 1..240 (0x1019 max).
inline constexpr std::uint8_t kSyncCounterMax = 240;

// Scalings (little-endian integers, CANopen byte order).
/// Position: int32 increments, 2^24 per revolution (a 24-bit single-turn encoder
/// with multi-turn count): 1 count = 2π/2^24 rad ≈ 3.745e-7 rad; range ±128 rev.
inline constexpr double kPositionCountsPerRad = 16777216.0 / (2.0 * std::numbers::pi);
/// Velocity: int32, the same increments per second: 1 count = 3.745e-7 rad/s.
inline constexpr double kVelocityCountsPerRadPerSec = kPositionCountsPerRad;
/// Target torque: int32 in µN·m: 1 count = 1e-6 N·m; range ±2147 N·m.
/// (CiA 402's 0x6071 is int16 per mille of rated torque: 0.1 N·m at 100 N·m
/// rated, too coarse for SIL parity, hence this manufacturer scaling.)
inline constexpr double kTorqueCountsPerNm = 1.0e6;

/// CiA 402 control word bits used (0x6040).
inline constexpr std::uint16_t kCwSwitchOn = 0x0001;
inline constexpr std::uint16_t kCwEnableVoltage = 0x0002;
inline constexpr std::uint16_t kCwQuickStop = 0x0004;  ///< active low: 0 = quick stop
inline constexpr std::uint16_t kCwEnableOperation = 0x0008;
inline constexpr std::uint16_t kCwFaultReset = 0x0080;
/// "Enable operation" command: switch on, enable voltage, no quick stop, enable operation.
inline constexpr std::uint16_t kCwEnable = 0x000F;
/// "Disable voltage" command: the drive applies no torque.
inline constexpr std::uint16_t kCwDisable = 0x0000;

// EMCY error codes (CiA 301 table 21 / CiA 402 §6.5.2).
inline constexpr std::uint16_t kEmcyNoError = 0x0000;       ///< error reset / no error
inline constexpr std::uint16_t kEmcyExcessTorque = 0x8311;  ///< torque command beyond the limit
inline constexpr std::uint16_t kEmcySyncMissed = 0x8700;    ///< RPDO not received before SYNC
/// Error register (0x1001) bits.
inline constexpr std::uint8_t kErrRegGeneric = 0x01;
inline constexpr std::uint8_t kErrRegManufacturer = 0x80;

// Timing, in ticks of the 100 Hz executive (1 tick = 10 ms = 1 SYNC period).
/// Heartbeat producer time of each drive (0x1017): 100 ms.
inline constexpr std::uint32_t kHeartbeatPeriodTicks = 10;
/// Master's heartbeat consumer time (0x1016): 1.5 producer periods.
inline constexpr std::uint32_t kHeartbeatTimeoutTicks = kHeartbeatPeriodTicks * 3 / 2;
/// A node whose TPDO1 is missing for this many consecutive SYNCs is declared lost.
inline constexpr std::uint32_t kTpdoMissLimit = 2;
/// The bus is declared silent when no drive sent any frame (TPDO1, heartbeat,
/// EMCY) for this many consecutive SYNCs: a bus-off behind a tunnel that
/// forwards no error frames (cannelloni) looks exactly like that.
inline constexpr std::uint32_t kBusSilentLimit = kTpdoMissLimit;

/// COB-ID helpers.
[[nodiscard]] constexpr std::uint16_t tpdo1Cob(std::uint8_t node) noexcept {
  return kCobTpdo1Base + node;
}
[[nodiscard]] constexpr std::uint16_t rpdo1Cob(std::uint8_t node) noexcept {
  return kCobRpdo1Base + node;
}
[[nodiscard]] constexpr std::uint16_t heartbeatCob(std::uint8_t node) noexcept {
  return kCobHeartbeatBase + node;
}
[[nodiscard]] constexpr std::uint16_t emcyCob(std::uint8_t node) noexcept {
  return kCobEmcyBase + node;
}

}  // namespace syncarm::canopen
