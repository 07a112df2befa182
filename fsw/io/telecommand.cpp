#include "fsw/io/telecommand.hpp"

#include <cstdio>
#include <cstring>

#include "fsw/exec/mode_manager.hpp"
#include "fsw/io/io_events.hpp"
#include "fsw/nn/crc32c.hpp"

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
    case TcStatus::kBadSource:
      return "bad-source";
    case TcStatus::kTooManySources:
      return "too-many-sources";
    case TcStatus::kSeqReused:
      return "seq-reused";
  }
  return "unknown";
}

namespace {

/// The checks of every field but seq (docs/icd/dds.md § Telecommands).
TcStatus checkFields(const syncarm_msg_Telecommand& tc) noexcept {
  if (tc.length > sizeof(tc.data)) return TcStatus::kBadLength;
  switch (static_cast<TcKind>(tc.kind)) {
    case TcKind::kMode:
      if (tc.arg0 > 2 || tc.crc != 0) return TcStatus::kBadArgument;
      return tc.length == 0 ? TcStatus::kOk : TcStatus::kBadLength;
    case TcKind::kChunk:
      return TcStatus::kOk;  // offset, length and CRC are the table service's checks
    case TcKind::kBeginUpload:
      if (tc.crc != 0) return TcStatus::kBadArgument;  // no data, so no CRC
      return tc.length == 0 ? TcStatus::kOk : TcStatus::kBadLength;
    case TcKind::kCommit:
    case TcKind::kRollback:
    case TcKind::kShutdown:
    case TcKind::kPing:
      if (tc.arg0 != 0 || tc.crc != 0) return TcStatus::kBadArgument;
      return tc.length == 0 ? TcStatus::kOk : TcStatus::kBadLength;
  }
  return TcStatus::kBadKind;
}

/// The checks of seq against the source's order, then of every other field.
TcStatus checkSeqAndFields(const syncarm_msg_Telecommand& tc, std::uint32_t lastSeq) noexcept {
  if (tc.seq == 0) return TcStatus::kBadSeq;
  if (tc.seq < lastSeq) return TcStatus::kStaleSeq;
  return checkFields(tc);
}

void put32(std::uint8_t* p, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

}  // namespace

std::uint32_t tcDigest(const syncarm_msg_Telecommand& tc) noexcept {
  std::uint8_t head[25];
  put32(head + 0, tc.run_id);
  put32(head + 4, tc.source);
  put32(head + 8, tc.seq);
  put32(head + 12, tc.arg0);
  put32(head + 16, tc.crc);
  put32(head + 20, tc.length);
  head[24] = tc.kind;
  const std::size_t n = tc.length < sizeof(tc.data) ? tc.length : sizeof(tc.data);
  return nn::crc32c(tc.data, n, nn::crc32c(head, sizeof(head)));
}

TelecommandHandler::Source* TelecommandHandler::find(std::uint32_t id) noexcept {
  for (Source& s : m_sources) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

TelecommandHandler::Source* TelecommandHandler::claim(std::uint32_t id) noexcept {
  Source* s = find(0);  // a free slot
  if (s != nullptr) *s = Source{id, 0, 0, {}};
  return s;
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
                                 tables::TableStatus ts, std::uint32_t lastSeq,
                                 syncarm_msg_TelecommandAck& ack) const noexcept {
  std::memset(&ack, 0, sizeof(ack));
  ack.run_id = m_runId;
  ack.source = tc.source;
  ack.seq = tc.seq;
  ack.kind = tc.kind;
  ack.accepted = s == TcStatus::kOk ? 1 : 0;
  ack.status = static_cast<std::uint16_t>(s);
  ack.digest = tcDigest(tc);
  ack.table_status = static_cast<std::uint16_t>(ts);
  ack.image_version = m_tables.activeVersion();
  ack.bytes_received = m_tables.bytesReceived();
  ack.last_seq = lastSeq;
  const char* why = s == TcStatus::kTableRejected ? tables::toString(ts) : toString(s);
  std::snprintf(ack.reason, sizeof(ack.reason), "%s", why);
}

void TelecommandHandler::record(const syncarm_msg_Telecommand& tc, TcStatus s) noexcept {
  if (s == TcStatus::kOk) {
    ++m_accepted;
    m_events.report(events::kTcAccepted, exec::Severity::kActivityLo,
                    static_cast<std::int32_t>(tc.seq), tc.kind);
    return;
  }
  ++m_rejected;
  if (s == TcStatus::kBadSource || s == TcStatus::kTooManySources || s == TcStatus::kSeqReused) {
    m_events.report(events::kTcSourceRejected, exec::Severity::kWarningLo,
                    static_cast<std::int32_t>(tc.source), static_cast<std::int32_t>(s));
  }
  m_events.report(events::kTcRejected, exec::Severity::kWarningLo,
                  static_cast<std::int32_t>(tc.seq), static_cast<std::int32_t>(s));
}

void TelecommandHandler::reject(const syncarm_msg_Telecommand& tc, TcStatus s,
                                std::uint32_t lastSeq, syncarm_msg_TelecommandAck& ack) noexcept {
  fillAck(tc, s, tables::TableStatus::kOk, lastSeq, ack);
  record(tc, s);
}

TcResult TelecommandHandler::handle(const syncarm_msg_Telecommand& tc,
                                    syncarm_msg_TelecommandAck& ack) noexcept {
  TcResult r;
  if (tc.run_id != m_runId) return r;  // another run's command: not ours to answer
  r.reply = true;
  if (tc.source == 0) {
    reject(tc, TcStatus::kBadSource, 0, ack);
    return r;
  }
  Source* src = find(tc.source);
  const std::uint32_t lastSeq = src != nullptr ? src->lastSeq : 0;
  if (tc.kind == static_cast<std::uint8_t>(TcKind::kPing)) {
    // PING is outside the seq order: a new ground session learns last_seq from it.
    // Its other fields are checked like any command's (it takes no argument, no data).
    const TcStatus s = checkFields(tc);
    fillAck(tc, s, tables::TableStatus::kOk, lastSeq, ack);
    if (s != TcStatus::kOk) record(tc, s);  // an ok PING leaves no trace
    return r;
  }
  const std::uint32_t digest = tcDigest(tc);
  if (src != nullptr && tc.seq != 0 && tc.seq == lastSeq) {
    if (digest == src->lastDigest) {  // a resend: answer again, do not execute twice
      ack = src->lastAck;
    } else {  // another command on a seq already used: never executed
      reject(tc, TcStatus::kSeqReused, lastSeq, ack);
    }
    return r;
  }
  TcStatus s = checkSeqAndFields(tc, lastSeq);
  if (s == TcStatus::kOk && src == nullptr) {
    src = claim(tc.source);
    if (src == nullptr) s = TcStatus::kTooManySources;
  }
  if (s != TcStatus::kOk) {
    reject(tc, s, lastSeq, ack);
    return r;
  }
  tables::TableStatus ts = tables::TableStatus::kOk;
  s = execute(tc, ts, r);
  src->lastSeq = tc.seq;
  src->lastDigest = digest;
  fillAck(tc, s, ts, tc.seq, ack);
  record(tc, s);  // executed: a mode or table refusal is recorded as the answer too
  src->lastAck = ack;
  return r;
}

}  // namespace syncarm::io
