#pragma once
// syncarm-fsw, the flight process of the SIL (SPEC §7-§8): the executive on
// the lockstep time source driven by the simulator's ticks, the GNC task, the
// table service with the network, the telemetry task, and the DDS adapters
// at the edge (nav state in, base wrench out, joint states / torques on the
// joint bus, telecommands in, acknowledgements and telemetry out).
//
// The I/O thread (run()) owns every DDS entity and is the executive's
// external clock: for each new (episode, tick) pair of nav state + joint
// state it writes the NavFrame, releases the tick, waits for the control
// job and sends its commands (lockstep egress). A nav/joint resend of a tick
// already answered is answered again with the same commands. With no fresh
// nav for `staleTimeoutNs` during an episode it releases a tick on stale data
// (the GNC task counts them and holds after 3). Big: give it static storage.
#include <cstdint>

#include "fsw/exec/event_log.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/lockstep_clock.hpp"
#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/dds_joint_bus.hpp"
#include "fsw/io/dls_or_policy.hpp"
#include "fsw/io/gnc_task.hpp"
#include "fsw/io/telecommand.hpp"
#include "fsw/io/telemetry_task.hpp"
#include "fsw/io/topics.hpp"
#include "fsw/tables/table_service.hpp"

namespace syncarm::io {

struct FlightOptions {
  std::uint32_t domainId = 0;
  std::uint32_t runId = 1;
  bool policy = false;  ///< guidance: network (true) or DLS baseline
  GncTaskConfig gnc;    ///< model, gains, limits, ... (guidance/tables/events set here)
  gnc::DlsParams dls;
  nn::TrustedKeys keys;
  const char* storePath = nullptr;            ///< last good image (persisted, loaded at boot)
  std::int64_t staleTimeoutNs = 250'000'000;  ///< lockstep: silence that counts as one missed tick
  /// The joint bus (CAN: hil/canopen/can_joint_bus.hpp), owned by the caller;
  /// nullptr: JointState / JointTorques over DDS straight to the sim.
  JointBus* jointBus = nullptr;
  bool verbose = false;
};

class FlightApp {
 public:
  FlightApp() noexcept;
  /// Init: configures everything, creates the DDS entities, boots the table
  /// service. Returns 0, or an exit code with a message on stderr.
  int init(const FlightOptions& o) noexcept;
  /// The I/O loop until a SHUTDOWN telecommand. Returns the exit code.
  int run() noexcept;

 private:
  void handleTelecommands() noexcept;
  void pollSensors() noexcept;
  void processTick(bool fresh) noexcept;
  void sendCommands(const ActuatorFrame& a, bool resend) noexcept;
  void publishTelemetry(const syncarm_msg_Telemetry& base) noexcept;
  HoldReason holdReason() const noexcept;

  FlightOptions m_o;
  exec::EventLog m_log;
  exec::LockstepClock m_clock;
  exec::Executive m_ex;
  TableEventBridge m_tableEvents;
  tables::TableService m_tables;
  DlsOrPolicy m_guidance;
  exec::Port<NavFrame> m_navPort{"nav"};
  exec::Port<ActuatorFrame> m_actPort{"actuators"};
  exec::Port<GncStatus> m_statusPort{"gnc.status"};
  exec::Port<syncarm_msg_Telemetry> m_tmPort{"telemetry"};
  GncTask m_gnc;
  TelemetryTask m_tmTask;
  DdsDomain m_dds;
  Topics m_topics;
  DdsJointBus m_ddsBus;
  JointBus* m_bus = &m_ddsBus;
  std::uint32_t m_busEpisode = 0;  ///< the episode the joint bus was last started for
  bool m_busFaultReported = false;
  std::uint32_t m_jointMissingTicks = 0;
  Reader<syncarm_msg_NavState> m_navReader;
  Reader<syncarm_msg_Telecommand, 2> m_tcReader;
  Writer<syncarm_msg_BaseWrench> m_wrenchWriter;
  Writer<syncarm_msg_Telemetry> m_tmWriter;
  Writer<syncarm_msg_TelecommandAck> m_ackWriter;
  TelecommandHandler m_tc;
  syncarm_msg_NavState m_nav{};
  JointMeasurement m_joint{};
  bool m_haveNav = false, m_haveJoint = false;
  bool m_answered = false;  ///< the last processed (episode, tick) is known
  std::uint32_t m_lastEpisode = 0, m_lastTick = 0;
  ActuatorFrame m_lastCommands{};
  bool m_inEpisode = false;  ///< between a first tick and the last-tick flag
  std::int64_t m_lastActivityNs = 0;
  std::uint64_t m_execTick = 0;
  std::uint64_t m_navSeq = 0;
  std::uint32_t m_navRejected = 0;
  std::uint32_t m_tmSeq = 0;
  exec::Mode m_lastMode = exec::Mode::kStandby;
  bool m_holdCommanded = false;
  bool m_shutdown = false;
  syncarm_msg_Telemetry m_tm{};
  syncarm_msg_TelecommandAck m_ack{};
  syncarm_msg_BaseWrench m_wrench{};
};

}  // namespace syncarm::io
