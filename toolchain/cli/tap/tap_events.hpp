#pragma once
// The live page's event log, derived on the ground. The FSW's event log
// (fsw/exec/event_log.hpp) has no DDS topic: telemetry carries only its
// counters (events_stored, events_suppressed). So the tap turns what
// telemetry and the episode status do show into events: a mode change, a
// hold and its reason, a new overrun, deadline miss, guidance fault,
// rejected telecommand or sample, a joint-drive fault, a policy swap, the
// first entry into the success box, an episode starting and ending, and an
// FSW restart (telemetry seq going back). Pure: no DDS.
#include <optional>
#include <string>
#include <vector>

#include "syncarm.h"

namespace syncarm::tap {

/// One derived event, already as a JSON line: {"type":"event","severity":
/// "info"|"warning","source":"telemetry"|"status"|"tap","t_s","text"}.
std::string eventLine(const char* severity, const char* source, double tS,
                      const std::string& text);

class EventDeriver {
 public:
  /// Events between the previous frame (if any) and `t`, oldest first.
  std::vector<std::string> onTelemetry(const syncarm_msg_Telemetry& t);
  /// Events of a status change (a repeat of the same state gives none).
  std::vector<std::string> onStatus(const syncarm_msg_EpisodeStatus& s);
  /// True for a "running" status of an episode already done or aborted, answering
  /// a later command: the sim answers a resent command (the launcher's SHUTDOWN,
  /// sent three times) with state 1 of its last episode (sim/dds/sim_server.cpp
  /// pollCommands); not news. A new sim (a new launcher) starts again at seq 1.
  bool staleStatus(const syncarm_msg_EpisodeStatus& s) const {
    return m_lastStatus && m_lastStatus->state >= 2 && s.state == 1 &&
           s.episode == m_lastStatus->episode && s.seq > m_lastStatus->seq;
  }

 private:
  void counters(const syncarm_msg_Telemetry& p, const syncarm_msg_Telemetry& t,
                std::vector<std::string>& out) const;
  std::optional<syncarm_msg_Telemetry> m_last;
  std::optional<syncarm_msg_EpisodeStatus> m_lastStatus;
};

}  // namespace syncarm::tap
