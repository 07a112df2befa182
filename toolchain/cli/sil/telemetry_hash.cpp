#include "toolchain/cli/sil/telemetry_hash.hpp"

#include <cstring>

namespace syncarm::ground {

std::uint64_t hashTelemetry(std::uint64_t h, const syncarm_msg_Telemetry& t) {
  syncarm_msg_Telemetry c = t;
  c.run_id = 0;  // runs of one episode on different slots hash alike
  std::memset(c.exec_mean_us, 0, sizeof(c.exec_mean_us));
  std::memset(c.exec_max_us, 0, sizeof(c.exec_max_us));
  // Budget overruns and deadline misses come from wall-clock execution times
  // (on a shared host), and each one is an event: not part of the hash.
  std::memset(c.overruns, 0, sizeof(c.overruns));
  std::memset(c.deadline_misses, 0, sizeof(c.deadline_misses));
  c.events_stored = 0;
  c.events_suppressed = 0;
  return core::fnv1a(h, &c, sizeof(c));
}

}  // namespace syncarm::ground
