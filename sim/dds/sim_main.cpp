// syncarm-sim: the simulator process of the SIL (sim/dds/sim_server.hpp).
//   syncarm-sim --domain D [--run-id R] [--config scenario.json] [--resend-ms MS]
//               [--replay FILE] [--timeline FILE]
// Ground side: exceptions are caught here (message + exit 1).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "sim/dds/sim_server.hpp"

int main(int argc, char** argv) {
  CLI::App app{"syncarm-sim: the SIL simulator process (plant, target, scenario) on DDS"};
  syncarm::sim::SimOptions o;
  o.config = SYNCARM_SOURCE_DIR "/sim/models/scenario.json";
  int resendMs = 50;
  app.add_option("--domain", o.domainId, "DDS domain id (0..232)")
      ->required()
      ->check(CLI::Range(0, 232));
  app.add_option("--run-id", o.runId, "run id (the key of every topic)")->capture_default_str();
  app.add_option("--config", o.config, "scenario file")->capture_default_str();
  app.add_option("--resend-ms", resendMs, "lockstep: resend an unanswered tick after")
      ->capture_default_str();
  app.add_option("--replay", o.replayPath,
                 "write the replay rows (10 Hz plant state, docs/icd/replay.md) to this CSV");
  app.add_option("--timeline", o.timelinePath,
                 "write each lockstep tick's command arrival times (us after its publication) to this CSV");
  CLI11_PARSE(app, argc, argv);
  o.resendNs = static_cast<std::int64_t>(resendMs) * 1'000'000;
  try {
    syncarm::sim::SimServer server(o);
    std::fprintf(stderr, "syncarm-sim: up on domain %u, run %u\n", o.domainId, o.runId);
    return server.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm-sim: %s\n", e.what());
    return 1;
  }
}
