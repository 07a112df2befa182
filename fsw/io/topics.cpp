#include "fsw/io/topics.hpp"

#include <cmath>

namespace syncarm::io {

IoStatus Topics::create(DdsDomain& d) noexcept {
  nav = d.topic(&syncarm_msg_NavState_desc, "syncarm_NavState");
  joint = d.topic(&syncarm_msg_JointState_desc, "syncarm_JointState");
  wrench = d.topic(&syncarm_msg_BaseWrench_desc, "syncarm_BaseWrench");
  torques = d.topic(&syncarm_msg_JointTorques_desc, "syncarm_JointTorques");
  telemetry = d.topic(&syncarm_msg_Telemetry_desc, "syncarm_Telemetry");
  tc = d.topic(&syncarm_msg_Telecommand_desc, "syncarm_Telecommand");
  ack = d.topic(&syncarm_msg_TelecommandAck_desc, "syncarm_TelecommandAck");
  episodeCmd = d.topic(&syncarm_msg_EpisodeCommand_desc, "syncarm_EpisodeCommand");
  episodeStatus = d.topic(&syncarm_msg_EpisodeStatus_desc, "syncarm_EpisodeStatus");
  for (dds_entity_t t :
       {nav, joint, wrench, torques, telemetry, tc, ack, episodeCmd, episodeStatus}) {
    if (t < 0) return IoStatus::kDdsError;
  }
  return IoStatus::kOk;
}

bool allFinite(const double* a, int n) noexcept {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(a[i])) return false;
  }
  return true;
}

}  // namespace syncarm::io
