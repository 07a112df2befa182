// syncarm-fsw: the flight process of the SIL (fsw/io/flight_app.hpp).
//   syncarm-fsw --domain D [--run-id R] [--guidance dls|policy] --trust KEY.pub [--trust ...]
//               [--store FILE] [--config scenario.json] [--stale-timeout-ms MS]
// Init code: reads the scenario file (gains, limits, thresholds, rates) and
// the URDF, then hands over to the allocation-free flight app.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "fsw/io/flight_app.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "sim/config/scenario_config.hpp"
#include "toolchain/cli/image/image_writer.hpp"

namespace {

using namespace syncarm;

io::FlightApp g_app;        // static storage: ~4 MB of slots, ports, health
model::RobotModel g_model;  // the controller's model (outlives the app)

int usage(const char* why) {
  std::fprintf(
      stderr,
      "syncarm-fsw: %s\nusage: syncarm-fsw --domain D [--run-id R] [--guidance dls|policy] "
      "--trust KEY.pub [--store FILE] [--config FILE] [--stale-timeout-ms MS]\n",
      why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  io::FlightOptions o;
  std::string config = SYNCARM_SOURCE_DIR "/sim/models/scenario.json";
  std::string store = "out/fsw/policy.img";
  bool haveDomain = false;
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
        if (std::strcmp(v, "policy") == 0)
          o.policy = true;
        else if (std::strcmp(v, "dls") != 0)
          return usage("--guidance must be dls or policy");
      } else if (a == "--trust") {
        if (o.keys.count == nn::TrustedKeys::kCapacity) return usage("too many --trust keys");
        o.keys.keys[o.keys.count++] = image::readPublicKey(v);
      } else if (a == "--store") {
        store = v;
      } else if (a == "--config") {
        config = v;
      } else if (a == "--stale-timeout-ms") {
        o.staleTimeoutNs = static_cast<std::int64_t>(std::stol(v)) * 1'000'000;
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
  static std::string storeCopy = store;  // outlives the app
  o.storePath = storeCopy.c_str();
  if (const int rc = g_app.init(o); rc != 0) return rc;
  std::fprintf(stderr, "syncarm-fsw: up on domain %u, run %u, guidance %s\n", o.domainId, o.runId,
               o.policy ? "policy" : "dls");
  return g_app.run();
}
