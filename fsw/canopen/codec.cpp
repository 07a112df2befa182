// CANopen-subset codec (CiA 301 framing, little-endian payloads).
#include "fsw/canopen/codec.hpp"

#include <cmath>
#include <limits>

namespace syncarm::canopen {

namespace {
void putLe32(CanFrame& f, std::size_t at, std::int32_t v) noexcept {
  const auto u = static_cast<std::uint32_t>(v);
  for (std::size_t i = 0; i < 4; ++i) {
    f.data[at + i] = static_cast<std::uint8_t>(u >> (8 * i));
  }
}
std::int32_t getLe32(const CanFrame& f, std::size_t at) noexcept {
  std::uint32_t u = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    u |= std::uint32_t{f.data[at + i]} << (8 * i);
  }
  return static_cast<std::int32_t>(u);
}
CanFrame frame(std::uint16_t cob, std::uint8_t dlc) noexcept {
  CanFrame f{};
  f.id = cob;
  f.dlc = dlc;
  return f;
}
// A standard data frame whose id has no bits above the 11-bit identifier.
bool plainData(const CanFrame& f) noexcept {
  return (f.id & ~can::kSffMask) == 0;
}
bool validNode(std::uint8_t n) noexcept {
  return n >= 1 && n <= kNodes;
}

// Decodes the node of a per-node COB-ID of `kind`, checking id and DLC.
CodecStatus nodeFrame(const CanFrame& f, MessageKind kind, std::uint8_t dlc,
                      std::uint8_t& node) noexcept {
  node = 0;
  const Classified c = classify(f);
  if (c.kind != kind) {
    return CodecStatus::kWrongId;
  }
  if (f.dlc != dlc) {
    return CodecStatus::kWrongDlc;
  }
  node = c.node;
  return CodecStatus::kOk;
}
}  // namespace

const char* toString(CodecStatus s) noexcept {
  switch (s) {
    case CodecStatus::kOk:
      return "kOk";
    case CodecStatus::kWrongDlc:
      return "kWrongDlc";
    case CodecStatus::kWrongId:
      return "kWrongId";
    case CodecStatus::kBadValue:
      return "kBadValue";
    case CodecStatus::kOutOfRange:
      return "kOutOfRange";
  }
  return "unknown";
}

Classified classify(const CanFrame& f) noexcept {
  if (!plainData(f)) {
    return {};
  }
  const std::uint32_t cob = f.cobId();
  if (cob == kCobNmt) return {MessageKind::kNmt, 0};
  if (cob == kCobSync) return {MessageKind::kSync, 0};
  const auto base = static_cast<std::uint16_t>(cob & 0x780u);
  const auto node = static_cast<std::uint8_t>(cob & 0x7Fu);
  if (!validNode(node)) {
    return {};
  }
  switch (base) {
    case kCobEmcyBase:
      return {MessageKind::kEmcy, node};
    case kCobTpdo1Base:
      return {MessageKind::kTpdo1, node};
    case kCobRpdo1Base:
      return {MessageKind::kRpdo1, node};
    case kCobHeartbeatBase:
      return {MessageKind::kHeartbeat, node};
    default:
      return {};
  }
}

CanFrame encodeNmt(const NmtMsg& m) noexcept {
  CanFrame f = frame(kCobNmt, kDlcNmt);
  f.data[0] = static_cast<std::uint8_t>(m.command);
  f.data[1] = m.node;
  return f;
}
CanFrame encodeSync(const SyncMsg& m) noexcept {
  CanFrame f = frame(kCobSync, kDlcSync);
  f.data[0] = m.counter;
  return f;
}
CanFrame encodeTpdo1(std::uint8_t node, const Tpdo1& m) noexcept {
  CanFrame f = frame(tpdo1Cob(node), kDlcTpdo1);
  putLe32(f, 0, m.position);
  putLe32(f, 4, m.velocity);
  return f;
}
CanFrame encodeRpdo1(std::uint8_t node, const Rpdo1& m) noexcept {
  CanFrame f = frame(rpdo1Cob(node), kDlcRpdo1);
  putLe32(f, 0, m.torque);
  f.data[4] = static_cast<std::uint8_t>(m.controlWord);
  f.data[5] = static_cast<std::uint8_t>(m.controlWord >> 8);
  return f;
}
CanFrame encodeHeartbeat(std::uint8_t node, const HeartbeatMsg& m) noexcept {
  CanFrame f = frame(heartbeatCob(node), kDlcHeartbeat);
  f.data[0] = static_cast<std::uint8_t>(m.state);
  return f;
}
CanFrame encodeEmcy(std::uint8_t node, const EmcyMsg& m) noexcept {
  CanFrame f = frame(emcyCob(node), kDlcEmcy);
  f.data[0] = static_cast<std::uint8_t>(m.code);
  f.data[1] = static_cast<std::uint8_t>(m.code >> 8);
  f.data[2] = m.errorRegister;
  putLe32(f, 3, m.detail);
  f.data[7] = m.last;
  return f;
}

CodecStatus decodeNmt(const CanFrame& f, NmtMsg& out) noexcept {
  out = {};
  if (classify(f).kind != MessageKind::kNmt) return CodecStatus::kWrongId;
  if (f.dlc != kDlcNmt) return CodecStatus::kWrongDlc;
  switch (static_cast<NmtCommand>(f.data[0])) {
    case NmtCommand::kStart:
    case NmtCommand::kStop:
    case NmtCommand::kEnterPreOperational:
    case NmtCommand::kResetNode:
    case NmtCommand::kResetCommunication:
      break;
    default:
      return CodecStatus::kBadValue;
  }
  if (f.data[1] > 127) return CodecStatus::kBadValue;
  out.command = static_cast<NmtCommand>(f.data[0]);
  out.node = f.data[1];
  return CodecStatus::kOk;
}

CodecStatus decodeSync(const CanFrame& f, SyncMsg& out) noexcept {
  out = {};
  if (classify(f).kind != MessageKind::kSync) return CodecStatus::kWrongId;
  if (f.dlc != kDlcSync) return CodecStatus::kWrongDlc;
  if (f.data[0] < 1 || f.data[0] > kSyncCounterMax) return CodecStatus::kBadValue;
  out.counter = f.data[0];
  return CodecStatus::kOk;
}

CodecStatus decodeTpdo1(const CanFrame& f, std::uint8_t& node, Tpdo1& out) noexcept {
  out = {};
  const CodecStatus s = nodeFrame(f, MessageKind::kTpdo1, kDlcTpdo1, node);
  if (s != CodecStatus::kOk) return s;
  out.position = getLe32(f, 0);
  out.velocity = getLe32(f, 4);
  return CodecStatus::kOk;
}

CodecStatus decodeRpdo1(const CanFrame& f, std::uint8_t& node, Rpdo1& out) noexcept {
  out = {};
  const CodecStatus s = nodeFrame(f, MessageKind::kRpdo1, kDlcRpdo1, node);
  if (s != CodecStatus::kOk) return s;
  out.torque = getLe32(f, 0);
  out.controlWord = static_cast<std::uint16_t>(f.data[4] | (f.data[5] << 8));
  return CodecStatus::kOk;
}

CodecStatus decodeHeartbeat(const CanFrame& f, std::uint8_t& node, HeartbeatMsg& out) noexcept {
  out = {};
  const CodecStatus s = nodeFrame(f, MessageKind::kHeartbeat, kDlcHeartbeat, node);
  if (s != CodecStatus::kOk) return s;
  switch (static_cast<NmtState>(f.data[0])) {
    case NmtState::kBootUp:
    case NmtState::kStopped:
    case NmtState::kOperational:
    case NmtState::kPreOperational:
      break;
    default:
      node = 0;
      return CodecStatus::kBadValue;
  }
  out.state = static_cast<NmtState>(f.data[0]);
  return CodecStatus::kOk;
}

CodecStatus decodeEmcy(const CanFrame& f, std::uint8_t& node, EmcyMsg& out) noexcept {
  out = {};
  const CodecStatus s = nodeFrame(f, MessageKind::kEmcy, kDlcEmcy, node);
  if (s != CodecStatus::kOk) return s;
  out.code = static_cast<std::uint16_t>(f.data[0] | (f.data[1] << 8));
  out.errorRegister = f.data[2];
  out.detail = getLe32(f, 3);
  out.last = f.data[7];
  return CodecStatus::kOk;
}

CodecStatus toCounts(double value, double countsPerUnit, std::int32_t& counts) noexcept {
  counts = 0;
  const double x = std::nearbyint(value * countsPerUnit);
  if (std::isnan(x)) {
    return CodecStatus::kOutOfRange;
  }
  constexpr double kMax = std::numeric_limits<std::int32_t>::max();
  constexpr double kMin = std::numeric_limits<std::int32_t>::min();
  if (x > kMax) {
    counts = std::numeric_limits<std::int32_t>::max();
    return CodecStatus::kOutOfRange;
  }
  if (x < kMin) {
    counts = std::numeric_limits<std::int32_t>::min();
    return CodecStatus::kOutOfRange;
  }
  counts = static_cast<std::int32_t>(x);
  return CodecStatus::kOk;
}

}  // namespace syncarm::canopen
