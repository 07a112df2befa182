// syncarm-fsw: the SIL flight process (flight_topology.hpp). Init code: the
// command line (fsw_cli.hpp), the flight table (fsw/config), the URDF of the
// controller's model, the joint bus (DDS, or CANopen over SocketCAN /
// CAN-over-UDP), the trusted keys; then the allocation-free flight loop.
#include <cstdio>
#include <cstring>
#include <optional>

#include "fsw/app/flight_loop.hpp"
#include "fsw/app/fsw_cli.hpp"
#include "fsw/can/socketcan_port.hpp"
#include "fsw/can/udp_port.hpp"
#include "fsw/canopen/can_joint_bus.hpp"
#include "fsw/config/flight_config.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "fsw/nn/key_file.hpp"

namespace {

using namespace syncarm;

app::FlightTopology g_app;  // static storage: ~4 MB of slots, ports, health
model::RobotModel g_model;  // the controller's model (outlives the app)
config::FlightConfig g_config;

// The CAN joint bus, in static storage too (built once at init).
can::UdpCanPort g_udp;
can::SocketCanPort g_socketcan;
std::optional<canopen::Master> g_master;
std::optional<canopen::CanJointBus> g_canBus;

/// Opens the port, builds master + bus. Returns 0 or an exit code (message on stderr).
int openCanBus(const app::FswCli& c, app::FlightOptions& o) {
  can::CanPort* port = nullptr;
  can::Status s;
  if (c.canUdp) {
    s = g_udp.open("127.0.0.1", c.canLocalPort, c.canRemotePort);
    if (s == can::Status::kOk) s = g_udp.setTxBatching(true);  // a tick's frames: 1 datagram
    port = &g_udp;
  } else {
    s = g_socketcan.open(c.canIf);
    port = &g_socketcan;
  }
  if (s != can::Status::kOk) {
    std::fprintf(stderr, "syncarm-fsw: CAN %s open failed: %s (%s)%s\n",
                 c.canUdp ? "CAN-over-UDP" : c.canIf, can::toString(s),
                 std::strerror(port->stats().lastErrno),
                 c.canUdp ? "" : "; without CAN in the kernel use --can-transport udp");
    return 3;
  }
  g_master.emplace(*port);
  g_canBus.emplace(*g_master, c.tpdoWaitUs);
  o.jointBus = &*g_canBus;
  return 0;
}

/// The flight table and the URDF into `o`. Returns 0 or 2 (message on stderr).
int loadConfig(const char* path, app::FlightOptions& o) {
  const config::FlightConfigResult r = config::loadFlightConfig(path, g_config);
  if (!r.ok()) {
    char why[768];
    (void)config::describe(r, path, why, sizeof why);  // file:line: key: reason
    std::fprintf(stderr, "syncarm-fsw: %s\n", why);
    return 2;
  }
  const model::LoadResult lr = model::loadUrdfFile(g_config.urdfPath.data(), g_model);
  if (!lr.ok()) {
    std::fprintf(stderr, "syncarm-fsw: %s: %s\n", g_config.urdfPath.data(), lr.message.data());
    return 2;
  }
  o.model = &g_model;
  o.gains = g_config.gains;
  o.limits = g_config.limits;
  o.thresholds = g_config.thresholds;
  o.singularityThreshold = g_config.singularityThreshold;
  o.staleLimit = g_config.navStaleLimitTicks;
  o.guidanceDeadline = g_config.guidanceDeadlineTicks;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  app::FswCli cli;
  if (!app::parseFswCli(argc, argv, cli)) return app::fswUsage(cli.error);
  app::FlightOptions o;
  o.domainId = cli.domainId;
  o.runId = cli.runId;
  o.policy = cli.policy;
  o.storePath = cli.store;
  o.staleTimeoutNs = cli.staleTimeoutNs;
  const char* table = cli.flightConfig != nullptr ? cli.flightConfig
                                                  : SYNCARM_SOURCE_DIR "/fsw/config/flight.cfg";
  if (const int rc = loadConfig(table, o); rc != 0) return rc;
  for (std::size_t i = 0; i < cli.trustCount; ++i) {
    const nn::KeyFileStatus k = nn::readPublicKeyFile(cli.trust[i], o.keys.keys[o.keys.count]);
    if (k != nn::KeyFileStatus::kOk) {
      std::fprintf(stderr, "syncarm-fsw: --trust %s: %s\n", cli.trust[i], nn::toString(k));
      return 2;
    }
    ++o.keys.count;
  }
  if (cli.can) {
    if (const int rc = openCanBus(cli, o); rc != 0) return rc;
  }
  if (const int rc = g_app.init(o); rc != 0) return rc;
  std::fprintf(stderr, "syncarm-fsw: up on domain %u, run %u, guidance %s, D = %u, joint bus %s\n",
               o.domainId, o.runId, o.policy ? "policy" : "dls", o.guidanceDeadline,
               !cli.can ? "DDS" : (cli.canUdp ? "CAN-over-UDP" : cli.canIf));
  static app::FlightLoop loop(g_app);
  return loop.run();
}
