// syncarm-fsw: the SIL flight process. Init code: the command line
// (fsw_cli.hpp), the flight table (fsw/config), the URDF of the controller's
// model, the trusted keys, the joint bus's options (DDS, or CANopen over
// SocketCAN / CAN-over-UDP); then the topology (flight_topology.hpp: every
// instance and connection) is initialized and runs the allocation-free
// flight loop.
#include <malloc.h>

#include <array>
#include <cstdio>

#include "fsw/app/flight_topology.hpp"
#include "fsw/app/fsw_cli.hpp"
#include "fsw/config/flight_config.hpp"
#include "fsw/io/io_config.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "fsw/nn/key_file.hpp"

namespace {

using namespace syncarm;

app::FlightTopology g_app;  // static storage: ~4 MB of slots, ports, health
model::RobotModel g_model;  // the controller's model (outlives the app)
config::FlightConfig g_config;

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
  o.table = g_config;
  return 0;
}

/// Reads the --trust files into `keys` and names each on stderr (key id,
/// file). A committed test key gets a loud warning, or, with --flight, a
/// refusal. Returns 0 or 2 (message on stderr).
int loadTrustedKeys(const app::FswCli& c, nn::TrustedKeys& keys) {
  for (std::size_t i = 0; i < c.trustCount; ++i) {
    std::array<std::uint8_t, nn::kPublicKeySize>& k = keys.keys[keys.count];
    const nn::KeyFileStatus s = nn::readPublicKeyFile(c.trust[i], k);
    if (s != nn::KeyFileStatus::kOk) {
      std::fprintf(stderr, "syncarm-fsw: --trust %s: %s\n", c.trust[i], nn::toString(s));
      return 2;
    }
    ++keys.count;
    const nn::CommittedTestKey* t = nn::findCommittedTestKey(k);
    std::fprintf(stderr, "syncarm-fsw: trusts key %s (%s)%s%s\n", nn::keyIdHex(k).data(),
                 c.trust[i], t != nullptr ? ": the committed TEST key " : "",
                 t != nullptr ? t->name : "");
    if (t == nullptr) continue;
    const char* test = t->name;
    if (c.flight) {
      std::fprintf(stderr,
                   "syncarm-fsw: --flight: refusing to start: %s is the committed test key %s "
                   "(tests/data/keys), whose secret key is public; trust a flight key "
                   "(docs/key-custody.md)\n",
                   c.trust[i], test);
      return 2;
    }
    std::fprintf(stderr,
                 "syncarm-fsw: WARNING: trusting the committed test key %s: anyone can sign an "
                 "image it accepts; not for flight (--flight refuses it; docs/key-custody.md)\n",
                 test);
  }
  return 0;
}

/// One WARNING_HI event per trusted committed test key (after init: the log is up).
void reportTestKeys(const nn::TrustedKeys& keys, exec::EventSink& log) {
  for (std::size_t i = 0; i < keys.count; ++i) {
    if (const nn::CommittedTestKey* t = nn::findCommittedTestKey(keys.keys[i]); t != nullptr) {
      log.report(nn::kTestKeyTrusted, exec::Severity::kWarningHi, static_cast<std::int32_t>(i),
                 static_cast<std::int32_t>(t - nn::kCommittedTestKeys.data()));
    }
  }
}

}  // namespace

#if defined(SYNCARM_ALLOC_TRACE)
extern "C" void syncarm_alloc_trace_arm() noexcept;  // tests/support/alloc_trace.hpp
extern "C" void syncarm_alloc_trace_report() noexcept;
#endif

int main(int argc, char** argv) {
  // A fixed mmap threshold (glibc otherwise raises it to the largest block
  // freed): Cyclone's receive buffers (32 KiB, fsw/io/io_config.hpp) are then
  // mapped and unmapped whole, never left resident in a thread arena.
  (void)mallopt(M_MMAP_THRESHOLD, io::kDdsReceiveBufferBytes);  // 0 only for a bad value
  app::FswCli cli;
  if (!app::parseFswCli(argc, argv, cli)) return app::fswUsage(cli.error);
  if (cli.help) return app::fswHelp();
  app::FlightOptions o;
  o.domainId = cli.domainId;
  o.runId = cli.runId;
  o.policy = cli.policy;
  o.storePath = cli.store;
  o.staleTimeoutNs = cli.staleTimeoutNs;
  o.ioSpinNs = cli.ioSpinNs;
  o.cpu = cli.cpu;
  o.jointBus = {cli.can,           cli.canUdp,     cli.canIf, cli.canLocalPort,
                cli.canRemotePort, cli.tpdoWaitUs, cli.ioSpinNs / 1000};
  const char* table = cli.flightConfig != nullptr ? cli.flightConfig
                                                  : SYNCARM_SOURCE_DIR "/fsw/config/flight.cfg";
  if (const int rc = loadConfig(table, o); rc != 0) return rc;
  if (const int rc = loadTrustedKeys(cli, o.keys); rc != 0) return rc;
  if (const int rc = g_app.init(o); rc != 0) return rc;
  reportTestKeys(o.keys, g_app.core.eventLog);
  std::fprintf(stderr, "syncarm-fsw: up on domain %u, run %u, guidance %s, D = %u, joint bus %s\n",
               o.domainId, o.runId, o.policy ? "policy" : "dls", o.table.guidanceDeadlineTicks,
               !cli.can ? "DDS" : (cli.canUdp ? "CAN-over-UDP" : cli.canIf));
#if defined(SYNCARM_ALLOC_TRACE)
  // Only the allocation-counting build (syncarm-fsw-alloccount, tests/soak):
  // counts per thread from here, after start(), to the loop's end.
  syncarm_alloc_trace_arm();
  const int rc = g_app.run();
  syncarm_alloc_trace_report();
  return rc;
#else
  return g_app.run();
#endif
}
