#pragma once
// Telecommand handling (SPEC §8-§9): validate every field of a Telecommand
// sample, execute it (mode change, policy upload chunk / commit / rollback,
// ping, shutdown) and fill its acknowledgement with a status.
// Several ground clients: each command carries a source id (non-zero) and a
// seq, and seq order is per source (a fixed table of kMaxSources sources).
// A repeat of a source's last seq is not executed again: when it is the same
// command (same digest) its stored acknowledgement is sent again (the ground
// resends until acknowledged); a different command on that seq is rejected
// (seq-reused). PING is outside the seq order (any seq, 0 included): always
// answered, never recorded; its ack's last_seq (that source's) tells a new
// ground session where to continue. Runs in the FSW's I/O thread between
// ticks (the table service's command context). No heap.
#include <array>
#include <cstddef>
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
  kBadSeq = 1,          ///< seq 0
  kStaleSeq = 2,        ///< seq below the source's last one executed
  kBadKind = 3,         ///< unknown kind
  kBadArgument = 4,     ///< mode out of 0..2, or an arg0 / crc that must be 0 is not
  kBadLength = 5,       ///< length above 4096, or data on a command that takes none
  kModeRejected = 6,    ///< the transition is not allowed from the current mode
  kTableRejected = 7,   ///< the table service refused (table_status says why)
  kBadSource = 8,       ///< source 0
  kTooManySources = 9,  ///< a new source while kMaxSources sources are known
  kSeqReused = 10,      ///< the source's last seq again, with a different command
};

/// Ground clients (sources) the handler keeps a seq order for.
inline constexpr std::size_t kMaxSources = 16;

/// The command's digest (TelecommandAck.digest): CRC-32C over run_id,
/// source, seq, arg0, crc, length (each 4 bytes little-endian), kind
/// (1 byte), then data[0 .. min(length, 4096)). docs/icd/dds.md § Digest.
std::uint32_t tcDigest(const syncarm_msg_Telecommand& tc) noexcept;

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
  /// What the handler keeps of one source: its seq order and the last command executed.
  struct Source {
    std::uint32_t id = 0;  ///< 0: free
    std::uint32_t lastSeq = 0;
    std::uint32_t lastDigest = 0;
    syncarm_msg_TelecommandAck lastAck{};
  };
  /// The slot of source `id` (null when unknown).
  Source* find(std::uint32_t id) noexcept;
  /// A free slot for source `id` (null when kMaxSources are known).
  Source* claim(std::uint32_t id) noexcept;
  TcStatus execute(const syncarm_msg_Telecommand& tc, tables::TableStatus& ts,
                   TcResult& r) noexcept;
  /// The ack of `tc` with status `s` (table status `ts`), the source's
  /// last seq `lastSeq` and the state now.
  void fillAck(const syncarm_msg_Telecommand& tc, TcStatus s, tables::TableStatus ts,
               std::uint32_t lastSeq, syncarm_msg_TelecommandAck& ack) const noexcept;
  /// Counts and logs the outcome `s` of `tc`.
  void record(const syncarm_msg_Telecommand& tc, TcStatus s) noexcept;
  /// Fills the ack of a command refused before execution, counts and logs it.
  void reject(const syncarm_msg_Telecommand& tc, TcStatus s, std::uint32_t lastSeq,
              syncarm_msg_TelecommandAck& ack) noexcept;

  std::uint32_t m_runId;
  exec::Executive& m_ex;
  tables::TableService& m_tables;
  exec::EventSink& m_events;
  std::array<Source, kMaxSources> m_sources{};
  std::uint32_t m_accepted = 0;
  std::uint32_t m_rejected = 0;
};

}  // namespace syncarm::io
