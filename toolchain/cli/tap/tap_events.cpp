#include "toolchain/cli/tap/tap_events.hpp"

#include <cstdio>

#include "fsw/exec/exec_config.hpp"
#include "fsw/exec/rate_group_table.hpp"
#include "toolchain/cli/tap/json_line.hpp"
#include "toolchain/cli/tap/tap_frames.hpp"

namespace syncarm::tap {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// "name +d (total n)" when the counter grew.
void grew(const char* name, std::uint32_t before, std::uint32_t now, double tS,
          std::vector<std::string>& out) {
  if (now <= before) return;
  out.push_back(eventLine("warning", "telemetry", tS,
                          std::string(name) + " +" + std::to_string(now - before) + " (total " +
                              std::to_string(now) + ")"));
}

}  // namespace

std::string eventLine(const char* severity, const char* source, double tS,
                      const std::string& text) {
  return JsonLine().str("type", "event").str("severity", severity).str("source", source)
      .num("t_s", tS).str("text", text).line();
}

std::vector<std::string> EventDeriver::onTelemetry(const syncarm_msg_Telemetry& t) {
  std::vector<std::string> out;
  const double tS = t.episode_tick * exec::kMinorFrameS;
  if (!m_last || t.seq < m_last->seq) {
    out.push_back(eventLine(m_last ? "warning" : "info", "telemetry", tS,
                            std::string(m_last ? "telemetry seq went back (FSW restarted?): "
                                               : "first telemetry frame: ") +
                                "seq " + std::to_string(t.seq) + ", mode " + modeName(t.mode)));
    m_last = t;
    return out;
  }
  const syncarm_msg_Telemetry& p = *m_last;
  if (t.mode != p.mode)
    out.push_back(eventLine(t.mode == 2 ? "warning" : "info", "telemetry", tS,
                            std::string("mode ") + modeName(p.mode) + " -> " + modeName(t.mode) +
                                (t.mode == 2 ? std::string(" (") + holdReasonName(t.hold_reason) +
                                                   ")"
                                             : std::string())));
  else if (t.mode == 2 && t.hold_reason != p.hold_reason)
    out.push_back(eventLine("warning", "telemetry", tS,
                            std::string("hold reason ") + holdReasonName(t.hold_reason)));
  if (t.image_version != p.image_version)
    out.push_back(eventLine("info", "telemetry", tS,
                            "policy image v" + std::to_string(t.image_version) + " active"));
  if (t.first_entry >= 0.0 && p.first_entry < 0.0)
    out.push_back(eventLine("info", "telemetry", tS,
                            "entered the success box at " + fmt("%.1f", t.first_entry) + " s"));
  counters(p, t, out);
  m_last = t;
  return out;
}

void EventDeriver::counters(const syncarm_msg_Telemetry& p, const syncarm_msg_Telemetry& t,
                            std::vector<std::string>& out) const {
  const double tS = t.episode_tick * exec::kMinorFrameS;
  for (std::size_t g = 0; g < exec::kFlightRateGroups.size(); ++g) {
    const std::string n = exec::kFlightRateGroups[g].name;
    grew((n + " overruns").c_str(), p.overruns[g], t.overruns[g], tS, out);
    grew((n + " deadline misses").c_str(), p.deadline_misses[g], t.deadline_misses[g], tS, out);
  }
  grew("guidance faults", p.guidance_faults, t.guidance_faults, tS, out);
  grew("RTA switches to DLS", p.rta_to_recovery, t.rta_to_recovery, tS, out);
  grew("RTA holds", p.rta_to_hold, t.rta_to_hold, tS, out);
  if (t.rta_to_primary > p.rta_to_primary)
    out.push_back(
        eventLine("info", "telemetry", tS,
                  "RTA back to the policy (total " + std::to_string(t.rta_to_primary) + ")"));
  grew("telecommands rejected", p.tc_rejected, t.tc_rejected, tS, out);
  grew("nav samples rejected", p.nav_rejected, t.nav_rejected, tS, out);
  grew("joint samples rejected", p.joint_rejected, t.joint_rejected, tS, out);
  grew("FSW events suppressed", p.events_suppressed, t.events_suppressed, tS, out);
  if (t.joint_faults != p.joint_faults) {
    char bits[8];
    std::snprintf(bits, sizeof bits, "%02x", static_cast<unsigned>(t.joint_faults));
    out.push_back(eventLine(t.joint_faults != 0 ? "warning" : "info", "telemetry", tS,
                            std::string("joint faults 0x") + bits));
  }
}

std::vector<std::string> EventDeriver::onStatus(const syncarm_msg_EpisodeStatus& s) {
  std::vector<std::string> out;
  if (m_lastStatus && m_lastStatus->seq == s.seq && m_lastStatus->state == s.state) {
    m_lastStatus = s;
    return out;
  }
  const double tS = s.tick * exec::kMinorFrameS;
  std::string text = "episode " + std::to_string(s.episode) + " " + episodeStateName(s.state);
  if (s.state == 1) text += " (" + std::to_string(s.total_steps) + " agent steps)";
  if (s.state == 2)
    text += std::string(": success ") + (s.success ? "yes" : "no") + ", final r~_ax " +
            fmt("%.3f", s.final_r_ax * 100) + " cm, r~_tx " + fmt("%.3f", s.final_r_tx * 100) +
            " cm";
  out.push_back(eventLine(s.state == 3 ? "warning" : "info", "status", tS, text));
  m_lastStatus = s;
  return out;
}

}  // namespace syncarm::tap
