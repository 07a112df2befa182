#include "fsw/io/telecommand.hpp"

#include <cstdio>
#include <cstring>

#include "fsw/exec/mode_manager.hpp"
#include "fsw/io/io_events.hpp"

namespace syncarm::io {

const char* toString(TcStatus s) noexcept {
  switch (s) {
    case TcStatus::kOk:
      return "ok";
    case TcStatus::kBadSeq:
      return "bad-seq";
    case TcStatus::kStaleSeq:
      return "stale-seq";
    case TcStatus::kBadKind:
      return "bad-kind";
    case TcStatus::kBadArgument:
      return "bad-argument";
    case TcStatus::kBadLength:
      return "bad-length";
    case TcStatus::kModeRejected:
      return "mode-rejected";
    case TcStatus::kTableRejected:
      return "table-rejected";
  }
  return "unknown";
}

namespace {

/// The checks of every field but seq (docs/icd/dds.md § Telecommands).
TcStatus checkFields(const syncarm_msg_Telecommand& tc) noexcept {
  if (tc.length > sizeof(tc.data)) return TcStatus::kBadLength;
  switch (static_cast<TcKind>(tc.kind)) {
    case TcKind::kMode:
      if (tc.arg0 > 2) return TcStatus::kBadArgument;
      return tc.length == 0 ? TcStatus::kOk : TcStatus::kBadLength;
    case TcKind::kChunk:
      return TcStatus::kOk;  // offset, length and CRC are the table service's checks
    case TcKind::kBeginUpload:
      return tc.length == 0 ? TcStatus::kOk : TcStatus::kBadLength;
    case TcKind::kCommit:
    case TcKind::kRollback:
    case TcKind::kShutdown:
    case TcKind::kPing:
      if (tc.arg0 != 0) return TcStatus::kBadArgument;
      return tc.length == 0 ? TcStatus::kOk : TcStatus::kBadLength;
  }
  return TcStatus::kBadKind;
}

}  // namespace

TcStatus TelecommandHandler::validate(const syncarm_msg_Telecommand& tc) const noexcept {
  if (tc.seq == 0) return TcStatus::kBadSeq;
  if (tc.seq < m_lastSeq) return TcStatus::kStaleSeq;
  return checkFields(tc);
}

TcStatus TelecommandHandler::execute(const syncarm_msg_Telecommand& tc, tables::TableStatus& ts,
                                     TcResult& r) noexcept {
  ts = tables::TableStatus::kOk;
  switch (static_cast<TcKind>(tc.kind)) {
    case TcKind::kMode: {
      const auto to = static_cast<exec::Mode>(tc.arg0);
      if (to != m_ex.mode() &&
          !exec::ModeManager::isAllowed(m_ex.mode(), to, exec::ModeCause::kCommand)) {
        return TcStatus::kModeRejected;
      }
      (void)m_ex.commandMode(to);  // always kOk: applied at the next tick
      r.modeCommanded = true;
      r.mode = to;
      return TcStatus::kOk;
    }
    case TcKind::kBeginUpload:
      ts = m_tables.beginUpload(tc.arg0);
      break;
    case TcKind::kChunk:
      ts = m_tables.writeChunk(tc.arg0, tc.data, tc.length, tc.crc);
      break;
    case TcKind::kCommit:
      ts = m_tables.commit();
      break;
    case TcKind::kRollback:
      ts = m_tables.rollback();
      break;
    case TcKind::kShutdown:
      r.shutdown = true;
      return TcStatus::kOk;
    case TcKind::kPing:
      return TcStatus::kOk;
  }
  return ts == tables::TableStatus::kOk ? TcStatus::kOk : TcStatus::kTableRejected;
}

void TelecommandHandler::fillAck(const syncarm_msg_Telecommand& tc, TcStatus s,
                                 tables::TableStatus ts,
                                 syncarm_msg_TelecommandAck& ack) const noexcept {
  std::memset(&ack, 0, sizeof(ack));
  ack.run_id = m_runId;
  ack.seq = tc.seq;
  ack.kind = tc.kind;
  ack.accepted = s == TcStatus::kOk ? 1 : 0;
  ack.status = static_cast<std::uint16_t>(s);
  ack.table_status = static_cast<std::uint16_t>(ts);
  ack.image_version = m_tables.activeVersion();
  ack.bytes_received = m_tables.bytesReceived();
  ack.last_seq = m_lastSeq;
  const char* why = s == TcStatus::kTableRejected ? tables::toString(ts) : toString(s);
  std::snprintf(ack.reason, sizeof(ack.reason), "%s", why);
}

void TelecommandHandler::reject(const syncarm_msg_Telecommand& tc, TcStatus s) noexcept {
  ++m_rejected;
  m_events.report(events::kTcRejected, exec::Severity::kWarningLo,
                  static_cast<std::int32_t>(tc.seq), static_cast<std::int32_t>(s));
}

TcResult TelecommandHandler::handle(const syncarm_msg_Telecommand& tc,
                                    syncarm_msg_TelecommandAck& ack) noexcept {
  TcResult r;
  if (tc.run_id != m_runId) return r;  // another run's command: not ours to answer
  r.reply = true;
  if (tc.kind == static_cast<std::uint8_t>(TcKind::kPing) && tc.seq != 0) {
    // PING is outside the seq order: a new ground session learns last_seq from it.
    // Its other fields are checked like any command's (it takes no argument, no data).
    const TcStatus s = checkFields(tc);
    fillAck(tc, s, tables::TableStatus::kOk, ack);
    if (s != TcStatus::kOk) reject(tc, s);
    return r;
  }
  if (tc.seq != 0 && tc.seq == m_lastSeq) {  // a resend: answer again, do not execute twice
    ack = m_lastAck;
    return r;
  }
  tables::TableStatus ts = tables::TableStatus::kOk;
  TcStatus s = validate(tc);
  const bool executed = s == TcStatus::kOk;
  if (executed) {
    s = execute(tc, ts, r);
    m_lastSeq = tc.seq;
  }
  fillAck(tc, s, ts, ack);
  if (s == TcStatus::kOk) {
    ++m_accepted;
    m_events.report(events::kTcAccepted, exec::Severity::kActivityLo,
                    static_cast<std::int32_t>(tc.seq), tc.kind);
  } else {
    reject(tc, s);
  }
  if (executed) m_lastAck = ack;
  return r;
}

}  // namespace syncarm::io
