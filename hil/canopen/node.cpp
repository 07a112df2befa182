// Joint drive: NMT state machine, PDOs, heartbeat, torque limit with EMCY.
#include "hil/canopen/node.hpp"

#include <cmath>

#include "fsw/core/assert.hpp"

namespace syncarm::hil::canopen {

Node::Node(std::uint8_t id, double torqueLimitNm) noexcept : m_id(id) {
  SYNCARM_ASSERT(id >= 1 && id <= kNodes);
  SYNCARM_ASSERT(torqueLimitNm > 0.0 && torqueLimitNm * kTorqueCountsPerNm < 2.147e9);
  m_limitCounts = static_cast<std::int32_t>(std::llround(torqueLimitNm * kTorqueCountsPerNm));
}

void Node::push(NodeOutputs& out, const CanFrame& f) const noexcept {
  if (!m_inject.silent) {
    out.push(f);
  }
}

void Node::boot(NodeOutputs& out) noexcept {
  m_pending = {};
  m_refusing = false;
  m_applied = 0.0;
  m_syncCount = 0;
  m_state = NmtState::kBootUp;
  push(out, encodeHeartbeat(m_id, {NmtState::kBootUp}));  // boot-up message
  m_state = NmtState::kPreOperational;
}

void Node::onNmt(const NmtMsg& m, NodeOutputs& out) noexcept {
  if (m.node != 0 && m.node != m_id) {
    return;
  }
  switch (m.command) {
    case NmtCommand::kStart:
      m_state = NmtState::kOperational;
      break;
    case NmtCommand::kStop:
      m_state = NmtState::kStopped;
      m_applied = 0.0;
      break;
    case NmtCommand::kEnterPreOperational:
      m_state = NmtState::kPreOperational;
      m_applied = 0.0;
      break;
    case NmtCommand::kResetNode:
    case NmtCommand::kResetCommunication:
      boot(out);
      break;
  }
}

void Node::onRpdo(const Rpdo1& r, NodeOutputs& out) noexcept {
  ++m_counters.rpdos;
  if (r.torque > m_limitCounts || r.torque < -m_limitCounts) {
    ++m_counters.refused;
    // Refused: the drive will output no torque rather than a command it cannot trust.
    m_pending = {0, r.controlWord};
    if (!m_refusing) {
      m_refusing = true;
      push(out,
           encodeEmcy(m_id, {kEmcyExcessTorque, kErrRegGeneric | kErrRegManufacturer, r.torque}));
    }
    return;
  }
  m_pending = r;
  if (m_refusing) {
    m_refusing = false;
    push(out, encodeEmcy(m_id, {kEmcyNoError, 0, 0}));  // error reset
  }
}

NodeEvent Node::handle(const CanFrame& f, NodeOutputs& out) noexcept {
  const Classified c = classify(f);
  switch (c.kind) {
    case MessageKind::kNmt: {
      NmtMsg m{};
      if (decodeNmt(f, m) != CodecStatus::kOk) {
        ++m_counters.ignored;
        return NodeEvent::kIgnored;
      }
      onNmt(m, out);
      return NodeEvent::kNone;
    }
    case MessageKind::kSync: {
      SyncMsg s{};
      if (decodeSync(f, s) != CodecStatus::kOk) {
        ++m_counters.ignored;
        return NodeEvent::kIgnored;
      }
      ++m_counters.syncs;
      ++m_syncCount;
      // Heartbeat producer, timed by SYNCs (1 SYNC = 1 tick, docs/icd/can.md).
      if (m_syncCount % kHeartbeatPeriodTicks == 0 && !m_inject.noHeartbeat) {
        push(out, encodeHeartbeat(m_id, {m_state}));
      }
      return m_state == NmtState::kOperational ? NodeEvent::kSync : NodeEvent::kNone;
    }
    case MessageKind::kRpdo1: {
      if (c.node != m_id) {
        return NodeEvent::kNone;
      }
      std::uint8_t node = 0;
      Rpdo1 r{};
      if (decodeRpdo1(f, node, r) != CodecStatus::kOk) {
        ++m_counters.ignored;
        return NodeEvent::kIgnored;
      }
      if (m_state == NmtState::kOperational) {
        onRpdo(r, out);
      }
      return NodeEvent::kNone;
    }
    default:
      return NodeEvent::kNone;
  }
}

double Node::latch() noexcept {
  const std::uint16_t cw = m_pending.controlWord;
  const bool enabled = m_state == NmtState::kOperational && (cw & kCwEnable) == kCwEnable;
  m_applied = enabled ? fromCounts(m_pending.torque, kTorqueCountsPerNm) : 0.0;
  return m_applied;
}

void Node::sample(double position, double velocity, NodeOutputs& out) noexcept {
  if (m_state != NmtState::kOperational) {
    return;
  }
  Tpdo1 t{};
  // Saturation of an out-of-range reading is visible to the master as a limit value.
  (void)toCounts(position, kPositionCountsPerRad, t.position);
  (void)toCounts(velocity, kVelocityCountsPerRadPerSec, t.velocity);
  push(out, encodeTpdo1(m_id, t));
}

}  // namespace syncarm::hil::canopen
