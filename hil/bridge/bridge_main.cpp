// syncarm-bridge: the 7 virtual joint drives of the SIL (SPEC §8): CANopen
// nodes on the CAN side (SocketCAN, one socket per drive; or CAN-over-UDP),
// the simulator's joints over DDS on the other (sim_joints.hpp).
//   syncarm-bridge --domain D [--run-id R] [--can-transport socketcan|udp] [--can-if IF]
//                  [--can-udp-ports LOCAL:REMOTE] [--torque-limit NM] [--config FILE]
//                  [--fault silent|no-heartbeat|bus-off|bus-silent|garbage --fault-node N
//                   --fault-tick K]
// Runs until an EpisodeCommand SHUTDOWN or SIGTERM; prints its counters at exit.
// Ground-side process around flight-style parts: exceptions only in option parsing.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstring>

#include "fsw/can/socketcan_port.hpp"
#include "fsw/can/udp_port.hpp"
#include "fsw/exec/rt_thread.hpp"
#include "fsw/io/dds_joint_bus.hpp"
#include "hil/bridge/sim_joints.hpp"
#include "sim/config/scenario_config.hpp"

namespace {

using namespace syncarm;
namespace co = hil::canopen;

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

struct Options {
  std::uint32_t domain = 0, runId = 1;
  std::string transport = "udp", ifName = "vcan0", ports, config;
  double torqueLimit = 0.0;  // 0: the scenario's joint torque limit
  std::string fault;
  int faultNode = 1;
  std::uint32_t faultTick = 0;
  int stateWaitMs = 20000;  // as the sim's abort time: a loaded host must not drop a SYNC
  int spinUs = 0;           // DDS waits and CAN-over-UDP receives poll this long before blocking
  int cpu = -1;             // every thread on this CPU (-1: none pinned)
};

/// Fault injection for the SIL fault tests (decorates the sim joints), from
/// the state of `faultTick` on: node `faultNode` goes silent or stops its
/// heartbeat; or a bus-off error frame is tunneled once (CAN-over-UDP carries
/// error frames); or every drive goes silent at once, no error frame (a
/// bus-off behind real cannelloni, which forwards none); or every SYNC is
/// followed by three frames the master must ignore and count (unknown
/// COB-ID, TPDO1 with a wrong DLC, extended id).
class FaultAt final : public hil::bridge::JointIo {
 public:
  FaultAt(hil::bridge::SimJoints& sim, const Options& o) : m_sim(sim), m_o(o) {}
  void attach(hil::bridge::DriveSet& d, can::CanPort& port) {
    m_drives = &d;
    m_port = &port;
  }
  bool step(std::span<const double> tau, std::span<double> q,
            std::span<double> qd) noexcept override {
    const bool ok = m_sim.step(tau, q, qd);
    if (!ok || m_o.fault.empty() || m_sim.last().tick < m_o.faultTick) return ok;
    if (m_o.fault == "garbage") {
      for (const can::CanFrame& f : kGarbage) (void)m_port->send(f);  // refusals don't matter
    } else if (!m_fired) {
      if (m_o.fault == "bus-off") {
        can::CanFrame e{};
        e.id = can::kErrFlag | can::kErrBusOff;
        e.dlc = can::kMaxDlc;
        (void)m_port->send(e);
      } else if (m_o.fault == "bus-silent") {
        for (std::uint8_t n = 1; n <= co::kNodes; ++n) m_drives->node(n).inject().silent = true;
      } else {
        co::NodeFaultInjection& f =
            m_drives->node(static_cast<std::uint8_t>(m_o.faultNode)).inject();
        (m_o.fault == "silent" ? f.silent : f.noHeartbeat) = true;
      }
    }
    if (!m_fired) {
      std::fprintf(stderr, "syncarm-bridge: fault %s injected (node %d) at episode %u tick %u\n",
                   m_o.fault.c_str(), m_o.faultNode, m_sim.last().episode, m_sim.last().tick);
    }
    m_fired = true;
    return ok;
  }

 private:
  static constexpr std::array<can::CanFrame, 3> kGarbage{{
      {0x5A5, 2, {0xDE, 0xAD}},                                // SDO range, node 37: unknown
      {0x182, 3, {1, 2, 3}},                                   // TPDO1 of node 2, DLC 3
      {can::kEffFlag | 0x18FF0001u, 8, {1, 2, 3, 4, 5, 6, 7, 8}},  // 29-bit id: not in the subset
  }};
  hil::bridge::SimJoints& m_sim;
  const Options& m_o;
  hil::bridge::DriveSet* m_drives = nullptr;
  can::CanPort* m_port = nullptr;
  bool m_fired = false;
};

int fail(const char* what, can::Status s) {
  std::fprintf(stderr, "syncarm-bridge: %s: %s\n", what, can::toString(s));
  return 3;
}

// Big (the UDP port's datagram buffer, the DDS samples): static storage.
can::UdpCanPort g_udp;
std::array<can::SocketCanPort, co::kNodes> g_socketcan;
io::DdsDomain g_dds;
io::Topics g_topics;
io::DdsJointBus g_simBus;
io::Reader<syncarm_msg_EpisodeCommand> g_cmdR;

int run(const Options& o) {
  if (o.cpu >= 0 && (!exec::cpuAllowed(o.cpu) || exec::pinSelf(o.cpu) != 0)) {
    std::fprintf(stderr, "syncarm-bridge: cannot pin to CPU %d\n", o.cpu);
    return 2;
  }
  const sim::ScenarioConfig cfg = sim::loadScenarioConfig(o.config);
  const double limit = o.torqueLimit > 0.0 ? o.torqueLimit : cfg.flight.limits.jointTorque;
  if (g_dds.prepare(o.domain, nullptr) != io::IoStatus::kOk ||
      g_dds.setSpin(static_cast<std::int64_t>(o.spinUs) * 1000) != io::IoStatus::kOk ||
      g_topics.create(g_dds) != io::IoStatus::kOk ||
      g_simBus.prepare(g_dds, g_topics, o.runId) != io::IoStatus::kOk ||
      // Not on the waitset: the main loop polls it between services. Attached,
      // a command left in it (the episode's START) kept the waitset triggered,
      // so every SimJoints::step wait for the next state spun until a CPU
      // time slice ran out (the CAN path's 2-5 ms ticks; docs/sil.md).
      g_cmdR.prepare(g_dds, g_topics.episodeCmd, io::QosProfile::kCommand, false) !=
          io::IoStatus::kOk) {
    std::fprintf(stderr, "syncarm-bridge: DDS set-up failed on domain %u\n", o.domain);
    return 3;
  }
  hil::bridge::SimJoints sim(g_dds, g_simBus, static_cast<std::int64_t>(o.stateWaitMs) * 1'000'000);
  FaultAt joints(sim, o);
  hil::bridge::DriveSet drives(joints, limit);
  if (o.transport == "udp") {
    unsigned local = 0, remote = 0;
    if (std::sscanf(o.ports.c_str(), "%u:%u", &local, &remote) != 2 || local == 0 ||
        remote == 0 || local > 65535 || remote > 65535) {
      std::fprintf(stderr, "syncarm-bridge: --can-udp-ports must be LOCAL:REMOTE\n");
      return 2;
    }
    can::Status s = g_udp.open("127.0.0.1", static_cast<std::uint16_t>(local),
                               static_cast<std::uint16_t>(remote));
    if (s == can::Status::kOk) s = g_udp.setTxBatching(true);  // a SYNC's answers: 1 datagram
    if (s == can::Status::kOk) s = g_udp.setRxSpin(o.spinUs);
    if (s != can::Status::kOk) return fail("CAN-over-UDP open", s);
    drives.attachShared(g_udp);
    joints.attach(drives, g_udp);
  } else {
    if (o.fault == "bus-off") {
      std::fprintf(stderr, "syncarm-bridge: --fault bus-off needs CAN-over-UDP (the kernel owns "
                           "SocketCAN error frames)\n");
      return 2;
    }
    std::array<can::CanPort*, co::kNodes> ports{};
    for (std::size_t i = 0; i < co::kNodes; ++i) {
      const can::Status s = g_socketcan[i].open(o.ifName.c_str());
      if (s != can::Status::kOk) {
        std::fprintf(stderr,
                     "syncarm-bridge: SocketCAN %s: %s (%s); without CAN in the kernel use "
                     "--can-transport udp\n",
                     o.ifName.c_str(), can::toString(s), std::strerror(g_socketcan[i].stats().lastErrno));
        return 3;
      }
      ports[i] = &g_socketcan[i];
    }
    drives.attachPerNode(ports);
    joints.attach(drives, g_socketcan[0]);
  }
  if (const can::Status s = drives.configure(); s != can::Status::kOk) return fail("filters", s);
  if (const can::Status s = drives.boot(); s != can::Status::kOk) return fail("boot-up", s);
  std::fprintf(stderr, "syncarm-bridge: up on domain %u, run %u, %s, torque limit %.1f N m\n",
               o.domain, o.runId, o.transport == "udp" ? "CAN-over-UDP" : o.ifName.c_str(), limit);
  bool shutdown = false;
  int rc = 0;
  while (!shutdown && g_stop == 0) {
    const can::Status s = drives.service(100'000);
    if (s != can::Status::kOk) {
      std::fprintf(stderr, "syncarm-bridge: CAN port failed: %s\n", can::toString(s));
      rc = 3;
      break;
    }
    sim.pump();
    (void)g_cmdR.take([&](const syncarm_msg_EpisodeCommand& c) {
      if (c.run_id == o.runId && c.action == 3) shutdown = true;
    });
  }
  const hil::bridge::SimJointsCounters& c = sim.counters();
  const hil::bridge::DriveSetCounters& d = drives.counters();
  std::uint64_t refused = 0, ignored = 0;
  for (std::uint8_t n = 1; n <= co::kNodes; ++n) {
    refused += drives.node(n).counters().refused;
    ignored += drives.node(n).counters().ignored;
  }
  std::fprintf(stderr,
               "syncarm-bridge: %llu SYNCs, %llu frames sent (%llu send errors), %llu states, "
               "%llu torques published, %llu re-published, %llu unanswered SYNCs, %llu episodes, "
               "%llu torque commands refused, %llu frames ignored\n",
               static_cast<unsigned long long>(d.syncs), static_cast<unsigned long long>(d.txFrames),
               static_cast<unsigned long long>(d.txErrors), static_cast<unsigned long long>(c.states),
               static_cast<unsigned long long>(c.published),
               static_cast<unsigned long long>(c.republished),
               static_cast<unsigned long long>(c.timeouts),
               static_cast<unsigned long long>(c.episodes), static_cast<unsigned long long>(refused),
               static_cast<unsigned long long>(ignored));
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"syncarm-bridge: the 7 virtual joint drives (CAN on one side, DDS to the sim)"};
  Options o;
  o.config = SYNCARM_SOURCE_DIR "/sim/models/scenario.json";
  app.add_option("--domain", o.domain, "DDS domain id (0..232)")->required()->check(CLI::Range(0, 232));
  app.add_option("--run-id", o.runId, "run id")->capture_default_str();
  app.add_option("--can-transport", o.transport, "socketcan or udp")
      ->check(CLI::IsMember({"socketcan", "udp"}))
      ->capture_default_str();
  app.add_option("--can-if", o.ifName, "SocketCAN interface")->capture_default_str();
  app.add_option("--can-udp-ports", o.ports, "CAN-over-UDP: LOCAL:REMOTE ports on 127.0.0.1");
  app.add_option("--torque-limit", o.torqueLimit, "drive torque limit, N m (default: the scenario's)");
  app.add_option("--config", o.config, "scenario file")->capture_default_str();
  app.add_option("--fault", o.fault,
                 "inject: silent, no-heartbeat (node), bus-off, bus-silent (all drives), garbage")
      ->check(CLI::IsMember({"silent", "no-heartbeat", "bus-off", "bus-silent", "garbage"}));
  app.add_option("--fault-node", o.faultNode, "node 1..7")->check(CLI::Range(1, 7));
  app.add_option("--fault-tick", o.faultTick, "first episode tick of the fault");
  app.add_option("--state-wait-ms", o.stateWaitMs, "most a SYNC waits for the sim's state")
      ->capture_default_str();
  app.add_option("--cpu", o.cpu, "pin every thread (Cyclone's too) to this CPU (-1: none)")
      ->capture_default_str();
  app.add_option("--spin-us", o.spinUs, "poll DDS this long before blocking in each wait (0..1000)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGINT, onSignal);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm-bridge: %s\n", e.what());
    return 1;
  }
}
