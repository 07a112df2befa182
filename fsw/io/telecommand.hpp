#pragma once
// Telecommand handling (SPEC §8-§9): validate every field of a Telecommand
// sample, execute it (mode change, policy upload chunk / commit / rollback,
// ping, shutdown) and fill its acknowledgement with a status. A repeat of
// the last seq is not executed again: its acknowledgement is sent again
// (the ground resends until acknowledged). PING is outside the seq order:
// always answered, never recorded; its ack's last_seq tells a new ground
// session where to continue. Runs in the FSW's I/O thread
// between ticks (the table service's command context). No heap.
#include <cstdint>

#include "fsw/exec/executive.hpp"
#include "fsw/tables/table_service.hpp"
#include "syncarm.h"

namespace syncarm::io {

/// Telecommand kinds (Telecommand.kind).
enum class TcKind : std::uint8_t {
  kMode = 1,
  kBeginUpload = 2,
  kChunk = 3,
  kCommit = 4,
  kRollback = 5,
  kShutdown = 6,
  kPing = 7,
};

/// Acknowledgement statuses (TelecommandAck.status), docs/icd/dds.md.
enum class TcStatus : std::uint16_t {
  kOk = 0,
  kBadSeq = 1,         ///< seq 0
  kStaleSeq = 2,       ///< seq below the last one executed
  kBadKind = 3,        ///< unknown kind
  kBadArgument = 4,    ///< mode out of 0..2, or an argument that must be 0 is not
  kBadLength = 5,      ///< length above 4096, or data on a command that takes none
  kModeRejected = 6,   ///< the transition is not allowed from the current mode
  kTableRejected = 7,  ///< the table service refused (table_status says why)
};

/// Short stable name ("ok", "bad-seq", ...). Never null.
const char* toString(TcStatus s) noexcept;

/// Outcome of one telecommand sample.
struct TcResult {
  bool reply = false;     ///< an ack is to be sent (false: a sample of another run)
  bool shutdown = false;  ///< a SHUTDOWN was accepted
  bool modeCommanded = false;
  exec::Mode mode = exec::Mode::kStandby;  ///< valid when modeCommanded
};

class TelecommandHandler {
 public:
  /// All references outlive the handler. Init time.
  TelecommandHandler(std::uint32_t runId, exec::Executive& ex, tables::TableService& tables,
                     exec::EventSink& events) noexcept
      : m_runId(runId), m_ex(ex), m_tables(tables), m_events(events) {}
  /// Validates and executes `tc`; fills `ack`. I/O thread, between ticks.
  TcResult handle(const syncarm_msg_Telecommand& tc, syncarm_msg_TelecommandAck& ack) noexcept;
  /// The run id commands must carry. Init time.
  void setRunId(std::uint32_t runId) noexcept { m_runId = runId; }
  std::uint32_t accepted() const noexcept { return m_accepted; }
  std::uint32_t rejected() const noexcept { return m_rejected; }

 private:
  TcStatus validate(const syncarm_msg_Telecommand& tc) const noexcept;
  TcStatus execute(const syncarm_msg_Telecommand& tc, tables::TableStatus& ts,
                   TcResult& r) noexcept;
  /// The ack of `tc` with status `s` (table status `ts`) and the state now.
  void fillAck(const syncarm_msg_Telecommand& tc, TcStatus s, tables::TableStatus ts,
               syncarm_msg_TelecommandAck& ack) const noexcept;
  /// Counts and logs a rejection.
  void reject(const syncarm_msg_Telecommand& tc, TcStatus s) noexcept;

  std::uint32_t m_runId;
  exec::Executive& m_ex;
  tables::TableService& m_tables;
  exec::EventSink& m_events;
  std::uint32_t m_lastSeq = 0;
  syncarm_msg_TelecommandAck m_lastAck{};
  std::uint32_t m_accepted = 0;
  std::uint32_t m_rejected = 0;
};

}  // namespace syncarm::io
