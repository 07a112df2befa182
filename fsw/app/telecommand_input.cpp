#include "fsw/app/telecommand_input.hpp"

namespace syncarm::app {

io::IoStatus TelecommandInput::prepare(io::DdsDomain& d, const io::Topics& t,
                                       std::uint32_t runId) noexcept {
  m_handler.setRunId(runId);
  if (m_reader.prepare(d, t.tc, io::QosProfile::kCommand, true) != io::IoStatus::kOk) {
    return io::IoStatus::kDdsError;
  }
  m_ack.run_id = runId;
  return m_ackWriter.prepare(d, t.ack, io::QosProfile::kCommand, m_ack);
}

TcOutcome TelecommandInput::poll() noexcept {
  TcOutcome out;
  (void)m_reader.take([&](const syncarm_msg_Telecommand& tc) {
    const io::TcResult r = m_handler.handle(tc, m_ack);
    if (!r.reply) return;
    if (r.modeCommanded) {
      out.modeCommanded = true;
      out.mode = r.mode;
    }
    out.shutdown = out.shutdown || r.shutdown;
    (void)m_ackWriter.write(m_ack);  // a failure is logged; the ground resends
  });
  return out;
}

}  // namespace syncarm::app
