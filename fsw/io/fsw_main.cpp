// syncarm-fsw: the flight process of the SIL (fsw/io/flight_app.hpp).
//   syncarm-fsw --domain D [--run-id R] [--guidance dls|policy] --trust KEY.pub [--trust ...]
//               [--store FILE] [--config scenario.json] [--stale-timeout-ms MS]
//               [--joint-bus dds|can] [--can-transport socketcan|udp] [--can-if IF]
//               [--can-udp-ports LOCAL:REMOTE] [--tpdo-wait-ms MS]
// Init code: reads the scenario file (gains, limits, thresholds, rates) and
// the URDF, opens the joint bus, then hands over to the allocation-free flight app.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <string>

#include "fsw/io/flight_app.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "hil/can/socketcan_port.hpp"
#include "hil/can/udp_port.hpp"
#include "hil/canopen/can_joint_bus.hpp"
#include "sim/config/scenario_config.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace {

using namespace syncarm;

io::FlightApp g_app;        // static storage: ~4 MB of slots, ports, health
model::RobotModel g_model;  // the controller's model (outlives the app)

// The CAN joint bus, in static storage too (built once at init).
hil::can::UdpCanPort g_udp;
hil::can::SocketCanPort g_socketcan;
std::optional<hil::canopen::Master> g_master;
std::optional<hil::canopen::CanJointBus> g_canBus;

struct CanOptions {
  bool enabled = false;
  bool udp = true;
  std::string ifName = "vcan0";
  std::uint16_t localPort = 0, remotePort = 0;
  std::int64_t tpdoWaitUs = 2'000'000;  // lockstep: the sim steps before the drives answer
};

/// Opens the port, builds master + bus. Returns 0 or an exit code (message on stderr).
int openCanBus(const CanOptions& c, io::FlightOptions& o) {
  hil::can::CanPort* port = nullptr;
  hil::can::Status s;
  if (c.udp) {
    s = g_udp.open("127.0.0.1", c.localPort, c.remotePort);
    if (s == hil::can::Status::kOk) s = g_udp.setTxBatching(true);  // a tick's frames: 1 datagram
    port = &g_udp;
  } else {
    s = g_socketcan.open(c.ifName.c_str());
    port = &g_socketcan;
  }
  if (s != hil::can::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: CAN %s open failed: %s (%s)%s\n",
                 c.udp ? "CAN-over-UDP" : c.ifName.c_str(), hil::can::toString(s),
                 std::strerror(port->stats().lastErrno),
                 c.udp ? "" : "; without CAN in the kernel use --can-transport udp");
    return 3;
  }
  g_master.emplace(*port);
  g_canBus.emplace(*g_master, c.tpdoWaitUs);
  o.jointBus = &*g_canBus;
  return 0;
}

/// `v` is `first` (isFirst = true) or `second` (false); returns false for anything else.
bool oneOf(const char* v, const char* first, const char* second, bool& isFirst) {
  isFirst = std::strcmp(v, first) == 0;
  return isFirst || std::strcmp(v, second) == 0;
}

bool parsePorts(const char* v, CanOptions& c) {
  unsigned local = 0, remote = 0;
  char tail = 0;
  if (std::sscanf(v, "%u:%u%c", &local, &remote, &tail) != 2 || local == 0 || remote == 0 ||
      local > 65535 || remote > 65535) {
    return false;
  }
  c.localPort = static_cast<std::uint16_t>(local);
  c.remotePort = static_cast<std::uint16_t>(remote);
  return true;
}

int usage(const char* why) {
  std::fprintf(
      stderr,
      "syncarm-fsw: %s\nusage: syncarm-fsw --domain D [--run-id R] [--guidance dls|policy] "
      "--trust KEY.pub [--store FILE] [--config FILE] [--stale-timeout-ms MS]\n"
      "       [--joint-bus dds|can] [--can-transport socketcan|udp] [--can-if IF]\n"
      "       [--can-udp-ports LOCAL:REMOTE] [--tpdo-wait-ms MS]\n",
      why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  io::FlightOptions o;
  std::string config = SYNCARM_SOURCE_DIR "/sim/models/scenario.json";
  std::string store = "out/fsw/policy.img";
  bool haveDomain = false;
  CanOptions can;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (i + 1 >= argc) return usage(("missing value for " + a).c_str());
      const char* v = argv[++i];
      if (a == "--domain") {
        o.domainId = static_cast<std::uint32_t>(std::stoul(v));
        haveDomain = true;
      } else if (a == "--run-id") {
        o.runId = static_cast<std::uint32_t>(std::stoul(v));
      } else if (a == "--guidance") {
        if (!oneOf(v, "policy", "dls", o.policy)) return usage("--guidance must be dls or policy");
      } else if (a == "--trust") {
        if (o.keys.count == nn::TrustedKeys::kCapacity) return usage("too many --trust keys");
        o.keys.keys[o.keys.count++] = image::readPublicKey(v);
      } else if (a == "--store") {
        store = v;
      } else if (a == "--config") {
        config = v;
      } else if (a == "--stale-timeout-ms") {
        o.staleTimeoutNs = static_cast<std::int64_t>(std::stol(v)) * 1'000'000;
      } else if (a == "--joint-bus") {
        if (!oneOf(v, "can", "dds", can.enabled)) return usage("--joint-bus must be dds or can");
      } else if (a == "--can-transport") {
        if (!oneOf(v, "udp", "socketcan", can.udp))
          return usage("--can-transport must be socketcan or udp");
      } else if (a == "--can-if") {
        can.ifName = v;
      } else if (a == "--can-udp-ports") {
        if (!parsePorts(v, can)) return usage("--can-udp-ports must be LOCAL:REMOTE (1..65535)");
      } else if (a == "--tpdo-wait-ms") {
        can.tpdoWaitUs = static_cast<std::int64_t>(std::stol(v)) * 1000;
      } else {
        return usage(("unknown option " + a).c_str());
      }
    }
    if (!haveDomain) return usage("--domain is required");
    if (o.domainId > io::kMaxDomainId) return usage("--domain must be 0..232");
    const sim::ScenarioConfig cfg = sim::loadScenarioConfig(config);
    const model::LoadResult lr = model::loadUrdfFile(cfg.urdfPath.c_str(), g_model);
    if (!lr.ok()) {
      std::fprintf(stderr, "syncarm-fsw: %s: %s\n", cfg.urdfPath.c_str(), lr.message.data());
      return 2;
    }
    const sim::ScenarioParams& p = cfg.campaign("nominal");
    o.gnc.model = &g_model;
    o.gnc.gains = {cfg.baseKp, cfg.baseKd, cfg.armKp, cfg.armKd};
    o.gnc.limits = {cfg.baseTorqueMax, cfg.baseForceMax, cfg.jointTorqueMax, cfg.jointRateCmdMax};
    o.gnc.thresholds = {cfg.successPosition, cfg.successAngle, cfg.successHold};
    o.gnc.controlPeriod = cfg.controlPeriod;
    o.gnc.ticksPerStep = static_cast<std::uint32_t>(std::lround(p.agentStepS / cfg.controlPeriod));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm-fsw: %s\n", e.what());
    return 2;
  }
  if (o.keys.count == 0) return usage("at least one --trust KEY.pub is required");
  if (can.enabled && can.udp && can.localPort == 0)
    return usage("--can-transport udp needs --can-udp-ports LOCAL:REMOTE");
  if (can.enabled) {
    if (const int rc = openCanBus(can, o); rc != 0) return rc;
  }
  static std::string storeCopy = store;  // outlives the app
  o.storePath = storeCopy.c_str();
  if (const int rc = g_app.init(o); rc != 0) return rc;
  std::fprintf(stderr, "syncarm-fsw: up on domain %u, run %u, guidance %s, joint bus %s\n",
               o.domainId, o.runId, o.policy ? "policy" : "dls",
               !can.enabled ? "DDS" : (can.udp ? "CAN-over-UDP" : can.ifName.c_str()));
  return g_app.run();
}
