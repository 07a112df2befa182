#pragma once
// The telecommand component (I/O thread, between ticks: the table service's
// command context): Telecommand samples in, each validated and executed by
// io::TelecommandHandler (mode, policy upload, commit, rollback, ping,
// shutdown), its acknowledgement out.
#include <cstdint>

#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/io_config.hpp"
#include "fsw/io/pooled_writer.hpp"
#include "fsw/io/telecommand.hpp"
#include "fsw/io/topics.hpp"

namespace syncarm::app {

/// What the telecommands of one poll did.
struct TcOutcome {
  bool shutdown = false;       ///< a SHUTDOWN was accepted
  bool modeCommanded = false;  ///< a MODE command was accepted
  exec::Mode mode = exec::Mode::kStandby;  ///< the last one's mode
};

class TelecommandInput {
 public:
  /// References outlive the component. Init time.
  TelecommandInput(exec::Executive& ex, tables::TableService& tables,
                   exec::EventSink& events) noexcept
      : m_handler(0, ex, tables, events) {}
  /// The reader (on the domain's waitset) and the ack writer. Init time.
  /// Returns kOk or kDdsError.
  io::IoStatus prepare(io::DdsDomain& d, const io::Topics& t, std::uint32_t runId) noexcept;
  /// Executes and acknowledges every telecommand received. I/O thread.
  TcOutcome poll() noexcept;

  std::uint32_t accepted() const noexcept { return m_handler.accepted(); }
  std::uint32_t rejected() const noexcept { return m_handler.rejected(); }

 private:
  io::TelecommandHandler m_handler;
  io::Reader<syncarm_msg_Telecommand, 2> m_reader;
  io::PooledWriter<syncarm_msg_TelecommandAck, io::kAckPool> m_ackWriter;
  syncarm_msg_TelecommandAck m_ack{};
};

}  // namespace syncarm::app
