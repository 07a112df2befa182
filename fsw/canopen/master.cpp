// Joint-bus master: SYNC producer, PDO exchange, heartbeat/EMCY consumer.
#include "fsw/canopen/master.hpp"

#include <cmath>

namespace syncarm::canopen {

const char* toString(MasterStatus s) noexcept {
  switch (s) {
    case MasterStatus::kOk:
      return "kOk";
    case MasterStatus::kNodeFault:
      return "kNodeFault";
    case MasterStatus::kBusOff:
      return "kBusOff";
    case MasterStatus::kPortError:
      return "kPortError";
    case MasterStatus::kBadArgument:
      return "kBadArgument";
  }
  return "unknown";
}

MasterStatus Master::configure() noexcept {
  const can::Status s = m_port.setFilters({});
  if (s != can::Status::kOk) {
    m_portStatus = s;
    return MasterStatus::kPortError;
  }
  return MasterStatus::kOk;
}

MasterStatus Master::send(const CanFrame& f) noexcept {
  const MasterStatus s = portResult(m_port.send(f));
  if (s == MasterStatus::kOk) {
    ++m_counters.txFrames;
  }
  return s;
}

MasterStatus Master::flush() noexcept {
  return portResult(m_port.flush());
}

MasterStatus Master::portResult(can::Status s) noexcept {
  switch (s) {
    case can::Status::kOk:
      return MasterStatus::kOk;
    case can::Status::kBusOff:
      latchBusOff();
      return MasterStatus::kBusOff;
    default:
      m_portStatus = s;
      return MasterStatus::kPortError;
  }
}

void Master::latchBusOff() noexcept {
  if (!m_busOff) {
    m_busOff = true;
    m_busOffTick = m_tick;
    ++m_counters.busOff;
  }
}

MasterStatus Master::sendNmt(NmtCommand command, std::uint8_t node) noexcept {
  // Frames already queued predate this command (e.g. boot-up messages).
  const MasterStatus drained = pump(0, /*late=*/true);
  if (drained == MasterStatus::kPortError) {
    return drained;
  }
  if (command == NmtCommand::kStart) {
    m_started = true;
    for (NodeHealth& h : m_health) {
      h.heartbeatSinceStart = false;  // the state heard before start is stale now
    }
  }
  const MasterStatus s = send(encodeNmt({command, node}));
  const MasterStatus f = flush();
  return s != MasterStatus::kOk ? s : f;
}

MasterStatus Master::sendSync(std::uint64_t tick) noexcept {
  // Whatever is still queued belongs to the tick being closed.
  const MasterStatus drained = pump(0, /*late=*/true);
  if (drained == MasterStatus::kPortError) {
    return drained;
  }
  m_tick = tick;
  m_answered.fill(false);
  m_syncSent = true;
  const MasterStatus s = send(encodeSync({syncCounter(tick)}));
  const MasterStatus f = flush();  // this tick's RPDO1s and the SYNC, batched where the port can
  if (s != MasterStatus::kOk) return s;
  return f != MasterStatus::kOk ? f : drained;
}

MasterStatus Master::sendTorques(std::span<const double> tau, std::uint16_t controlWord) noexcept {
  if (tau.size() != kNodes) {
    return MasterStatus::kBadArgument;
  }
  for (double t : tau) {
    if (!std::isfinite(t)) {
      return MasterStatus::kBadArgument;
    }
  }
  MasterStatus worst = MasterStatus::kOk;
  for (std::uint8_t i = 0; i < kNodes; ++i) {
    Rpdo1 r{};
    if (toCounts(tau[i], kTorqueCountsPerNm, r.torque) != CodecStatus::kOk) {
      ++m_counters.torqueSaturated;  // sent saturated: the drive's limit refuses it
    }
    r.controlWord = controlWord;
    const MasterStatus s = send(encodeRpdo1(static_cast<std::uint8_t>(i + 1), r));
    if (s != MasterStatus::kOk) {
      worst = s;  // keep sending to the others: one refused frame must not starve them
    }
  }
  return worst;
}

MasterStatus Master::pump(std::int64_t timeoutUs, bool late) noexcept {
  MasterStatus result = MasterStatus::kOk;
  for (;;) {
    // Wait while TPDO1s are missing; once all answered, take only what is queued.
    // A node already flagged lost is not waited for (a dead drive must not
    // stretch every tick; its TPDO1 is still taken if it comes).
    const bool waiting = !late && !allExpectedAnswered();
    CanFrame f{};
    const can::Status s = m_port.receive(f, waiting ? timeoutUs : 0);
    switch (s) {
      case can::Status::kOk:
        ++m_counters.rxFrames;
        handle(f, late);
        break;
      case can::Status::kTimeout:
        return result;
      case can::Status::kMalformed:
        ++m_counters.malformed;
        break;
      case can::Status::kUnsupported:
        ++m_counters.unsupported;
        break;
      case can::Status::kErrorFrame:
        ++m_counters.errorFrames;
        break;
      case can::Status::kBusOff:
        ++m_counters.errorFrames;
        latchBusOff();
        result = MasterStatus::kBusOff;
        break;
      default:
        m_portStatus = s;
        return MasterStatus::kPortError;
    }
    // A controller restart (error frame reporting error-active) ends bus-off.
    if (s == can::Status::kErrorFrame && m_busOff &&
        m_port.busState() == can::BusState::kErrorActive) {
      m_busOff = false;
    }
  }
}

bool Master::allExpectedAnswered() const noexcept {
  for (std::size_t i = 0; i < kNodes; ++i) {
    if (!m_answered[i] && (m_health[i].faults & kFaultTpdoLost) == 0) {
      return false;
    }
  }
  return true;
}

void Master::setFault(NodeHealth& h, std::uint8_t bit) noexcept {
  if ((h.faults & bit) == 0) {
    h.faults |= bit;
    h.faultTick = m_tick;
  }
}

void Master::onTpdo(const CanFrame& f, bool late) noexcept {
  std::uint8_t node = 0;
  Tpdo1 t{};
  if (decodeTpdo1(f, node, t) != CodecStatus::kOk) {
    ++m_counters.wrongDlc;
    return;
  }
  if (late || !m_syncSent) {
    ++m_counters.lateTpdo;
    return;
  }
  const std::size_t i = node - 1u;
  if (m_answered[i]) {
    ++m_counters.duplicateTpdo;
    return;
  }
  m_answered[i] = true;
  m_joints[i] = {fromCounts(t.position, kPositionCountsPerRad),
                 fromCounts(t.velocity, kVelocityCountsPerRadPerSec), true};
  m_health[i].lastTpdoTick = m_tick;
  m_health[i].tpdoSeen = true;
}

void Master::onHeartbeat(const CanFrame& f) noexcept {
  std::uint8_t node = 0;
  HeartbeatMsg hb{};
  const CodecStatus s = decodeHeartbeat(f, node, hb);
  if (s != CodecStatus::kOk) {
    ++(s == CodecStatus::kWrongDlc ? m_counters.wrongDlc : m_counters.badValue);
    return;
  }
  NodeHealth& h = m_health[node - 1u];
  h.state = hb.state;
  h.seen = true;
  h.lastHeartbeatTick = m_tick;
  h.heartbeatSinceStart = true;
  h.faults &= static_cast<std::uint8_t>(~kFaultHeartbeatLost);
}

void Master::onEmcy(const CanFrame& f) noexcept {
  std::uint8_t node = 0;
  EmcyMsg e{};
  if (decodeEmcy(f, node, e) != CodecStatus::kOk) {
    ++m_counters.wrongDlc;
    return;
  }
  ++m_counters.emcy;
  NodeHealth& h = m_health[node - 1u];
  ++h.emcyCount;
  h.lastEmcyCode = e.code;
  h.lastEmcyDetail = e.detail;
  if (e.code == kEmcyNoError) {
    h.faults &= static_cast<std::uint8_t>(~kFaultEmcy);
  } else {
    setFault(h, kFaultEmcy);
  }
}

void Master::handle(const CanFrame& f, bool late) noexcept {
  switch (classify(f).kind) {
    case MessageKind::kTpdo1:
      m_heardDrive = true;  // a late or malformed one too: the bus carries frames
      onTpdo(f, late);
      return;
    case MessageKind::kHeartbeat:
      m_heardDrive = true;
      onHeartbeat(f);
      return;
    case MessageKind::kEmcy:
      m_heardDrive = true;
      onEmcy(f);
      return;
    case MessageKind::kSync:
    case MessageKind::kNmt:
    case MessageKind::kRpdo1:
      ++m_counters.unexpected;
      return;  // another master on the bus
    case MessageKind::kUnknown:
      ++m_counters.unknownCob;
      return;
  }
}

MasterStatus Master::evaluate() noexcept {
  for (std::size_t i = 0; i < kNodes; ++i) {
    NodeHealth& h = m_health[i];
    if (m_answered[i]) {
      h.missedTpdo = 0;
      h.faults &= static_cast<std::uint8_t>(~kFaultTpdoLost);
    } else if (m_started) {
      ++h.missedTpdo;
      if (h.missedTpdo >= kTpdoMissLimit) {
        setFault(h, kFaultTpdoLost);
      }
    }
    // Heartbeat consumer: armed by the first heartbeat (CiA 301 §7.2.8.3.2.2).
    if (h.seen && m_tick - h.lastHeartbeatTick >= kHeartbeatTimeoutTicks) {
      setFault(h, kFaultHeartbeatLost);
    }
    if (m_started && h.heartbeatSinceStart && h.state != NmtState::kOperational) {
      setFault(h, kFaultNotOperational);
    } else if (h.state == NmtState::kOperational) {
      h.faults &= static_cast<std::uint8_t>(~kFaultNotOperational);
    }
  }
  evaluateBus();
  return faulted() ? MasterStatus::kNodeFault : MasterStatus::kOk;
}

void Master::evaluateBus() noexcept {
  if (m_heardDrive) {
    m_silentSyncs = 0;
    m_busSilent = false;
  } else if (m_started) {
    ++m_silentSyncs;
    if (m_silentSyncs >= kBusSilentLimit && !m_busSilent) {
      m_busSilent = true;
      m_busSilentTick = m_tick;
      ++m_counters.busSilent;
    }
  }
  m_heardDrive = false;
}

MasterStatus Master::collect(std::int64_t timeoutUs) noexcept {
  beginCollect();
  const MasterStatus p = gather(timeoutUs);
  if (p == MasterStatus::kPortError) {
    return p;
  }
  return endCollect();
}

void Master::beginCollect() noexcept {
  for (std::size_t i = 0; i < kNodes; ++i) {
    m_joints[i].fresh = m_answered[i];  // TPDO1s drained with the SYNC stay fresh
  }
}

MasterStatus Master::endCollect() noexcept {
  const MasterStatus e = evaluate();
  if (m_busOff) {
    return MasterStatus::kBusOff;
  }
  return e;
}

bool Master::faulted() const noexcept {
  if (m_busOff || m_busSilent) {
    return true;
  }
  for (const NodeHealth& h : m_health) {
    if (h.faults != 0) {
      return true;
    }
  }
  return false;
}

}  // namespace syncarm::canopen
