// syncarm-sim: the simulator process of the SIL (sim/dds/sim_server.hpp).
//   syncarm-sim --domain D [--run-id R] [--config scenario.json] [--resend-ms MS]
//               [--replay FILE] [--timeline FILE] [--spin-us US] [--cpu N]
// Ground side: exceptions are caught here (message + exit 1).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "fsw/exec/rt_thread.hpp"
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
  int spinUs = 0;
  app.add_option("--spin-us", spinUs, "poll DDS this long before blocking in each wait (0..1000)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  int cpu = -1;
  app.add_option("--cpu", cpu, "pin every thread of the process (Cyclone's too) to this CPU (-1: none)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (cpu >= 0 && (!syncarm::exec::cpuAllowed(cpu) || syncarm::exec::pinSelf(cpu) != 0)) {
    std::fprintf(stderr, "syncarm-sim: cannot pin to CPU %d\n", cpu);
    return 2;
  }
  o.spinNs = static_cast<std::int64_t>(spinUs) * 1000;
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
