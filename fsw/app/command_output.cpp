#include "fsw/app/command_output.hpp"

namespace syncarm::app {

io::IoStatus CommandOutput::prepare(io::DdsDomain& d, const io::Topics& t, std::uint32_t runId,
                                    io::JointBus& bus) noexcept {
  m_bus = &bus;
  m_runId = runId;
  m_out.run_id = runId;
  return m_wrench.prepare(d, t.wrench, io::QosProfile::kStream, m_out);
}

void CommandOutput::send(const ActuatorFrame& a, bool last, bool resend) noexcept {
  if (a.valid == 0) return;
  m_out.run_id = m_runId;
  m_out.episode = a.episode;
  m_out.tick = a.tick;
  for (std::size_t i = 0; i < 3; ++i) {
    m_out.n0[i] = a.tau[i];
    m_out.f0[i] = a.tau[3 + i];
  }
  (void)m_wrench.write(m_out);  // failure logged; the sim resends the tick
  io::JointCommand jc;
  jc.episode = a.episode;
  jc.tick = a.tick;
  jc.last = last;
  for (std::size_t i = 0; i < 7; ++i) jc.tau[i] = a.tau[6 + i];
  (void)(resend ? m_bus->resendTorques(jc) : m_bus->sendTorques(jc));  // as above
}

}  // namespace syncarm::app
